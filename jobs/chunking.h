// Splitting a sweep into independent chunks and merging their result documents
// back, by the kinds' own split and merge (jobs/job_kind.h). The executor runs
// point ranges of one prepared job; a client spreads requests over servers.
// Either way each chunk computes its points exactly as the whole job would, so
// the merged result is bit-identical.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "jobs/job.h"
#include "jobs/job_kind.h"

namespace aeromu::jobs {

/// True for kinds whose points are independent (their spec has split and
/// merge): frf, murs, muval, diagnose (its candidates). modes, flutter, robust
/// and mu run whole.
bool IsSplittable(JobKind kind);

/// The points a request computes (frequencies, speeds x frequencies, measured
/// points; 1 for the others): what chunk sizes and progress count.
std::size_t SweepPoints(const JobRequest& request);

/// At most `max_chunks` requests covering the request's points in order,
/// contiguous and as even as possible, each with the whole request's table
/// envelope; the request itself when the kind is not splittable or has fewer
/// points than chunks.
std::vector<JobRequest> SplitJob(const JobRequest& request, int max_chunks);

/// [begin, end) of `chunks` contiguous, as even as possible ranges of `n` points.
std::vector<std::pair<std::size_t, std::size_t>> ChunkRanges(std::size_t n, std::size_t chunks);

/// [begin, end) of at most `chunks` contiguous ranges of the points of `cost`, each
/// closed before it would pass the mean share (a point at least that costly alone) or
/// where the chunks left can take the points left one each: given the points costliest
/// first, the costliest run alone and first.
std::vector<std::pair<std::size_t, std::size_t>> CostRanges(const std::vector<double>& cost, std::size_t chunks);

/// At most `chunks` non-empty groups of the indices of `cost` of about equal total cost
/// (longest first onto the lightest group; LPT, within 4/3 of the best), each group in
/// ascending index order, the heaviest group first (ties: by the first index).
std::vector<std::vector<std::size_t>> CostBalancedChunks(const std::vector<double>& cost, std::size_t chunks);

/// Merges the result documents of a kind's chunks, given in chunk order, into
/// the whole job's document. kFailedPrecondition when the chunks' "provenance"
/// differs (they ran on other tables or settings, so the merge would not have
/// the whole job's bits).
StatusOr<nlohmann::json> MergeResultDocuments(JobKind kind, std::vector<nlohmann::json> chunks);

/// The kind's Conclusion of `request` (JobKindSpec::prepare_conclusion), for a client
/// that runs its chunks on servers and may prepare it while they do; null for a kind
/// without one. Never throws (kInternal). Slow for diagnose (the model and the data
/// set up): not on a DDS thread.
StatusOr<std::unique_ptr<const Conclusion>> PrepareConclusion(const JobRequest& request, std::stop_token stop = {});

/// Conclusion::Conclude guarded: never throws (kInternal).
Status Conclude(const Conclusion& conclusion, nlohmann::json* merged, std::stop_token stop = {});

/// PrepareConclusion and Conclude on the merged document of `request`'s chunks; a
/// no-op for kinds without a conclusion and for a document already concluded.
/// Slow for diagnose (pair fits): not on a DDS thread.
Status ConcludeMerged(const JobRequest& request, nlohmann::json* merged, std::stop_token stop = {});

/// True if the kind has work after the merge (diagnose).
bool HasConclusion(JobKind kind);

/// Chunks per live server of an automatic split over servers: `usual`, or 1
/// for a kind whose chunks each repeat a costly preparation (diagnose).
int AutoChunksPerServer(JobKind kind, int usual);

/// The same on JSON text (parses each chunk once, prints the merge once).
StatusOr<std::string> MergeResults(JobKind kind, const std::vector<std::string>& chunk_json);

/// The request's lowest speed and highest frequency as its envelope, unless
/// already given (by an outer split). Non-finite or non-positive values are
/// skipped: the request's own checks report them.
void PinEnvelope(JobRequest* request);

/// SplitJob for a kind whose points are the list `axis` of the request.
/// The parts are copies of a skeleton without that list, so a 10^6-point
/// sweep is not copied once per chunk.
template <typename T>
std::vector<JobRequest> SplitAlong(const JobRequest& request, std::vector<T> JobRequest::*axis, int max_chunks) {
  if (max_chunks <= 1 || (request.*axis).size() < 2) return {request};
  JobRequest skeleton = request;
  PinEnvelope(&skeleton);
  const std::vector<T> points = std::move(skeleton.*axis);
  (skeleton.*axis).clear();
  std::vector<JobRequest> out;
  for (const auto& [begin, end] : ChunkRanges(points.size(), static_cast<std::size_t>(max_chunks))) {
    out.push_back(skeleton);
    (out.back().*axis).assign(points.begin() + static_cast<std::ptrdiff_t>(begin),
                              points.begin() + static_cast<std::ptrdiff_t>(end));
  }
  return out;
}

}  // namespace aeromu::jobs
