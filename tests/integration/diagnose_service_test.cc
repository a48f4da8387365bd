// The diagnose job kind on real aeromu-server processes on loopback
// (tests/integration/server_process.h starts and stops them by PID): the
// candidates split over two servers and concluded by the client give the
// embedded job's document byte for byte, and so does one named server that
// concludes itself; `aeromu diagnose --server auto` prints the embedded JSON;
// bad diagnose requests get a clear error naming the field, and the server
// stays up and serves the next job. A split job ended before its chunks are back
// (cancelled, or its client destroyed) ends its concluder too, which prepares the
// conclusion while the servers fit.
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/client.h"
#include "core/io/measured_frf.h"
#include "jobs/diagnose_document.h"
#include "jobs/diagnose_jobs.h"
#include "tests/common/cli_run.h"
#include "tests/common/diagnose_case.h"
#include "tests/integration/server_process.h"

namespace aeromu::client {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::ServerOptions;
using testing::ServerProcess;

// Domains of this file (client tests: 200-209, service tests: 210-214, 219-220).
constexpr int kDomainSplit = 215;
constexpr int kDomainBad = 216;
constexpr int kDomainEnded = 217;

std::unique_ptr<ServerProcess> StartServer(int domain, const std::string& id) {
  ServerOptions o;
  o.domain = domain;
  o.server_id = testing::UniqueId(id);
  o.threads = 1;
  auto s = ServerProcess::Start(o);
  EXPECT_TRUE(s.ok()) << s.status();
  return s.ok() ? std::move(s).value() : nullptr;
}

StatusOr<Client> MakeClient(int domain) {
  ClientOptions o;
  o.dds_config = testing::LoopbackConfigPath();
  o.domain = static_cast<uint32_t>(domain);
  return Client::Create(o);
}

StatusOr<json> RunOn(Client& client, const jobs::JobRequest& req, SubmitOptions so,
                   std::optional<JobHandle>* handle = nullptr) {
  so.timeout = 5min;
  AEROMU_ASSIGN_OR_RETURN(JobHandle h, client.Submit(req, so));
  if (handle) *handle = h;
  return h.WaitDocument(std::chrono::steady_clock::time_point::max());  // bounded by so.timeout
}

// The embedded job, the reference (the job's own test compares it with diagnosis::Diagnose).
const json& Embedded() {
  static const json doc = [] {
    ClientOptions o;
    o.embedded = true;
    o.embedded_threads = 2;
    auto client = Client::Create(o);
    EXPECT_TRUE(client.ok()) << client.status();
    StatusOr<json> d = RunOn(*client, testing::SmallDiagnosisRequest(), SubmitOptions{});
    EXPECT_TRUE(d.ok()) << d.status();
    return d.ok() ? *d : json();
  }();
  return doc;
}

TEST(DiagnoseService, CandidatesSplitOverTwoServersAreTheEmbeddedJob) {
  auto a = StartServer(kDomainSplit, "diag-a");
  auto b = StartServer(kDomainSplit, "diag-b");
  ASSERT_TRUE(a && b);
  auto client = MakeClient(kDomainSplit);
  ASSERT_TRUE(client.ok()) << client.status();
  ASSERT_TRUE(client->WaitForServers(2, 20s).ok());
  ASSERT_FALSE(Embedded().is_null());

  std::optional<JobHandle> h;
  StatusOr<json> split = RunOn(*client, testing::SmallDiagnosisRequest(), SubmitOptions{}, &h);
  ASSERT_TRUE(split.ok()) << split.status();
  EXPECT_EQ(split->dump(), Embedded().dump());  // the detail included
  ASSERT_TRUE(h.has_value());
  const std::vector<ChunkReport> chunks = h->chunks();
  ASSERT_EQ(chunks.size(), 2u);  // one chunk per server: each repeats the `none` fit
  std::set<std::string> servers;
  for (const ChunkReport& c : chunks) servers.insert(c.server_id);
  EXPECT_EQ(servers.size(), 2u);

  // One named server runs it whole and concludes it itself.
  SubmitOptions one;
  one.target = b->server_id();
  StatusOr<json> whole = RunOn(*client, testing::SmallDiagnosisRequest(), one);
  ASSERT_TRUE(whole.ok()) << whole.status();
  EXPECT_EQ(whole->dump(), Embedded().dump());

  // The CLI in server mode prints what it prints embedded.
  const std::string csv = ::testing::TempDir() + "/diagnose_service_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(csv) << io::FormatMeasuredFrf(testing::SmallDiagnosisRows());
  const std::string args = "diagnose " + testing::kKthModelPath + " --data " + csv +
                           " --averages 29 --holdout 12 --window none --candidates actuator,sensor_delay --json";
  const testing::CliRun local = testing::RunCli(args, "env -u CYCLONEDDS_URI ");
  const testing::CliRun dds = testing::RunCli(args + " --server auto --dds-config " + testing::LoopbackConfigPath() +
                                              " --domain " + std::to_string(kDomainSplit) + " --timeout 300");
  ASSERT_EQ(local.exit_code, 0) << local.err;
  ASSERT_EQ(dds.exit_code, 0) << dds.err;
  EXPECT_FALSE(json::parse(local.out).contains(jobs::kDiagnosisDetailKey));
  EXPECT_EQ(dds.out, local.out);
  std::remove(csv.c_str());
}

TEST(DiagnoseService, ASplitJobEndedBeforeItsChunksAreBackEndsItsConcluder) {
  auto a = StartServer(kDomainEnded, "diag-end-a");
  auto b = StartServer(kDomainEnded, "diag-end-b");
  ASSERT_TRUE(a && b);
  ASSERT_FALSE(Embedded().is_null());
  auto made = MakeClient(kDomainEnded);
  ASSERT_TRUE(made.ok()) << made.status();
  std::optional<Client> client(std::move(made).value());
  ASSERT_TRUE(client->WaitForServers(2, 20s).ok());
  SubmitOptions so;
  so.timeout = 5min;
  // Both chunks out: their concluder is preparing by then.
  auto wait_both_out = [](const JobHandle& h) {
    const auto until = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < until && h.chunks().size() < 2) std::this_thread::sleep_for(10ms);
    return h.chunks().size() == 2;
  };
  auto h = client->Submit(testing::SmallDiagnosisRequest(), so);
  ASSERT_TRUE(h.ok()) << h.status();
  ASSERT_TRUE(wait_both_out(*h));
  h->Cancel();
  const StatusOr<json> cancelled = h->WaitDocument(std::chrono::steady_clock::now() + 60s);
  EXPECT_EQ(cancelled.status().code(), StatusCode::kCancelled) << cancelled.status();

  // The same client concludes the next split job as the embedded one.
  StatusOr<json> next = RunOn(*client, testing::SmallDiagnosisRequest(), SubmitOptions{});
  ASSERT_TRUE(next.ok()) << next.status();
  EXPECT_EQ(next->dump(), Embedded().dump());

  // A client destroyed with a split job out: its destructor returns, the job ends cancelled.
  auto gone = client->Submit(testing::SmallDiagnosisRequest(), so);
  ASSERT_TRUE(gone.ok()) << gone.status();
  ASSERT_TRUE(wait_both_out(*gone));
  client.reset();
  const StatusOr<json> ended = gone->WaitDocument(std::chrono::steady_clock::now() + 60s);
  EXPECT_EQ(ended.status().code(), StatusCode::kCancelled) << ended.status();
}

TEST(DiagnoseService, BadRequestsGetClearErrorsAndTheServerStaysUp) {
  auto server = StartServer(kDomainBad, "diag-bad");
  ASSERT_TRUE(server);
  auto tc = testing::TestClient::Create(kDomainBad);
  ASSERT_TRUE(tc.ok()) << tc.status();
  ASSERT_TRUE(testing::WaitServerReady(*server, **tc).ok());
  ASSERT_TRUE((*tc)->WaitForServer().ok());

  struct Case {
    std::function<void(jobs::JobRequest&)> spoil;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {[](jobs::JobRequest& r) { r.diagnosis.averages = -4; }, "diagnosis.averages = -4"},
      {[](jobs::JobRequest& r) { r.diagnosis.candidates = {"gremlins"}; }, "diagnosis.candidates[0] = \"gremlins\""},
      {[](jobs::JobRequest& r) { r.diagnosis.aero_correction = ""; }, "diagnosis.aero_correction = \"\""},
      {[](jobs::JobRequest& r) { r.measured[2].coherence = 3.0; }, "row 3"},
      {[](jobs::JobRequest& r) { r.model_toml = "[structure\nnot toml"; }, "model"},
      {[](jobs::JobRequest& r) {
         r.measured.resize(1);
         r.diagnosis.holdout_speeds_m_s.clear();
       },
       "single airspeed"},
  };
  for (const Case& c : cases) {
    wire::JobRequestValue v;
    v.job = testing::SmallDiagnosisRequest();
    c.spoil(v.job);
    v.header = (*tc)->NextHeader(server->server_id());
    v.chunk = wire::ChunkInfoValue{v.header.job_id, 0, 1};
    ASSERT_TRUE((*tc)->Send(v).ok());
    StatusOr<wire::JobResultValue> r = (*tc)->WaitResult(v.header.job_id, 60s);
    ASSERT_TRUE(r.ok()) << c.expect << ": " << r.status();
    EXPECT_EQ(r->status, StatusCode::kInvalidArgument) << r->message;
    EXPECT_NE(r->message.find(c.expect), std::string::npos) << r->message;
    (void)(*tc)->Done(v);
  }
  ASSERT_TRUE(server->running());

  // The client refuses the request's own bad values before sending them.
  auto client = MakeClient(kDomainBad);
  ASSERT_TRUE(client.ok()) << client.status();
  jobs::JobRequest bad = testing::SmallDiagnosisRequest();
  bad.diagnosis.aero_correction_degree = 9;
  const StatusOr<JobHandle> refused = client->Submit(bad);
  EXPECT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.status().message().find("diagnosis.aero_correction_degree = 9"), std::string::npos);

  // Still serving: the next (good) diagnosis, and its status READY.
  ASSERT_TRUE(client->WaitForServers(1, 20s).ok());
  jobs::JobRequest good = testing::SmallDiagnosisRequest();
  good.diagnosis.candidates = {"sensor_delay"};
  good.diagnosis.alpha_points = 0;
  StatusOr<json> ok = RunOn(*client, good, SubmitOptions{});
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ((*ok)["diagnosis"]["effects"][0], "sensor_delay");
  EXPECT_TRUE(server->running());
  EXPECT_TRUE((*tc)->WaitReady(server->server_id(), 10s).ok());
}

}  // namespace
}  // namespace aeromu::client
