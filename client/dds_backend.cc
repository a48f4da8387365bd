// The DDS client (docs/wire.md, docs/client.md): one thread waits on a waitset
// over the ServerStatus, JobResult and JobProgress readers plus a guard
// condition, and does every write. Jobs are split with jobs::SplitJob, each
// chunk is its own request instance addressed to one live server, and a chunk
// whose server is lost is rewritten (same instance) with another target_server.
// Each chunk's result is parsed once; the documents are merged with
// jobs::MergeResultDocuments, the server that computed each is its ChunkReport.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "client/internal.h"
#include "idl/wire/wire.h"
#include "jobs/chunking.h"

#include <nlohmann/json.hpp>

namespace aeromu::client::internal {
namespace {

constexpr auto kWaitSlice = std::chrono::milliseconds(100);
constexpr size_t kMaxRetired = 4096;
constexpr int kChunksPerServer = 4;  // automatic chunking: chunks per live server

enum Token : intptr_t { kGuardToken = 1, kStatusToken, kResultToken, kProgressToken };

struct ServerEntry {
  ServerInfo info;
  bool alive = false;
  Clock::time_point alive_since;
};

struct Chunk {
  uint32_t index = 0;
  wire::JobRequestValue request;  // header.target_server = current server
  std::string server;             // "" = not assigned
  Clock::time_point not_before;   // retry back-off after a refusal
  uint32_t attempts = 0;
  std::set<std::string> refused;  // servers that answered UNAVAILABLE
  bool done = false;
  uint64_t points_done = 0;
  uint64_t points_total = 0;
  nlohmann::json doc;  // the server's result, parsed once
};

// A split sweep's merged document, handed from the DDS thread to its concluder,
// which prepared the conclusion meanwhile; closed without one when the sweep ends
// otherwise (failed, cancelled, client destroyed).
struct Handoff {
  std::mutex mu;
  std::condition_variable_any cv;
  bool closed = false;                // Guarded by mu.
  std::optional<nlohmann::json> doc;  // Guarded by mu.
  void Close(std::optional<nlohmann::json> merged) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (closed) return;
      closed = true;
      doc = std::move(merged);
    }
    cv.notify_all();
  }
  /// The document, or none if the sweep ended otherwise or `stop` was requested.
  std::optional<nlohmann::json> Wait(std::stop_token stop) {
    std::unique_lock<std::mutex> lock(mu);
    if (!cv.wait(lock, stop, [this] { return closed; })) return std::nullopt;
    return std::move(doc);
  }
};

// Owns a sweep's end of its Handoff: a sweep erased without a document closes it.
struct ConclusionFeed {
  std::shared_ptr<Handoff> handoff;
  ConclusionFeed() = default;
  ConclusionFeed(ConclusionFeed&&) = default;
  ConclusionFeed& operator=(ConclusionFeed&&) = delete;
  ~ConclusionFeed() {
    if (handoff) handoff->Close(std::nullopt);
  }
};

struct Sweep {
  std::shared_ptr<SweepState> state;
  jobs::JobRequest request;
  std::string target;  // kAutoTarget or a server id
  int max_chunks = 0;
  bool split = false;
  std::vector<Chunk> chunks;
  uint32_t done_count = 0;
  std::set<std::string> lost;  // servers that held a chunk and lost liveliness
  std::optional<Clock::time_point> no_server_since;  // sent, and no usable server since then
  ConclusionFeed conclusion;  // split into chunks, of a kind with a conclusion
};

struct Incoming {
  std::shared_ptr<SweepState> state;
  jobs::JobRequest request;
  SubmitOptions options;
};

class DdsBackend final : public Backend {
 public:
  struct Entities {
    wire::Participant participant;
    wire::Topic<wire::JobRequestValue> request_topic;
    wire::Topic<wire::JobResultValue> result_topic;
    wire::Topic<wire::JobProgressValue> progress_topic;
    wire::Topic<wire::ServerStatusValue> status_topic;
    wire::Subscriber subscriber;
    wire::Publisher publisher;  // "request.<identity>" under DDS Security, else the default partition
    wire::Writer<wire::JobRequestValue> requests;
    wire::Reader<wire::JobResultValue> results;
    wire::Reader<wire::JobProgressValue> progress;
    wire::Reader<wire::ServerStatusValue> status;
    wire::ReadCondition results_cond;
    wire::ReadCondition progress_cond;
    wire::ReadCondition status_cond;
    wire::GuardCondition guard;
    wire::WaitSet waitset;
  };

  static StatusOr<std::unique_ptr<Backend>> Create(const ClientOptions& o) {
    using namespace wire;
    AEROMU_ASSIGN_OR_RETURN(Participant p, Participant::Create(static_cast<dds_domainid_t>(o.domain), o.dds_config));
    AEROMU_ASSIGN_OR_RETURN(auto req_t, Topic<JobRequestValue>::Create(p));
    AEROMU_ASSIGN_OR_RETURN(auto res_t, Topic<JobResultValue>::Create(p));
    AEROMU_ASSIGN_OR_RETURN(auto prog_t, Topic<JobProgressValue>::Create(p));
    AEROMU_ASSIGN_OR_RETURN(auto stat_t, Topic<ServerStatusValue>::Create(p));
    AEROMU_ASSIGN_OR_RETURN(Subscriber sub, Subscriber::Create(p, PartitionQos(ClientPartition(o.client_id))));
    AEROMU_ASSIGN_OR_RETURN(Publisher pub, Publisher::Create(p, o.identity.empty() ? Qos()
                                                                                   : PartitionQos(RequestPartition(o.identity))));
    AEROMU_ASSIGN_OR_RETURN(auto w, Writer<JobRequestValue>::Create(pub, req_t, wire::JobRequestWriterQos()));
    AEROMU_ASSIGN_OR_RETURN(auto rr, Reader<JobResultValue>::Create(sub, res_t, JobResultQos()));
    AEROMU_ASSIGN_OR_RETURN(auto pr, Reader<JobProgressValue>::Create(sub, prog_t, JobProgressQos()));
    AEROMU_ASSIGN_OR_RETURN(auto sr, Reader<ServerStatusValue>::Create(p, stat_t, ServerStatusReaderQos()));
    AEROMU_ASSIGN_OR_RETURN(auto rc, ReadCondition::Create(rr));
    AEROMU_ASSIGN_OR_RETURN(auto pc, ReadCondition::Create(pr));
    AEROMU_ASSIGN_OR_RETURN(auto sc, ReadCondition::Create(sr));
    AEROMU_ASSIGN_OR_RETURN(auto g, GuardCondition::Create(p));
    AEROMU_ASSIGN_OR_RETURN(auto ws, WaitSet::Create(p));
    AEROMU_RETURN_IF_ERROR(ws.Attach(g, kGuardToken));
    AEROMU_RETURN_IF_ERROR(ws.Attach(sc, kStatusToken));
    AEROMU_RETURN_IF_ERROR(ws.Attach(rc, kResultToken));
    AEROMU_RETURN_IF_ERROR(ws.Attach(pc, kProgressToken));
    auto e = std::unique_ptr<Entities>(new Entities{std::move(p), std::move(req_t), std::move(res_t),
                                                    std::move(prog_t), std::move(stat_t), std::move(sub),
                                                    std::move(pub), std::move(w), std::move(rr), std::move(pr), std::move(sr),
                                                    std::move(rc), std::move(pc), std::move(sc), std::move(g),
                                                    std::move(ws)});
    return std::unique_ptr<Backend>(new DdsBackend(o, std::move(e)));
  }

  ~DdsBackend() override {
    notifier_->Clear();
    stop_ = true;
    (void)e_->guard.Trigger();
    thread_.join();
  }

  StatusOr<std::shared_ptr<SweepState>> Submit(const jobs::JobRequest& request,
                                               const SubmitOptions& options) override {
    auto state = std::make_shared<SweepState>();
    state->sweep_id = ++next_job_id_;
    state->deadline = Clock::now() + options.timeout;
    state->on_progress = options.on_progress;
    state->notifier = notifier_;
    {
      std::lock_guard<std::mutex> lock(mu_);
      incoming_.push_back(Incoming{state, request, options});
    }
    (void)e_->guard.Trigger();
    return state;
  }

  std::vector<ServerInfo> LiveServers() const override {
    std::lock_guard<std::mutex> lock(board_mu_);
    std::vector<ServerInfo> out;
    for (const auto& [id, s] : board_)
      if (s.alive) out.push_back(s.info);
    return out;
  }
  const std::string& client_id() const override { return client_id_; }
  bool embedded() const override { return false; }

 private:
  DdsBackend(const ClientOptions& o, std::unique_ptr<Entities> e)
      : client_id_(o.client_id), domain_(o.domain), settle_(o.discovery_settle), loss_grace_(o.server_loss_grace),
        e_(std::move(e)) {
    notifier_ = std::make_shared<Notifier>();
    wire::GuardCondition* g = &e_->guard;
    notifier_->wake = [g] { (void)g->Trigger(); };
    thread_ = std::thread([this] { Run(); });
  }

  // ---- the DDS thread ------------------------------------------------------------
  void Run() {
    while (!stop_) {
      StatusOr<std::vector<intptr_t>> woke = e_->waitset.Wait(kWaitSlice);
      if (!woke.ok()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      (void)e_->guard.TakeTriggered();
      TakeStatus();
      TakeResults();
      TakeProgress();
      Intake();
      Schedule();
    }
    // Shutdown: the unfinished jobs are cancelled on the servers.
    for (auto& [id, sweep] : sweeps_) {
      DisposeOutstanding(sweep);
      sweep.state->Finish(Cancelled("job " + std::to_string(id) + ": client destroyed"), nlohmann::json());
    }
    sweeps_.clear();
  }

  void Intake() {
    std::vector<Incoming> in;
    {
      std::lock_guard<std::mutex> lock(mu_);
      in.swap(incoming_);
    }
    for (Incoming& i : in) {
      Sweep s;
      s.state = i.state;
      s.request = std::move(i.request);
      s.target = i.options.target;
      s.max_chunks = i.options.max_chunks;
      sweeps_.emplace(s.state->sweep_id, std::move(s));
    }
  }

  void TakeStatus() {
    for (int round = 0; round < 16; ++round) {
      StatusOr<std::vector<wire::Sample<wire::ServerStatusValue>>> got = e_->status.Take(64);
      if (!got.ok() || got->empty()) return;
      std::lock_guard<std::mutex> lock(board_mu_);
      for (const auto& s : *got) {
        ServerEntry& entry = board_[s.value.server_id];
        const bool alive = s.info.instance_state == DDS_IST_ALIVE;
        if (s.valid()) {
          entry.info = ServerInfo{s.value.server_id,   s.value.version,        s.value.state,
                                  s.value.threads,     s.value.queue_length,   s.value.queue_capacity,
                                  s.value.jobs_completed, s.value.uptime_s};
        }
        entry.info.server_id = s.value.server_id;
        if (!alive) {
          entry.alive = false;  // liveliness lost, disposed or unregistered: dead
        } else if (s.valid()) {
          if (!entry.alive) entry.alive_since = Clock::now();
          entry.alive = true;
        }
      }
    }
  }

  void TakeResults() {
    for (int round = 0; round < 16; ++round) {
      StatusOr<std::vector<wire::Sample<wire::JobResultValue>>> got = e_->results.Take(16);
      if (!got.ok() || got->empty()) return;
      for (auto& s : *got) {
        if (!s.valid() || s.value.header.client_id != client_id_) continue;
        OnResult(std::move(s.value));
      }
    }
  }

  void TakeProgress() {
    for (int round = 0; round < 16; ++round) {
      StatusOr<std::vector<wire::Sample<wire::JobProgressValue>>> got = e_->progress.Take(64);
      if (!got.ok() || got->empty()) return;
      for (const auto& s : *got) {
        if (!s.valid() || s.value.header.client_id != client_id_) continue;
        auto where = by_job_.find(s.value.header.job_id);
        if (where == by_job_.end()) continue;
        Sweep& sweep = sweeps_.at(where->second.first);
        Chunk& c = sweep.chunks[where->second.second];
        if (c.done || c.server != s.value.server_id) continue;
        // The server counts in its own units (its internal chunks): scale to points.
        if (s.value.total > 0)
          c.points_done = c.points_total * std::min(s.value.done, s.value.total) / s.value.total;
        PublishProgress(sweep);
      }
    }
  }

  void OnResult(wire::JobResultValue r) {
    const uint64_t job_id = r.header.job_id;
    auto where = by_job_.find(job_id);
    if (where == by_job_.end()) {
      // A result for a job that already ended (e.g. the late answer of a server
      // thought dead): count it on its job and drop it.
      auto retired = retired_.find(job_id);
      if (retired != retired_.end()) {
        std::lock_guard<std::mutex> lock(retired->second->mu);
        ++retired->second->discarded;
      }
      return;
    }
    Sweep& sweep = sweeps_.at(where->second.first);
    Chunk& c = sweep.chunks[where->second.second];
    if (c.done || r.server_id != c.server) {
      std::lock_guard<std::mutex> lock(sweep.state->mu);
      ++sweep.state->discarded;  // a duplicate: never merged
      return;
    }
    const Status st = r.ToStatus();
    if (st.code() == StatusCode::kUnavailable ||
        (st.code() == StatusCode::kCancelled && !sweep.state->cancel_requested)) {
      // Busy, draining or shutting down: send the chunk to another server.
      c.refused.insert(c.server);
      c.server.clear();
      c.not_before = Clock::now() + std::chrono::milliseconds(std::min<uint32_t>(50u << std::min(c.attempts, 5u), 1000));
      return;
    }
    if (!st.ok()) {
      FailSweep(sweep, st);
      return;
    }
    // The one parse of a chunk's result: merged as documents, printed (if at all) by the caller.
    nlohmann::json doc = nlohmann::json::parse(r.result_json, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded()) {
      FailSweep(sweep, Internal("server " + r.server_id + ": job " + std::to_string(job_id) + ": malformed result JSON"));
      return;
    }
    c.done = true;
    c.doc = std::move(doc);
    c.points_done = c.points_total;
    ++sweep.done_count;
    {
      std::lock_guard<std::mutex> lock(sweep.state->mu);
      ChunkReport& rep = sweep.state->chunks[c.index];
      rep.server_id = c.server;
      rep.attempts = c.attempts;
      rep.done = true;
    }
    PublishProgress(sweep);
    if (sweep.done_count == sweep.chunks.size()) {
      std::vector<nlohmann::json> parts;
      parts.reserve(sweep.chunks.size());
      for (Chunk& ch : sweep.chunks) parts.push_back(std::move(ch.doc));
      StatusOr<nlohmann::json> merged = jobs::MergeResultDocuments(sweep.request.kind, std::move(parts));
      Retire(sweep);
      const wire::JobRequestValue last = std::move(c.request);
      if (merged.ok() && sweep.conclusion.handoff)
        sweep.conclusion.handoff->Close(std::move(merged).value());  // its concluder finishes the job
      else if (merged.ok()) sweep.state->Finish(Status::Ok(), std::move(merged).value());
      else sweep.state->Finish(merged.status(), nlohmann::json());
      const uint64_t id = sweep.state->sweep_id;
      sweeps_.erase(id);
      (void)e_->requests.Unregister(last);  // after waking the waiter: latency
    } else {
      (void)e_->requests.Unregister(c.request);  // done: never replayed to a server
    }
  }

  // The kind's work after the merge (diagnose: the pair fits, the ranking) on
  // its own thread, not this DDS thread: seconds of computation. Started when the
  // sweep is split, it prepares the conclusion (diagnose: the model and the data
  // set up) while the servers compute the chunks, then waits for their merged
  // document. A server that concluded a whole job needs none (one chunk). The
  // client's destructor stops (between stages) and joins it.
  void StartConcluder(Sweep& sweep) {
    std::erase_if(concluders_, [](const Concluder& c) { return c.done->load(); });
    auto handoff = std::make_shared<Handoff>();
    sweep.conclusion.handoff = handoff;
    auto done = std::make_shared<std::atomic<bool>>(false);
    concluders_.push_back(Concluder{
        done, std::jthread([state = sweep.state, request = sweep.request, handoff, done](std::stop_token stop) {
          const StatusOr<std::unique_ptr<const jobs::Conclusion>> c = jobs::PrepareConclusion(request, stop);
          std::optional<nlohmann::json> doc = handoff->Wait(stop);
          if (doc) {  // else the sweep ended without it, and said why
            const Status s = !c.ok() ? c.status() : *c ? jobs::Conclude(**c, &*doc, stop) : Status::Ok();
            if (s.ok()) state->Finish(Status::Ok(), std::move(*doc));
            else state->Finish(s, nlohmann::json());
          }
          *done = true;
        })});
  }

  void PublishProgress(const Sweep& sweep) {
    Progress p;
    p.chunk_count = static_cast<uint32_t>(sweep.chunks.size());
    p.chunks_done = sweep.done_count;
    for (const Chunk& c : sweep.chunks) {
      p.done += std::min(c.points_done, c.points_total);
      p.total += c.points_total;
    }
    sweep.state->SetProgress(p);
  }

  // Moves a sweep's job ids from by_job_ to retired_, where late results are counted.
  void Retire(Sweep& sweep) {
    for (const Chunk& c : sweep.chunks) {
      by_job_.erase(c.request.header.job_id);
      if (retired_.size() >= kMaxRetired) retired_.erase(retired_.begin());
      retired_[c.request.header.job_id] = sweep.state;
    }
  }

  void DisposeOutstanding(Sweep& sweep) {
    for (Chunk& c : sweep.chunks)
      if (!c.done && c.attempts > 0) (void)e_->requests.Dispose(c.request);  // cancel on the server
  }

  // Ends a sweep with an error: its other chunks are cancelled on the servers.
  // The caller must not use `sweep` afterwards.
  void FailSweep(Sweep& sweep, const Status& status) {
    DisposeOutstanding(sweep);
    Retire(sweep);
    sweep.state->Finish(status, nlohmann::json());
    const uint64_t id = sweep.state->sweep_id;
    sweeps_.erase(id);
  }

  // Servers a chunk of `sweep` may go to now, least loaded first.
  std::vector<ServerInfo> Candidates(const std::string& target, size_t* seen_alive) {
    std::vector<ServerInfo> out;
    std::lock_guard<std::mutex> lock(board_mu_);
    size_t alive = 0;
    for (const auto& [id, s] : board_) {
      if (!s.alive) continue;
      ++alive;
      if (target != kAutoTarget && id != target) continue;
      if (s.info.state != wire::ServerState::kReady && s.info.state != wire::ServerState::kBusy) continue;
      out.push_back(s.info);
    }
    if (seen_alive) *seen_alive = alive;
    // Busy servers refuse new jobs: use them only if no server is ready.
    const bool any_ready = std::any_of(out.begin(), out.end(),
                                       [](const ServerInfo& s) { return s.state == wire::ServerState::kReady; });
    if (any_ready)
      out.erase(std::remove_if(out.begin(), out.end(),
                               [](const ServerInfo& s) { return s.state != wire::ServerState::kReady; }),
                out.end());
    return out;
  }

  bool ServerAlive(const std::string& id) {
    std::lock_guard<std::mutex> lock(board_mu_);
    auto it = board_.find(id);
    return it != board_.end() && it->second.alive;
  }

  Clock::time_point FirstAliveSince() {
    std::lock_guard<std::mutex> lock(board_mu_);
    Clock::time_point first = Clock::time_point::max();
    for (const auto& [id, s] : board_)
      if (s.alive) first = std::min(first, s.alive_since);
    return first;
  }

  void Schedule() {
    const Clock::time_point now = Clock::now();
    std::vector<uint64_t> ids;
    for (const auto& [id, s] : sweeps_) ids.push_back(id);
    for (uint64_t id : ids) {
      Sweep& sweep = sweeps_.at(id);
      SweepState& st = *sweep.state;
      bool finished;
      {
        std::lock_guard<std::mutex> lock(st.mu);
        finished = st.finished;
      }
      if (st.cancel_requested || finished) {
        FailSweep(sweep, Cancelled("job " + std::to_string(id) + " cancelled"));
        continue;
      }
      if (now >= st.deadline) {
        std::string why;
        if (!sweep.split)
          why = sweep.target == kAutoTarget ? "no live aeromu server on DDS domain"
                                            : "server '" + sweep.target + "' is not live";
        else
          why = std::to_string(sweep.done_count) + " of " + std::to_string(sweep.chunks.size()) + " chunks done";
        FailSweep(sweep, Status(StatusCode::kDeadlineExceeded,
                                "job " + std::to_string(id) + " timed out: " + why));
        continue;
      }
      if (!Dispatch(sweep, now)) continue;  // sweep failed and was erased
    }
  }

  // An "auto" sweep that was sent and has had no server to go to for
  // loss_grace_ ends with kUnavailable, naming the servers it lost (true: it
  // failed and was erased). A sweep for a named server waits for it to come back.
  bool NoServerLeft(Sweep& sweep, Clock::time_point now, size_t alive) {
    if (sweep.target != kAutoTarget) return false;
    const bool sent = std::any_of(sweep.chunks.begin(), sweep.chunks.end(),
                                  [](const Chunk& c) { return c.attempts > 0; });
    if (!sent) return false;  // no server seen yet: wait for one, up to the timeout
    if (!sweep.no_server_since) sweep.no_server_since = now;
    if (now - *sweep.no_server_since < loss_grace_) return false;
    std::string lost;
    for (const std::string& id : sweep.lost) lost += (lost.empty() ? "" : ", ") + id;
    std::string why = alive == 0 ? "no live aeromu server left on DDS domain " + std::to_string(domain_)
                                 : "no aeromu server on DDS domain " + std::to_string(domain_) + " is accepting jobs";
    if (!lost.empty()) why += " (lost liveliness: " + lost + ")";
    why += "; " + std::to_string(sweep.done_count) + " of " + std::to_string(sweep.chunks.size()) + " chunks done";
    FailSweep(sweep, Status(StatusCode::kUnavailable, "job " + std::to_string(sweep.state->sweep_id) + ": " + why));
    return true;
  }

  // Splits (once) and sends every unassigned chunk; false if the sweep failed.
  bool Dispatch(Sweep& sweep, Clock::time_point now) {
    size_t alive = 0;
    std::vector<ServerInfo> servers = Candidates(sweep.target, &alive);
    if (!sweep.split) {
      if (servers.empty()) return true;
      if (sweep.target == kAutoTarget) {
        // Discovery may still be bringing in servers: wait a little for the board
        // to hold every matched status writer before choosing the chunk count.
        const StatusOr<uint32_t> writers = e_->status.MatchedWriters();
        if (writers.ok() && servers.size() < *writers && now - FirstAliveSince() < settle_) return true;
      }
      const int wanted = sweep.max_chunks > 0 ? sweep.max_chunks
                                              : (sweep.target == kAutoTarget ? jobs::AutoChunksPerServer(sweep.request.kind, kChunksPerServer) *
                                                                                   static_cast<int>(servers.size())
                                                                             : 1);
      const int n = std::min(wanted, static_cast<int>(jobs::kMaxChunkCount));  // servers refuse more
      const std::vector<jobs::JobRequest> parts = jobs::SplitJob(sweep.request, n);
      const uint64_t sweep_id = sweep.state->sweep_id;
      std::vector<ChunkReport> reports;
      for (size_t c = 0; c < parts.size(); ++c) {
        Chunk ch;
        ch.index = static_cast<uint32_t>(c);
        ch.request.job = parts[c];
        ch.request.header.client_id = client_id_;
        ch.request.header.job_id = parts.size() == 1 ? sweep_id : ++next_job_id_;
        ch.request.chunk = wire::ChunkInfoValue{sweep_id, ch.index, static_cast<uint32_t>(parts.size())};
        ch.points_total = std::max<uint64_t>(jobs::SweepPoints(parts[c]), 1);
        by_job_[ch.request.header.job_id] = {sweep_id, ch.index};
        reports.push_back(ChunkReport{ch.index, ch.request.header.job_id, "", 0, false});
        sweep.chunks.push_back(std::move(ch));
      }
      sweep.split = true;
      {
        std::lock_guard<std::mutex> lock(sweep.state->mu);
        sweep.state->chunks = reports;
      }
      if (parts.size() > 1 && jobs::HasConclusion(sweep.request.kind)) StartConcluder(sweep);
      PublishProgress(sweep);
    }
    // Failover: chunks whose server lost liveliness (or left) are unassigned.
    for (Chunk& c : sweep.chunks)
      if (!c.done && !c.server.empty() && !ServerAlive(c.server)) {
        sweep.lost.insert(c.server);
        c.server.clear();
      }
    if (servers.empty()) return !NoServerLeft(sweep, now, alive);
    sweep.no_server_since.reset();
    // In-flight chunks of this client per candidate, for balancing.
    std::vector<uint32_t> in_flight(servers.size(), 0);
    for (const auto& [id, other] : sweeps_)
      for (const Chunk& c : other.chunks)
        if (!c.done && !c.server.empty())
          for (size_t s = 0; s < servers.size(); ++s)
            if (servers[s].server_id == c.server) ++in_flight[s];
    // Automatic chunking pulls: a server holds at most one chunk of this
    // client at a time and gets the next when it delivers (its workers split
    // the chunk among themselves), so the work follows the servers' speed.
    const bool pull = sweep.max_chunks == 0 && sweep.target == kAutoTarget;
    for (Chunk& c : sweep.chunks) {
      if (c.done || !c.server.empty() || now < c.not_before) continue;
      std::vector<ServerInfo> pool;
      std::vector<uint32_t> pool_load;
      auto fill = [&](bool honour_refusals) {
        for (size_t s = 0; s < servers.size(); ++s)
          if ((!honour_refusals || !c.refused.count(servers[s].server_id)) && (!pull || in_flight[s] == 0)) {
            pool.push_back(servers[s]);
            pool_load.push_back(in_flight[s]);
          }
      };
      fill(true);
      if (pool.empty() && !c.refused.empty()) {  // every free server refused once: try them all again
        c.refused.clear();
        fill(false);
      }
      if (pool.empty()) break;  // pulling: every server holds a chunk
      const size_t pick = BalanceChunks(1, pool, pool_load).front();
      c.request.header.target_server = pool[pick].server_id;
      const Status w = e_->requests.Write(c.request);
      if (!w.ok()) {
        if (w.code() == StatusCode::kInvalidArgument) {  // exceeds an IDL bound: never sendable
          FailSweep(sweep, w);
          return false;
        }
        c.not_before = now + std::chrono::milliseconds(100);
        continue;
      }
      c.server = pool[pick].server_id;
      ++c.attempts;
      for (size_t s = 0; s < servers.size(); ++s)
        if (servers[s].server_id == c.server) ++in_flight[s];
      std::lock_guard<std::mutex> lock(sweep.state->mu);
      sweep.state->chunks[c.index].attempts = c.attempts;
    }
    return true;
  }

  const std::string client_id_;
  const uint32_t domain_;
  const std::chrono::milliseconds settle_;
  const std::chrono::milliseconds loss_grace_;
  std::unique_ptr<Entities> e_;
  std::shared_ptr<Notifier> notifier_;
  std::atomic<uint64_t> next_job_id_{0};
  std::atomic<bool> stop_{false};

  std::mutex mu_;
  std::vector<Incoming> incoming_;  // Guarded by mu_.

  mutable std::mutex board_mu_;
  std::map<std::string, ServerEntry> board_;  // Guarded by board_mu_.

  // DDS thread only.
  std::map<uint64_t, Sweep> sweeps_;
  std::map<uint64_t, std::pair<uint64_t, uint32_t>> by_job_;  // job id -> (sweep, chunk)
  std::map<uint64_t, std::shared_ptr<SweepState>> retired_;   // ended jobs' ids, for late results

  struct Concluder {
    std::shared_ptr<std::atomic<bool>> done;
    std::jthread thread;
  };
  std::vector<Concluder> concluders_;  // DDS thread only; joined after thread_ (declared after it)
  std::thread thread_;
};

}  // namespace

StatusOr<std::unique_ptr<Backend>> CreateDdsBackend(const ClientOptions& options) {
  return DdsBackend::Create(options);
}

}  // namespace aeromu::client::internal
