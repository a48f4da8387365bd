// Splitting a sweep into independent chunks (for the worker pool and for several
// servers) and merging the chunks' results back. Each chunk computes its points
// exactly as the whole job would, so the merged result is bit-identical.
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <vector>

#include "server/jobs/job.h"

namespace aeromu::jobs {

/// True for kinds whose points are independent: frf (per frequency), murs (per
/// speed or frequency band), muval (per measured point). modes, flutter (p-k
/// tracking needs the whole speed sweep) and robust run as one chunk.
bool IsSplittable(JobKind kind);

/// The points a job computes (frequencies, speeds x frequencies, measured
/// points; 1 for the others): what chunk sizes and progress count.
std::size_t SweepPoints(const JobRequest& request);

/// At most `max_chunks` sub-requests covering the request's points in order,
/// contiguous and as even as possible; one chunk (the request itself) when the
/// kind is not splittable or has fewer points than chunks.
std::vector<JobRequest> SplitJob(const JobRequest& request, int max_chunks);

/// Merges the result documents of SplitJob's chunks, given in chunk order, into
/// the whole job's document. kFailedPrecondition when the chunks' "provenance"
/// differs (they ran on other tables or settings, so the merge would not have
/// the whole job's bits).
StatusOr<nlohmann::json> MergeResultDocuments(const JobRequest& request, std::vector<nlohmann::json> chunks);

/// The same on JSON text (parses each chunk once, prints the merge once).
StatusOr<std::string> MergeResults(const JobRequest& request, const std::vector<std::string>& chunk_json);

}  // namespace aeromu::jobs
