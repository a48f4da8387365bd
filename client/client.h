// aeromu::client: submit compute jobs to aeromu servers over DDS (or run them
// in-process), with progress, cancellation, timeouts, discovery of live
// servers, sweeps split across servers and failover. See docs/client.md.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/status.h"
#include "idl/wire/values.h"
#include "jobs/job.h"
#include "jobs/job_limits.h"

namespace aeromu::client {

namespace internal {
struct SweepState;
class Backend;
}  // namespace internal

struct ClientOptions {
  /// Cyclone configuration: a file path, a file:// URI or inline XML. Empty:
  /// CYCLONEDDS_URI. With neither (and !embedded) Create fails with
  /// kFailedPrecondition; Cyclone's built-in default is never used.
  std::string dds_config;
  /// DDS domain id (0..230); must be the servers' domain.
  uint32_t domain = 0;
  /// Unique per process; empty = "<host>-<pid>-<random>" ("<identity>-<host>-..."
  /// with an identity). <= 128 bytes.
  std::string client_id;
  /// DDS Security identity (the certificate's name given to deploy/gen-certs.sh);
  /// empty: AEROMU_DDS_IDENTITY, the variable deploy/cyclonedds/secure.xml reads.
  /// With one, requests go out in partition "request.<identity>" and client_id
  /// must be "<identity>-..." (the permissions let the identity read results
  /// only there; docs/wire.md, Result ownership). Ignored when embedded.
  std::string identity;
  /// Run jobs in this process on the server's job executor (jobs::Executor)
  /// instead of over DDS. No participant is created.
  bool embedded = false;
  /// Worker threads of the embedded mode; 0 = std::thread::hardware_concurrency().
  int embedded_threads = 0;
  /// How long a server must have been seen before a sweep is split when fewer
  /// servers are on the board than status writers are matched (discovery still
  /// in progress). Also the grace after which a server counts as able to reply
  /// although its result writer has not been matched yet.
  std::chrono::milliseconds discovery_settle{300};
  /// A job for "auto" that was sent to a server fails with kUnavailable ("no live
  /// aeromu server left ...") once no server it may use has been live for this long
  /// (a server counts as dead about 1 s after it stops, by its ServerStatus
  /// liveliness lease), instead of waiting for its whole timeout. A job never
  /// sent (no server seen yet) still waits for a server up to its timeout.
  std::chrono::milliseconds server_loss_grace{2000};
  /// Per-job compute bounds, checked on the whole request by Submit in both
  /// modes (kInvalidArgument, the message aeromu-server gives for the same
  /// request with its default limits).
  jobs::JobLimits limits;
};

/// One entry of the ServerStatus board.
struct ServerInfo {
  std::string server_id;
  std::string version;
  wire::ServerState state = wire::ServerState::kStarting;
  uint32_t threads = 0;
  uint32_t queue_length = 0;
  uint32_t queue_capacity = 0;
  uint64_t jobs_completed = 0;
  double uptime_s = 0.0;
};

/// Progress of a whole submitted job (all chunks together).
struct Progress {
  uint64_t done = 0;   ///< Points done (sum over chunks, as reported by the servers).
  uint64_t total = 0;  ///< Points in total; 0 while unknown.
  uint32_t chunks_done = 0;
  uint32_t chunk_count = 0;  ///< 0 until the job has been split.
};

/// Where one chunk of a finished (or running) job was computed.
struct ChunkReport {
  uint32_t index = 0;
  uint64_t job_id = 0;     ///< The chunk's own DDS job id.
  std::string server_id;   ///< Server whose result was accepted ("local" when embedded).
  uint32_t attempts = 0;   ///< Times the chunk was sent (1 = no failover).
  bool done = false;
};

/// "auto": every live server (the sweep is split across them).
inline constexpr const char* kAutoTarget = "auto";

struct SubmitOptions {
  /// "auto" (or empty): split across all live servers, fail over between them.
  /// Otherwise one server id: every chunk runs there, no failover (the job
  /// waits for that server to come back, bounded by `timeout`).
  std::string target = kAutoTarget;
  /// Bound on the whole job, including waiting for a first server. When it
  /// passes the job is cancelled on the servers and Wait returns kDeadlineExceeded.
  std::chrono::milliseconds timeout{std::chrono::minutes(10)};
  /// Called on the client's internal thread after every progress change. Must
  /// be quick and must not call Wait() (it may call Cancel()).
  std::function<void(const Progress&)> on_progress;
  /// Upper bound on the number of chunks; 0 = automatic: 4 chunks per live
  /// server, handed out one at a time per server as each finishes its last one,
  /// so faster or less loaded servers take more (embedded: the executor's rule,
  /// 4 per worker or 2048 points per chunk).
  /// N > 0: N chunks sent at once, balanced by queue length and threads.
  /// 1 = never split. Only frf, murs, muval and diagnose are split (jobs::IsSplittable;
  /// diagnose: 1 chunk per live server when automatic, jobs::AutoChunksPerServer).
  int max_chunks = 0;
};

/// A submitted job. Copyable; copies share the job. Thread-safe: Wait, Cancel
/// and the accessors may be called from any thread, also after the Client is gone
/// (a job still running then ends with kCancelled).
class JobHandle {
 public:
  /// Blocks until the job ends or `deadline` passes, and returns the result
  /// document (the CLI's --json output, chunks merged in chunk order). A passing
  /// `deadline` returns kDeadlineExceeded and leaves the job running; the job's
  /// own SubmitOptions::timeout ends it.
  StatusOr<std::string> Wait(std::chrono::steady_clock::time_point deadline) const;
  /// Blocks until the job ends (bounded by its SubmitOptions::timeout).
  StatusOr<std::string> Wait() const;
  /// As Wait(deadline), as a jobs::JobResult {status, json}.
  jobs::JobResult WaitResult(std::chrono::steady_clock::time_point deadline) const;
  /// As Wait(deadline), the document itself: parsed once from each server's
  /// reply (never in embedded mode), so a caller that reads fields parses nothing.
  StatusOr<nlohmann::json> WaitDocument(std::chrono::steady_clock::time_point deadline) const;

  /// Asks for cancellation: chunks are disposed on the servers (docs/wire.md),
  /// Wait returns kCancelled. No effect on a finished job.
  void Cancel() const;

  bool done() const;
  /// job_id of the whole job (= chunk.sweep_id on the wire).
  uint64_t sweep_id() const;
  Progress progress() const;
  std::vector<ChunkReport> chunks() const;
  /// Results received for a chunk that was already done or had been reassigned
  /// to another server, and therefore discarded (failover duplicates).
  uint32_t discarded_results() const;

 private:
  friend class Client;
  explicit JobHandle(std::shared_ptr<internal::SweepState> state) : state_(std::move(state)) {}
  std::shared_ptr<internal::SweepState> state_;
};

/// A connection to the aeromu servers of one DDS domain (or an embedded server).
///
/// Thread safety: Submit, LiveServers and WaitForServers may be called from any
/// number of threads at once. The Client owns one internal thread, which does all
/// DDS reading and writing and runs the progress callbacks. Move-only; destroying
/// it cancels its unfinished jobs (disposes them on the servers) and joins the
/// thread; it must not be destroyed from a progress callback.
class Client {
 public:
  static StatusOr<Client> Create(ClientOptions options);
  Client(Client&&) noexcept;
  Client& operator=(Client&&) noexcept;
  ~Client();

  /// Submits a job and returns at once. Fails only on an invalid request
  /// (kInvalidArgument, naming the field) or an unknown target; everything else
  /// (no server yet, server lost, job error) is reported by JobHandle::Wait.
  StatusOr<JobHandle> Submit(const jobs::JobRequest& request, SubmitOptions options = {});

  /// Servers whose ServerStatus instance is alive (liveliness lost, disposed or
  /// unregistered = dead), sorted by id. Embedded: one entry, "local".
  std::vector<ServerInfo> LiveServers() const;
  /// Waits (bounded) until at least `count` servers are live; kDeadlineExceeded otherwise.
  Status WaitForServers(size_t count, std::chrono::milliseconds timeout) const;

  const std::string& client_id() const;
  bool embedded() const;

 private:
  Client(std::unique_ptr<internal::Backend> backend, jobs::JobLimits limits);
  std::unique_ptr<internal::Backend> backend_;
  jobs::JobLimits limits_;
};

}  // namespace aeromu::client
