// What the job layer knows of a job kind: one JobKindSpec per JobKind, listed
// in jobs/job_kinds.cc. A kind checks a request's own values, prepares it once
// (model parsed, modes solved, aerodynamic table built) and then computes any
// range of its points on any number of threads. Splittable kinds also split a
// request into requests of their own (for a client that spreads a sweep over
// servers) and merge result documents. docs/jobs.md: adding a kind.
#pragma once

#include <cstddef>
#include <memory>
#include <stop_token>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/aero/aero_table_cache.h"
#include "jobs/job.h"

namespace aeromu::jobs {

/// A kind's work after the merge of chunks run elsewhere, prepared from the request
/// alone (JobKindSpec::prepare_conclusion), so that a client can prepare it while its
/// servers compute the chunks.
class Conclusion {
 public:
  virtual ~Conclusion() = default;
  /// PreparedJob::Conclude on `merged`, the chunks' merged document; one already
  /// concluded is left as it is. Polls `stop` between stages (kCancelled). Thread-safe.
  virtual Status Conclude(nlohmann::json& merged, std::stop_token stop) const = 0;
};

/// A request made ready to run: immutable, shared by the threads that compute
/// its points.
class PreparedJob {
 public:
  virtual ~PreparedJob() = default;
  /// Points in result order (frequencies, speeds x frequencies, measured
  /// points of the selected sensors); 1 for a kind that runs whole.
  virtual std::size_t points() const = 0;
  /// Each point's relative cost, in point order, for a kind whose points cost very
  /// differently (diagnose: one candidate's fit, the costliest first); the executor
  /// then cuts its ranges by cost (CostRanges). Empty: about equal (ChunkRanges).
  virtual std::vector<double> PointCosts() const { return {}; }
  /// A lower bound on the printed result document [bytes]: the point list with
  /// every number one digit long. 0 for kinds without a point list.
  virtual std::size_t MinResultBytes() const { return 0; }
  /// The result document of points [begin, end): the document of a request
  /// with just those points and this job's table envelope, so that merged in
  /// order (MergeResultDocuments) the ranges give the whole job's bits. Errors
  /// name points by their index in the whole job. Polls `stop` between
  /// points (kCancelled); `on_point`, if set, hears the points of the range
  /// done so far, where the kind can tell (mu_val, mu_RS). Thread-safe.
  virtual StatusOr<nlohmann::json> Run(std::size_t begin, std::size_t end, std::stop_token stop,
                                       const PointProgress& on_point) const = 0;
  /// Once, on the merged document of all points, before it is handed out:
  /// what a kind computes from all its points together (diagnose: the pair
  /// fits, the ranking, the written model). Reuses this preparation. Default:
  /// nothing. Thread-safe.
  virtual Status Conclude(nlohmann::json& merged, std::stop_token stop) const {
    (void)merged;
    (void)stop;
    return Status::Ok();
  }
};

struct JobKindSpec {
  JobKind kind;
  /// The request's own values (lists, counts, envelope), without the model;
  /// messages name indices of the whole request. A client checks before it
  /// splits; `prepare` checks again.
  Status (*check)(const JobRequest& request);
  /// Checks the request, parses the model, solves the modes and builds (or
  /// finds in `cache`, which may be null) the aerodynamic table.
  StatusOr<std::unique_ptr<const PreparedJob>> (*prepare)(const JobRequest& request, aero::AeroTableCache* cache);
  /// Points of a request before it is prepared (0 when it has none yet).
  std::size_t (*sweep_points)(const JobRequest& request);
  /// Splittable kinds: at most `max_chunks` requests covering the request's
  /// points in order, each with the whole request's envelope. Null: runs whole.
  std::vector<JobRequest> (*split)(const JobRequest& request, int max_chunks) = nullptr;
  /// Splittable kinds: appends the points of `part`, a later chunk's document,
  /// to `merged`; `offset` = points of the chunks before it.
  Status (*merge)(nlohmann::json& merged, nlohmann::json& part, std::size_t offset) = nullptr;
  /// Kinds with work after the merge: the Conclusion of `request` for a client that
  /// merges the documents of chunks run elsewhere (it prepares what it needs itself,
  /// from the request alone, before or while the chunks run).
  StatusOr<std::unique_ptr<const Conclusion>> (*prepare_conclusion)(const JobRequest& request,
                                                                    std::stop_token stop) = nullptr;
  /// A client that splits automatically gives each server one chunk, not
  /// several: every chunk repeats a costly preparation (diagnose: the `none` fit).
  bool one_chunk_per_server = false;
};

/// The spec of `kind`; kInvalidArgument for a value outside JobKind.
StatusOr<const JobKindSpec*> FindKind(JobKind kind);

}  // namespace aeromu::jobs
