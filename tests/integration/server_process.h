// Test harness for the aeromu-server process (header-only, for tests only):
//  * ServerProcess starts `aeromu-server` as a child with the loopback Cyclone
//    config and a per-test domain id, waits (bounded) for its ServerStatus READY,
//    stops it by its PID (SIGTERM, then SIGKILL after a bounded wait), can
//    SIGKILL it, and never leaves a process behind (destructor; PR_SET_PDEATHSIG
//    when the test process dies without running it — so call Start from a
//    thread that outlives the server, e.g. the test body).
//  * TestClient is a small DDS client: send a request, cancel it, wait
//    (bounded) for its result, progress and server status.
// Every loop is bounded in time. Only the PID this harness forked is signalled.
//
// Needs the compile definitions AEROMU_SERVER_BINARY (path of aeromu-server)
// and AEROMU_SOURCE_DIR (repository root).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/common/status.h"
#include "idl/wire/wire.h"
#include "tests/common/raw_sample.h"

extern "C" char** environ;  // NOLINT

namespace aeromu::testing {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// Domain ids for server integration tests: kDomainBase + test index (tests/idl uses 171-179).
inline constexpr int kDomainBase = 180;

inline std::string LoopbackConfigPath() {
  return std::string(AEROMU_SOURCE_DIR) + "/tests/data/cyclonedds-loopback.xml";
}

inline std::string UniqueId(const std::string& prefix) {
  std::random_device rd;
  return prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(rd() % 1000000);
}

struct ServerOptions {
  int domain = kDomainBase;
  std::string server_id;  ///< Empty: a unique id is chosen.
  int threads = 2;
  int queue = 16;
  int cache_mb = 64;
  double status_period_s = 0.2;
  std::vector<std::string> extra_args;
  std::string log_file;   ///< Empty: /tmp/aeromu-server-<server_id>.log
  std::string dds_config;  ///< Empty: the loopback config.
  std::vector<std::pair<std::string, std::string>> env;  ///< Set in the child's environment.
};

class TestClient;

class ServerProcess {
 public:
  /// Forks and execs aeromu-server (stdout/stderr to options.log_file).
  static StatusOr<std::unique_ptr<ServerProcess>> Start(ServerOptions options) {
    if (options.server_id.empty()) options.server_id = UniqueId("srv");
    if (options.log_file.empty()) options.log_file = "/tmp/aeromu-server-" + options.server_id + ".log";
    std::vector<std::string> args = {AEROMU_SERVER_BINARY,
                                     "--dds-config", options.dds_config.empty() ? LoopbackConfigPath() : options.dds_config,
                                     "--domain", std::to_string(options.domain),
                                     "--server-id", options.server_id,
                                     "--threads", std::to_string(options.threads),
                                     "--queue", std::to_string(options.queue),
                                     "--cache-mb", std::to_string(options.cache_mb),
                                     "--status-period", std::to_string(options.status_period_s)};
    args.insert(args.end(), options.extra_args.begin(), options.extra_args.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_strings;
    for (char** e = environ; e && *e; ++e) {
      const std::string kv = *e;
      bool overridden = false;
      for (const auto& [k, v] : options.env) overridden |= kv.rfind(k + "=", 0) == 0;
      if (!overridden) env_strings.push_back(kv);
    }
    for (const auto& [k, v] : options.env) env_strings.push_back(k + "=" + v);
    std::vector<char*> envp;
    for (std::string& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int log_fd = ::open(options.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) return Status(StatusCode::kInternal, "cannot open " + options.log_file);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(log_fd);
      return Status(StatusCode::kInternal, "fork failed");
    }
    if (pid == 0) {  // child: only async-signal-safe calls until exec
      // A test process that crashes (no destructor runs) must not leave its
      // server behind: the kernel kills the child when the parent dies. The
      // getppid check closes the race with a parent that died before prctl.
      if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(126);
      ::dup2(log_fd, 1);
      ::dup2(log_fd, 2);
      ::execve(argv[0], argv.data(), envp.data());
      ::_exit(127);
    }
    ::close(log_fd);
    return std::unique_ptr<ServerProcess>(new ServerProcess(pid, std::move(options)));
  }

  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;
  ~ServerProcess() {
    if (running()) (void)Stop(5s);
  }

  pid_t pid() const { return pid_; }
  const std::string& server_id() const { return options_.server_id; }
  int domain() const { return options_.domain; }
  const std::string& log_file() const { return options_.log_file; }
  bool running() { return Poll(), !exit_status_.has_value(); }

  /// Sends SIGTERM, waits up to `grace`, then SIGKILLs. Returns the exit code
  /// (>= 0) or -signal if it died by a signal.
  int Stop(std::chrono::milliseconds grace = 20s) {
    if (!running()) return ExitCode();
    ::kill(pid_, SIGTERM);
    if (WaitExit(grace)) return ExitCode();
    Kill9();
    return ExitCode();
  }
  /// SIGKILL and reap (bounded: SIGKILL cannot be ignored).
  void Kill9() {
    if (!running()) return;
    ::kill(pid_, SIGKILL);
    (void)WaitExit(10s);
  }
  void Terminate() {
    if (running()) ::kill(pid_, SIGTERM);
  }
  /// Waits up to `timeout` for the process to exit; true if it did.
  bool WaitExit(std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (running()) {
      if (Clock::now() >= end) return false;
      std::this_thread::sleep_for(10ms);
    }
    return true;
  }
  int ExitCode() const {
    if (!exit_status_) return -1000;
    if (WIFEXITED(*exit_status_)) return WEXITSTATUS(*exit_status_);
    if (WIFSIGNALED(*exit_status_)) return -WTERMSIG(*exit_status_);
    return -1000;
  }

 private:
  ServerProcess(pid_t pid, ServerOptions options) : pid_(pid), options_(std::move(options)) {}
  void Poll() {
    if (exit_status_) return;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) exit_status_ = st;
  }
  pid_t pid_;
  ServerOptions options_;
  std::optional<int> exit_status_;
};

/// A DDS client for tests: one participant (loopback config), a request
/// writer, result/progress readers in its own partition, a status reader.
/// Not thread-safe; one test thread uses it.
class TestClient {
 public:
  /// `dds_config` empty: the loopback config. `identity` (DDS Security): requests
  /// go out in partition "request.<identity>" and the default client id is
  /// "<identity>-..." (docs/wire.md, Result ownership).
  static StatusOr<std::unique_ptr<TestClient>> Create(int domain, std::string client_id = {},
                                                      const std::string& dds_config = {},
                                                      const std::string& identity = {}) {
    auto c = std::unique_ptr<TestClient>(new TestClient());
    c->client_id_ = !client_id.empty() ? std::move(client_id)
                    : identity.empty() ? UniqueId("client")
                                       : identity + "-" + UniqueId("client");
    AEROMU_ASSIGN_OR_RETURN(c->participant_, wire::Participant::Create(
                                                 domain, dds_config.empty() ? LoopbackConfigPath() : dds_config));
    AEROMU_ASSIGN_OR_RETURN(c->request_topic_, wire::Topic<wire::JobRequestValue>::Create(*c->participant_));
    AEROMU_ASSIGN_OR_RETURN(c->result_topic_, wire::Topic<wire::JobResultValue>::Create(*c->participant_));
    AEROMU_ASSIGN_OR_RETURN(c->progress_topic_, wire::Topic<wire::JobProgressValue>::Create(*c->participant_));
    AEROMU_ASSIGN_OR_RETURN(c->status_topic_, wire::Topic<wire::ServerStatusValue>::Create(*c->participant_));
    AEROMU_ASSIGN_OR_RETURN(c->publisher_, wire::Publisher::Create(*c->participant_,
                                                                  identity.empty() ? wire::Qos()
                                                                                   : wire::PartitionQos(wire::RequestPartition(identity))));
    AEROMU_ASSIGN_OR_RETURN(c->writer_, wire::Writer<wire::JobRequestValue>::Create(
                                            *c->publisher_, *c->request_topic_, wire::JobRequestWriterQos()));
    AEROMU_ASSIGN_OR_RETURN(c->subscriber_, wire::Subscriber::Create(
                                                *c->participant_, wire::PartitionQos(wire::ClientPartition(c->client_id_))));
    AEROMU_ASSIGN_OR_RETURN(c->results_, wire::Reader<wire::JobResultValue>::Create(
                                             *c->subscriber_, *c->result_topic_, wire::JobResultQos()));
    AEROMU_ASSIGN_OR_RETURN(c->progress_, wire::Reader<wire::JobProgressValue>::Create(
                                              *c->subscriber_, *c->progress_topic_, wire::JobProgressQos()));
    AEROMU_ASSIGN_OR_RETURN(c->status_, wire::Reader<wire::ServerStatusValue>::Create(
                                            *c->participant_, *c->status_topic_, wire::ServerStatusReaderQos()));
    return c;
  }

  const std::string& client_id() const { return client_id_; }

  /// A request header addressed to `server_id` with a fresh job id.
  wire::RequestHeaderValue NextHeader(const std::string& server_id) {
    return wire::RequestHeaderValue{client_id_, ++last_job_id_, server_id};
  }

  /// Waits (bounded) until a server's request reader matched our writer.
  Status WaitForServer(std::chrono::milliseconds timeout = 10s) { return writer_->WaitForReaders(1, timeout); }

  Status Send(const wire::JobRequestValue& request) { return writer_->Write(request); }

  /// Publishes `bytes` (a 4-byte encapsulation header, then the CDR body) on the
  /// request topic as they are: what a foreign or hostile peer can put on the wire.
  Status SendSerialised(const std::vector<unsigned char>& bytes) {
    if (!request_type_) {  // once: an unaddressed modes request to no server, which every server ignores
      wire::JobRequestValue own;
      own.header = NextHeader("no-such-server");
      own.job.kind = jobs::JobKind::kModes;
      AEROMU_ASSIGN_OR_RETURN(request_type_, TopicSertype(*participant_, *request_topic_, *writer_, own));
    }
    return WriteSerialised(*writer_, request_type_, bytes);
  }
  Status Cancel(const wire::JobRequestValue& request) { return writer_->Dispose(request); }
  Status Done(const wire::JobRequestValue& request) { return writer_->Unregister(request); }

  /// The result of `job_id`, waiting up to `timeout` (kDeadlineExceeded if none).
  StatusOr<wire::JobResultValue> WaitResult(uint64_t job_id, std::chrono::milliseconds timeout = 60s) {
    const auto end = Clock::now() + timeout;
    for (;;) {
      Drain();
      auto it = results_by_job_.find(job_id);
      if (it != results_by_job_.end()) return it->second;
      if (Clock::now() >= end)
        return Status(StatusCode::kDeadlineExceeded, "no result for job " + std::to_string(job_id));
      std::this_thread::sleep_for(5ms);
    }
  }
  /// True if a result for `job_id` arrives within `timeout`.
  bool GotResultWithin(uint64_t job_id, std::chrono::milliseconds timeout) {
    return WaitResult(job_id, timeout).ok();
  }
  /// Every progress sample received so far for `job_id`.
  const std::vector<wire::JobProgressValue>& Progress(uint64_t job_id) {
    Drain();
    return progress_by_job_[job_id];
  }

  /// Waits up to `timeout` for the latest progress sample of `job_id` to
  /// satisfy `pred`; false if none did in time.
  bool WaitProgress(uint64_t job_id, const std::function<bool(const wire::JobProgressValue&)>& pred,
                    std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    for (;;) {
      const auto& got = Progress(job_id);
      if (!got.empty() && pred(got.back())) return true;
      if (Clock::now() >= end) return false;
      std::this_thread::sleep_for(5ms);
    }
  }

  /// Waits up to `timeout` for a status of `server_id` satisfying `pred`.
  StatusOr<wire::ServerStatusValue> WaitStatus(const std::string& server_id,
                                               const std::function<bool(const wire::ServerStatusValue&)>& pred,
                                               std::chrono::milliseconds timeout = 15s) {
    const auto end = Clock::now() + timeout;
    for (;;) {
      Drain();
      auto it = statuses_.find(server_id);
      if (it != statuses_.end() && pred(it->second)) return it->second;
      if (Clock::now() >= end)
        return Status(StatusCode::kDeadlineExceeded, "no matching status from " + server_id);
      std::this_thread::sleep_for(10ms);
    }
  }
  Status WaitReady(const std::string& server_id, std::chrono::milliseconds timeout = 15s) {
    auto s = WaitStatus(server_id, [](const wire::ServerStatusValue& v) { return v.state == wire::ServerState::kReady; },
                        timeout);
    return s.ok() ? Status::Ok() : s.status();
  }
  std::optional<wire::ServerStatusValue> LastStatus(const std::string& server_id) {
    Drain();
    auto it = statuses_.find(server_id);
    if (it == statuses_.end()) return std::nullopt;
    return it->second;
  }

 private:
  TestClient() = default;
  void Drain() {
    for (int round = 0; round < 100; ++round) {  // bounded
      bool any = false;
      if (auto s = results_->Take(64); s.ok())
        for (auto& r : *s)
          if (r.valid() && r.value.header.client_id == client_id_) {
            results_by_job_[r.value.header.job_id] = r.value;
            any = true;
          }
      if (auto s = progress_->Take(64); s.ok())
        for (auto& p : *s)
          if (p.valid() && p.value.header.client_id == client_id_) {
            progress_by_job_[p.value.header.job_id].push_back(p.value);
            any = true;
          }
      if (auto s = status_->Take(64); s.ok())
        for (auto& st : *s)
          if (st.valid()) {
            statuses_[st.value.server_id] = st.value;
            any = true;
          }
      if (!any) return;
    }
  }

  std::string client_id_;
  uint64_t last_job_id_ = 0;
  std::optional<wire::Participant> participant_;
  std::optional<wire::Topic<wire::JobRequestValue>> request_topic_;
  std::optional<wire::Topic<wire::JobResultValue>> result_topic_;
  std::optional<wire::Topic<wire::JobProgressValue>> progress_topic_;
  std::optional<wire::Topic<wire::ServerStatusValue>> status_topic_;
  std::optional<wire::Publisher> publisher_;
  std::optional<wire::Writer<wire::JobRequestValue>> writer_;
  const ddsi_sertype* request_type_ = nullptr;  ///< SendSerialised's, found on first use
  std::optional<wire::Subscriber> subscriber_;
  std::optional<wire::Reader<wire::JobResultValue>> results_;
  std::optional<wire::Reader<wire::JobProgressValue>> progress_;
  std::optional<wire::Reader<wire::ServerStatusValue>> status_;
  std::map<uint64_t, wire::JobResultValue> results_by_job_;
  std::map<uint64_t, std::vector<wire::JobProgressValue>> progress_by_job_;
  std::map<std::string, wire::ServerStatusValue> statuses_;
};

/// Waits (bounded) for `server`'s ServerStatus READY as seen by `client`;
/// fails at once, naming the exit code and the log, if the process exits first.
inline Status WaitServerReady(ServerProcess& server, TestClient& client,
                              std::chrono::milliseconds timeout = 20s) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    if (!server.running())
      return Status(StatusCode::kUnavailable, "aeromu-server exited with code " + std::to_string(server.ExitCode()) +
                                                  " before READY; log: " + server.log_file());
    if (client.WaitReady(server.server_id(), 100ms).ok()) return Status::Ok();
  }
  return Status(StatusCode::kDeadlineExceeded, "aeromu-server " + server.server_id() + " not READY; log: " +
                                                   server.log_file());
}

}  // namespace aeromu::testing
