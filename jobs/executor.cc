#include "jobs/executor.h"

#include <algorithm>
#include <exception>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>

#include "jobs/chunking.h"
#include "jobs/job_common.h"
#include "jobs/job_kind.h"
#include "jobs/run_job.h"

namespace aeromu::jobs {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct Executor::Job {
  JobId id = 0;
  JobRequest request;
  JobCallbacks callbacks;
  JobOptions options;
  std::stop_source stop;  // requested with `failure`: running chunks end early
  // All below guarded by Executor::mu_.
  bool preparing = false;
  std::shared_ptr<const PreparedJob> prepared;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  std::vector<json> docs;
  std::vector<uint64_t> range_points;  // points done inside each running range
  std::size_t next = 0, running = 0, done = 0;
  uint64_t points_done = 0;             // of finished ranges
  std::optional<Status> failure;  // the first failing chunk, a cancel, the deadline
  bool ending = false;            // Finish has been (or is being) called
  bool announced = false;         // its "started" progress is out: other workers may take chunks
  bool Dispatchable() const { return announced && !failure && next < ranges.size(); }
  // Callbacks are delivered in order under callback_mu: progress never goes
  // back, and nothing follows on_done.
  std::mutex callback_mu;
  bool done_reported = false;   // Guarded by callback_mu.
  uint64_t points_reported = 0;  // Guarded by callback_mu.
  void ReportProgress(const ExecutorProgress& p) {
    std::lock_guard<std::mutex> lk(callback_mu);
    if (done_reported || !callbacks.on_progress || (!p.started && p.points_done < points_reported)) return;
    points_reported = p.points_done;
    callbacks.on_progress(p);
  }
  ExecutorProgress Progress(int64_t chunk, bool is_start = false) const {
    uint64_t points = points_done;
    for (uint64_t p : range_points) points += p;
    return ExecutorProgress{points, prepared ? prepared->points() : 0, static_cast<uint32_t>(done),
                            static_cast<uint32_t>(ranges.size()), is_start, chunk};
  }
};

namespace {

Status DeadlinePassed() { return Status(StatusCode::kDeadlineExceeded, "timed out"); }

// A chunk's computation; an exception from below becomes kInternal.
StatusOr<json> RunRange(const PreparedJob& job, std::size_t begin, std::size_t end, std::stop_token stop,
                        const PointProgress& on_point) {
  try {
    return job.Run(begin, end, std::move(stop), on_point);
  } catch (const std::exception& e) {
    return Internal(std::string("unexpected exception: ") + e.what());
  } catch (...) {
    return Internal("unexpected non-standard exception");
  }
}

}  // namespace

Status ExecutorOptions::Validate() const {
  if (threads < 1 || threads > 1024) return InvalidArgument("threads = " + std::to_string(threads) + ": must be 1..1024");
  if (queue_capacity < 1) return InvalidArgument("queue capacity: must be >= 1");
  if (cache_bytes < 1) return InvalidArgument("cache: must be >= 1 byte");
  if (chunks_per_thread < 1 || max_points_per_chunk < 1 || max_chunks < 1) return InvalidArgument("chunking: must be >= 1");
  return limits.Validate();
}

Executor::Executor(ExecutorOptions options) : options_(std::move(options)), cache_(options_.cache_bytes) {
  for (int i = 0; i < options_.threads; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

Executor::~Executor() {
  std::vector<std::shared_ptr<Job>> end_now;
  {
    std::lock_guard<std::mutex> lk(mu_);
    stopping_ = true;
    const Status shut = Cancelled("executor shut down");
    for (auto& j : queue_) {
      j->failure = shut;
      j->ending = true;
      end_now.push_back(j);
    }
    queue_.clear();
    for (auto& j : active_) {
      if (!j->failure) j->failure = shut;
      j->stop.request_stop();
      if (j->running == 0 && !j->preparing && !j->ending) {
        j->ending = true;
        end_now.push_back(j);
      }
    }
    std::erase_if(active_, [](const std::shared_ptr<Job>& j) { return j->ending; });
    end_now.insert(end_now.end(), finishing_.begin(), finishing_.end());
    finishing_.clear();
  }
  cv_.notify_all();
  for (auto& j : end_now) Finish(j);
  for (auto& t : workers_) t.join();
}

StatusOr<JobId> Executor::Submit(JobRequest request, JobCallbacks callbacks, JobOptions options) {
  AEROMU_RETURN_IF_ERROR(FindKind(request.kind).status());
  // The kind's own checks come first (their messages are the more specific:
  // "frf takes one speed"); those failures reach on_done as before.
  if (CheckRequest(request).ok()) AEROMU_RETURN_IF_ERROR(CheckLimits(request, options_.limits));
  auto job = std::make_shared<Job>();
  job->request = std::move(request);
  job->callbacks = std::move(callbacks);
  job->options = options;
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (stopping_) return Status(StatusCode::kUnavailable, "shutting down");
    if (queue_.size() >= options_.queue_capacity)
      return Status(StatusCode::kUnavailable, "queue full (" + std::to_string(queue_.size()) + " jobs)");
    job->id = ++next_id_;
    queue_.push_back(job);
  }
  cv_.notify_one();
  return job->id;
}

bool Executor::Cancel(JobId id, Status status) {
  std::shared_ptr<Job> end_now;
  {
    std::lock_guard<std::mutex> lk(mu_);
    auto queued = std::find_if(queue_.begin(), queue_.end(), [&](const auto& j) { return j->id == id; });
    if (queued != queue_.end()) {
      end_now = *queued;
      queue_.erase(queued);
    } else {
      auto it = std::find_if(active_.begin(), active_.end(), [&](const auto& j) { return j->id == id; });
      if (it == active_.end() || (*it)->ending || (*it)->failure) return false;
      (*it)->failure = std::move(status);
      (*it)->stop.request_stop();
      if ((*it)->running == 0 && !(*it)->preparing) {
        // Between chunks: a worker ends it (this thread may be inside the
        // job's own progress callback).
        (*it)->ending = true;
        finishing_.push_back(*it);
        active_.erase(it);
        cv_.notify_one();
      }
      return true;  // else it ends when its running chunks (or its preparation) return
    }
    if (!end_now->failure) end_now->failure = std::move(status);
    end_now->ending = true;
  }
  Finish(end_now);
  return true;
}

ExecutorStats Executor::stats() const {
  ExecutorStats s;
  s.cached_tables = cache_.stats().entries;
  std::lock_guard<std::mutex> lk(mu_);
  s.queued = queue_.size();
  s.active = active_.size();
  s.completed = completed_;
  s.prepared = prepared_;
  s.chunks_run = chunks_run_;
  return s;
}

bool Executor::HasWorkLocked() const {
  if (!queue_.empty() || !finishing_.empty()) return true;
  return std::any_of(active_.begin(), active_.end(), [](const auto& j) { return j->Dispatchable(); });
}

std::size_t Executor::ChunksFor(const Job& job, std::size_t points) const {
  if (points <= 1 || !IsSplittable(job.request.kind)) return 1;
  if (job.options.max_chunks > 0) return std::min<std::size_t>(static_cast<std::size_t>(job.options.max_chunks), points);
  const std::size_t by_threads =
      static_cast<std::size_t>(options_.threads) * static_cast<std::size_t>(options_.chunks_per_thread);
  const std::size_t by_size = (points + options_.max_points_per_chunk - 1) / options_.max_points_per_chunk;
  return std::min({std::max(by_threads, by_size), points, options_.max_chunks});
}

void Executor::WorkerLoop() {
  for (;;) {
    std::shared_ptr<Job> job;
    std::size_t index = 0;
    bool fresh = false;
    {
      std::unique_lock<std::mutex> lk(mu_);
      cv_.wait(lk, [&] { return stopping_ || HasWorkLocked(); });
      if (stopping_) return;
      if (!finishing_.empty()) {  // cancelled between chunks
        std::shared_ptr<Job> ended = std::move(finishing_.front());
        finishing_.pop_front();
        lk.unlock();
        Finish(ended);
        continue;
      }
      auto it = std::find_if(active_.begin(), active_.end(), [](const auto& j) { return j->Dispatchable(); });
      if (it != active_.end()) {  // chunks of started jobs first, in the order they started
        job = *it;
        index = job->next++;
        ++job->running;
      } else {
        job = queue_.front();
        queue_.pop_front();
        job->preparing = true;
        active_.push_back(job);
        fresh = true;
      }
    }
    if (fresh) Start(job);
    else RunChunk(job, index);
  }
}

void Executor::Start(const std::shared_ptr<Job>& job) {
  StatusOr<std::unique_ptr<const PreparedJob>> prepared = Cancelled("not prepared");
  if (!job->stop.stop_requested()) prepared = PrepareJob(job->request, &cache_);
  Status refused = prepared.status();
  if (refused.ok() && options_.max_result_bytes > 0 && (*prepared)->MinResultBytes() > options_.max_result_bytes)
    refused = Status(StatusCode::kOutOfRange,
                     std::string(JobKindName(job->request.kind)) + ": " + std::to_string((*prepared)->points()) +
                         " points need at least " + std::to_string((*prepared)->MinResultBytes()) +
                         " bytes of result, over the limit of " + std::to_string(options_.max_result_bytes) +
                         "; split the sweep into smaller jobs");
  if (refused.ok() && Clock::now() >= job->options.deadline) refused = DeadlinePassed();
  ExecutorProgress started;
  bool end_now = false;
  {
    std::lock_guard<std::mutex> lk(mu_);
    job->preparing = false;
    if (prepared.ok()) ++prepared_;
    if (!job->failure && !refused.ok()) job->failure = refused;
    if (job->failure) {
      job->ending = end_now = true;
      std::erase(active_, job);
    } else {
      job->prepared = std::move(prepared).value();
      const std::size_t points = job->prepared->points();
      const std::vector<double> costs = job->prepared->PointCosts();
      const std::size_t chunks = ChunksFor(*job, points);
      job->ranges = !costs.empty() && costs.size() == points ? CostRanges(costs, chunks) : ChunkRanges(points, chunks);
      job->docs.assign(job->ranges.size(), json());
      job->range_points.assign(job->ranges.size(), 0);
      job->next = 1;  // chunk 0 runs on this worker
      job->running = 1;
      started = job->Progress(-1, true);
    }
  }
  if (end_now) {
    Finish(job);
    return;
  }
  job->ReportProgress(started);
  {
    std::lock_guard<std::mutex> lk(mu_);
    job->announced = true;
  }
  cv_.notify_all();  // idle workers can take the other chunks
  RunChunk(job, 0);
}

void Executor::RunChunk(const std::shared_ptr<Job>& job, std::size_t index) {
  const auto [begin, end] = job->ranges[index];  // ranges is not changed while chunks run
  const PointProgress on_point = [this, &job, index](uint64_t done) {
    ExecutorProgress p;
    {
      std::lock_guard<std::mutex> lk(mu_);
      job->range_points[index] = done;
      p = job->Progress(-1);
    }
    job->ReportProgress(p);
  };
  StatusOr<json> doc = Clock::now() >= job->options.deadline
                           ? StatusOr<json>(DeadlinePassed())
                           : RunRange(*job->prepared, begin, end, job->stop.get_token(), on_point);
  bool finish = false;
  ExecutorProgress progress;
  {
    std::lock_guard<std::mutex> lk(mu_);
    --job->running;
    ++job->done;
    ++chunks_run_;
    job->range_points[index] = 0;
    if (doc.ok()) {
      job->docs[index] = std::move(doc).value();
      job->points_done += end - begin;
    } else if (!job->failure) {
      job->failure = doc.status();
      job->stop.request_stop();  // the other running chunks need not finish
    }
    const bool over = job->done == job->ranges.size() || job->failure;
    if (over && job->running == 0 && !job->ending) {
      job->ending = true;
      std::erase(active_, job);
      finish = true;
    }
    progress = job->Progress(static_cast<int64_t>(index));
  }
  if (finish) Finish(job);
  else if (doc.ok()) job->ReportProgress(progress);
}

void Executor::Finish(const std::shared_ptr<Job>& job) {
  // Only the thread that set `ending` gets here, so the job is ours alone.
  StatusOr<json> result = job->failure ? StatusOr<json>(*job->failure)
                                       : MergeResultDocuments(job->request.kind, std::move(job->docs));
  if (!job->failure && !result.ok()) result = Internal("merging chunk results: " + result.status().message());
  if (result.ok() && job->prepared) {  // the kind's work on all its points together (diagnose)
    Status concluded = Status::Ok();
    try {
      concluded = job->prepared->Conclude(*result, job->stop.get_token());
    } catch (const std::exception& e) {
      concluded = Internal(std::string("unexpected exception: ") + e.what());
    } catch (...) {
      concluded = Internal("unexpected non-standard exception");
    }
    if (!concluded.ok()) result = concluded;
  }
  if (result.ok()) AddVersion(&*result);
  {
    std::lock_guard<std::mutex> lk(mu_);
    ++completed_;
  }
  std::lock_guard<std::mutex> lk(job->callback_mu);
  job->done_reported = true;
  try {
    if (job->callbacks.on_done) job->callbacks.on_done(std::move(result));
  } catch (...) {
    // A callback that throws must not take the worker with it.
  }
  cv_.notify_all();
}

}  // namespace aeromu::jobs
