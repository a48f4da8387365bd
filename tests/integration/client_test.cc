// aeromu::client and the aeromu CLI against real aeromu-server processes on
// loopback (tests/integration/server_process.h starts and stops them by PID):
// a client that starts first, a sweep shared by two servers, kill -9 of one
// server mid-sweep, cancellation, busy servers, and CLI server mode vs embedded.
#include <array>
#include <cstdlib>
#include <mutex>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/client.h"
#include "core/io/model_file.h"
#include "jobs/robust_jobs.h"
#include "jobs/run_job.h"
#include "tests/common/cli_run.h"
#include "tests/common/kth_jobs.h"
#include "tests/integration/server_process.h"

namespace aeromu::client {
namespace {

using namespace std::chrono_literals;
using testing::Clock;
using testing::ServerOptions;
using testing::ServerProcess;

// Domains of this file (tests/idl: 170-179, server tests: 180 + index).
constexpr int kDomainClientFirst = 201;
constexpr int kDomainTwoServers = 202;
constexpr int kDomainKill = 203;
constexpr int kDomainCancel = 204;
constexpr int kDomainCli = 205;
constexpr int kDomainBusy = 206;
constexpr int kDomainExample = 207;
constexpr int kDomainNoServer = 208;
constexpr int kDomainSettings = 200;
constexpr int kDomainNoise = 209;

const std::string kKth = std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml";
const std::string kGoland = std::string(AEROMU_SOURCE_DIR) + "/models/goland.toml";

jobs::JobRequest FrfRequest(int points) {
  jobs::JobRequest r;
  r.kind = jobs::JobKind::kFrf;
  r.model_toml = io::ReadTextFile(kKth).value();
  r.model_source = kKth;
  r.speeds_m_s = {10.0};
  for (int i = 0; i < points; ++i) r.frequencies_hz.push_back(0.5 + 0.001 * i);
  return r;
}

std::string Reference(const jobs::JobRequest& r) {
  aero::AeroTableCache cache;
  jobs::JobResult res = jobs::RunJob(r, &cache);
  EXPECT_TRUE(res.status.ok()) << res.status;
  return res.json;
}

StatusOr<Client> MakeClient(int domain) {
  ClientOptions o;
  o.dds_config = testing::LoopbackConfigPath();
  o.domain = static_cast<uint32_t>(domain);
  return Client::Create(o);
}

std::unique_ptr<ServerProcess> StartServer(int domain, const std::string& id, int threads = 1, int queue = 16) {
  ServerOptions o;
  o.domain = domain;
  o.server_id = testing::UniqueId(id);
  o.threads = threads;
  o.queue = queue;
  auto s = ServerProcess::Start(o);
  EXPECT_TRUE(s.ok()) << s.status();
  return s.ok() ? std::move(s).value() : nullptr;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Times the server logged job `job_id` of `client_id` as computed (status=OK).
int CountComputed(const std::string& log, const std::string& client_id, uint64_t job_id) {
  const std::string needle = "job client=" + client_id + " job=" + std::to_string(job_id) + " kind=";
  int n = 0;
  for (size_t pos = log.find(needle); pos != std::string::npos; pos = log.find(needle, pos + 1)) {
    const size_t eol = log.find('\n', pos);
    if (log.substr(pos, eol - pos).find("status=OK") != std::string::npos) ++n;
  }
  return n;
}

// Polls (bounded) until `pred` holds.
template <typename Pred>
bool WaitFor(Pred pred, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (!pred()) {
    if (Clock::now() >= end) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

// docs/client.md shows this function.
StatusOr<std::string> RunFrfOnTheServers(uint32_t domain, const std::string& model_toml) {
  aeromu::client::ClientOptions options;
  options.dds_config = "tests/data/cyclonedds-loopback.xml";  // empty: CYCLONEDDS_URI
  options.domain = domain;
  AEROMU_ASSIGN_OR_RETURN(aeromu::client::Client client, aeromu::client::Client::Create(options));

  aeromu::jobs::JobRequest request;
  request.kind = aeromu::jobs::JobKind::kFrf;
  request.model_toml = model_toml;
  request.speeds_m_s = {10.0};
  for (int i = 0; i < 200; ++i) request.frequencies_hz.push_back(0.5 + 0.1 * i);

  aeromu::client::SubmitOptions submit;  // target "auto": split over every live server
  submit.timeout = std::chrono::seconds(60);
  submit.on_progress = [](const aeromu::client::Progress& p) {
    std::fprintf(stderr, "%llu/%llu points\n", static_cast<unsigned long long>(p.done),
                 static_cast<unsigned long long>(p.total));
  };
  AEROMU_ASSIGN_OR_RETURN(aeromu::client::JobHandle job, client.Submit(request, submit));
  return job.Wait();  // the `aeromu frf --json` document; job.Cancel() from another thread stops it
}

TEST(ClientIntegration, DocumentationExample) {
  auto server = StartServer(kDomainExample, "example");
  ASSERT_NE(server, nullptr);
  StatusOr<std::string> json = RunFrfOnTheServers(kDomainExample, io::ReadTextFile(kKth).value());
  ASSERT_TRUE(json.ok()) << json.status();
  EXPECT_NE(json->find("\"sensors\""), std::string::npos);
}

TEST(ClientIntegration, ClientStartedBeforeServerCompletesWhenServerComesUp) {
  const jobs::JobRequest req = FrfRequest(400);
  auto client = MakeClient(kDomainClientFirst);
  ASSERT_TRUE(client.ok()) << client.status();
  SubmitOptions so;
  so.timeout = 60s;
  auto h = client->Submit(req, so);
  ASSERT_TRUE(h.ok()) << h.status();
  std::this_thread::sleep_for(800ms);
  EXPECT_FALSE(h->done());
  EXPECT_TRUE(client->LiveServers().empty());
  auto server = StartServer(kDomainClientFirst, "late");
  ASSERT_NE(server, nullptr);
  StatusOr<std::string> r = h->Wait(Clock::now() + 40s);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(*r, Reference(req));
  ASSERT_EQ(h->chunks().size(), 4u);  // automatic: 4 per live server
  for (const ChunkReport& c : h->chunks()) EXPECT_EQ(c.server_id, server->server_id());
}

TEST(ClientIntegration, TwoServersShareASweepIdenticalToOneServerAndRunJob) {
  auto s1 = StartServer(kDomainTwoServers, "share-a");
  auto s2 = StartServer(kDomainTwoServers, "share-b");
  ASSERT_TRUE(s1 && s2);
  auto client = MakeClient(kDomainTwoServers);
  ASSERT_TRUE(client.ok()) << client.status();
  ASSERT_TRUE(client->WaitForServers(2, 20s).ok());
  const jobs::JobRequest req = FrfRequest(3000);
  const std::string ref = Reference(req);

  auto both = client->Submit(req);
  ASSERT_TRUE(both.ok()) << both.status();
  StatusOr<std::string> merged = both->Wait(Clock::now() + 60s);
  ASSERT_TRUE(merged.ok()) << merged.status();
  EXPECT_EQ(*merged, ref);
  const std::vector<ChunkReport> chunks = both->chunks();
  ASSERT_EQ(chunks.size(), 8u);  // automatic: 4 per live server, pulled
  std::set<std::string> servers;
  for (const ChunkReport& c : chunks) {
    EXPECT_TRUE(c.done);
    EXPECT_EQ(c.attempts, 1u);
    servers.insert(c.server_id);
  }
  EXPECT_EQ(servers, (std::set<std::string>{s1->server_id(), s2->server_id()}));
  EXPECT_EQ(both->discarded_results(), 0u);

  SubmitOptions one;
  one.target = s1->server_id();
  auto single = client->Submit(req, one);
  ASSERT_TRUE(single.ok());
  StatusOr<std::string> alone = single->Wait(Clock::now() + 60s);
  ASSERT_TRUE(alone.ok()) << alone.status();
  EXPECT_EQ(*alone, *merged);
  ASSERT_EQ(single->chunks().size(), 1u);
  EXPECT_EQ(single->chunks()[0].server_id, s1->server_id());

  // Each chunk was computed exactly once, by the server the client accepted.
  s1->Stop();
  s2->Stop();
  const std::string log1 = ReadFile(s1->log_file()), log2 = ReadFile(s2->log_file());
  for (const ChunkReport& c : chunks) {
    EXPECT_EQ(CountComputed(log1, client->client_id(), c.job_id) + CountComputed(log2, client->client_id(), c.job_id),
              1)
        << "chunk " << c.index;
    const std::string& log = c.server_id == s1->server_id() ? log1 : log2;
    EXPECT_EQ(CountComputed(log, client->client_id(), c.job_id), 1) << "chunk " << c.index;
  }
}

TEST(ClientIntegration, MuvalWithItsUncertaintySettingsSharedByTwoServersIsRunJobs) {
  // Structure, realisation, alpha, coefficients and sensors travel over DDS
  // (idl UncertaintySettings) and the muval chunks of two servers merge to the
  // bits of the whole job in process.
  auto s1 = StartServer(kDomainSettings, "settings-a");
  auto s2 = StartServer(kDomainSettings, "settings-b");
  ASSERT_TRUE(s1 && s2);
  auto client = MakeClient(kDomainSettings);
  ASSERT_TRUE(client.ok()) << client.status();
  ASSERT_TRUE(client->WaitForServers(2, 20s).ok());
  jobs::JobRequest req;
  req.kind = jobs::JobKind::kMuval;
  req.model_toml = io::ReadTextFile(kKth).value();
  req.model_source = kKth;
  req.uncertainty.alpha = 0.13;
  req.uncertainty.structure = robust::UncertaintyStructure::kModalParticipation;
  req.uncertainty.realisation = robust::LftRealisation::kPaper;
  req.uncertainty.set = jobs::CoefficientSet::kListed;
  req.uncertainty.coefficients = {{1, 1, 3, 1.0}, {2, 1, 3, 1.0}, {jobs::CoefficientRange::kFlap, 1, 2, 1.0}};
  req.sensors = {"y1", "y3"};
  req.measured = testing::KthSyntheticMeasured();
  ASSERT_EQ(req.measured.size(), 180u);
  const std::string ref = Reference(req);
  const nlohmann::json doc = nlohmann::json::parse(ref);
  ASSERT_EQ(doc["uncertainty"]["structure"], "modal-participation");
  ASSERT_EQ(doc["uncertainty"]["realisation"], "paper");
  ASSERT_EQ(doc["uncertainty"]["coefficients"].size(), 8u);
  ASSERT_EQ(doc["points"].size(), 90u);  // y1 and y3 only

  auto h = client->Submit(req);
  ASSERT_TRUE(h.ok()) << h.status();
  StatusOr<std::string> merged = h->Wait(Clock::now() + 60s);
  ASSERT_TRUE(merged.ok()) << merged.status();
  EXPECT_EQ(*merged, ref);
  std::set<std::string> servers;
  for (const ChunkReport& c : h->chunks()) servers.insert(c.server_id);
  EXPECT_EQ(h->chunks().size(), 8u);
  EXPECT_EQ(servers.size(), 2u);

  // A model error names the file the client read, not the wire field.
  req.model_toml = "[structure\nnot = = toml";
  req.model_source = "/lab/wings/broken-wing.toml";
  auto bad = client->Submit(req);
  ASSERT_TRUE(bad.ok()) << bad.status();
  StatusOr<std::string> err = bad->Wait(Clock::now() + 30s);
  ASSERT_FALSE(err.ok());
  EXPECT_EQ(err.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(err.status().message().find("/lab/wings/broken-wing.toml"), std::string::npos) << err.status();
}

TEST(ClientIntegration, KillNineOfOneServerMidSweepCompletesOnTheOther) {
  auto a = StartServer(kDomainKill, "victim");
  auto b = StartServer(kDomainKill, "survivor");
  ASSERT_TRUE(a && b);
  auto client = MakeClient(kDomainKill);
  ASSERT_TRUE(client.ok()) << client.status();
  ASSERT_TRUE(client->WaitForServers(2, 20s).ok());
  const jobs::JobRequest req = FrfRequest(16000);
  SubmitOptions so;
  so.max_chunks = 16;
  so.timeout = 90s;
  auto h = client->Submit(req, so);
  ASSERT_TRUE(h.ok()) << h.status();
  // Kill the victim once it has delivered a chunk (so it holds queued ones).
  const std::string victim = a->server_id();
  ASSERT_TRUE(WaitFor(
      [&] {
        for (const ChunkReport& c : h->chunks())
          if (c.done && c.server_id == victim) return true;
        return false;
      },
      30s));
  a->Kill9();
  EXPECT_TRUE(WaitFor(
      [&] {
        for (const ServerInfo& s : client->LiveServers())
          if (s.server_id == victim) return false;
        return true;
      },
      5s))
      << "liveliness loss not seen";
  StatusOr<std::string> r = h->Wait(Clock::now() + 60s);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(*r, Reference(req));
  int moved = 0;
  for (const ChunkReport& c : h->chunks()) {
    EXPECT_TRUE(c.done);
    if (c.attempts > 1) {
      ++moved;
      EXPECT_EQ(c.server_id, b->server_id()) << "chunk " << c.index;
    }
  }
  EXPECT_GT(moved, 0);
  // The survivor computed each chunk it delivered exactly once.
  b->Stop();
  const std::string log = ReadFile(b->log_file());
  for (const ChunkReport& c : h->chunks())
    if (c.server_id == b->server_id()) {
      EXPECT_EQ(CountComputed(log, client->client_id(), c.job_id), 1);
    }
}

TEST(ClientIntegration, CancelThroughTheClient) {
  auto server = StartServer(kDomainCancel, "cancel");
  ASSERT_NE(server, nullptr);
  auto client = MakeClient(kDomainCancel);
  ASSERT_TRUE(client.ok()) << client.status();
  ASSERT_TRUE(client->WaitForServers(1, 20s).ok());
  SubmitOptions so;
  so.max_chunks = 16;
  std::atomic<int> callbacks{0};
  so.on_progress = [&](const Progress&) { ++callbacks; };
  // Seconds of mu problems on the server's one worker (16 speeds x 20
  // frequencies, all 42 coefficients): chunks are still queued when the first is done.
  jobs::JobRequest murs = testing::KthJob(jobs::JobKind::kMurs);
  murs.uncertainty.alpha = 0.13;
  murs.uncertainty.set = jobs::CoefficientSet::kAll;
  for (int i = 0; i < 16; ++i) murs.speeds_m_s.push_back(10.0 + 0.5 * i);
  for (int i = 0; i < 20; ++i) murs.frequencies_hz.push_back(1.0 + 0.5 * i);
  auto h = client->Submit(murs, so);
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(WaitFor([&] { return h->progress().chunks_done >= 1; }, 30s));
  const auto t0 = Clock::now();
  h->Cancel();
  StatusOr<std::string> r = h->Wait(Clock::now() + 10s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kCancelled) << r.status();
  EXPECT_LT(Clock::now() - t0, 2s);
  EXPECT_GT(callbacks.load(), 0);
  // The server dropped the disposed chunks instead of computing them.
  EXPECT_TRUE(WaitFor(
      [&] {
        auto live = client->LiveServers();
        return live.size() == 1 && live[0].queue_length == 0;
      },
      10s));
  server->Stop();
  EXPECT_NE(ReadFile(server->log_file()).find("cancelled by the client"), std::string::npos);
}

TEST(ClientIntegration, BusyServerRepliesAreRetriedUntilDone) {
  auto server = StartServer(kDomainBusy, "busy", /*threads=*/1, /*queue=*/1);
  ASSERT_NE(server, nullptr);
  auto client = MakeClient(kDomainBusy);
  ASSERT_TRUE(client.ok()) << client.status();
  ASSERT_TRUE(client->WaitForServers(1, 20s).ok());
  const jobs::JobRequest req = FrfRequest(2000);
  SubmitOptions so;
  so.max_chunks = 8;  // 8 chunks at once into a queue of 1: most are refused (UNAVAILABLE) first
  so.timeout = 60s;
  auto h = client->Submit(req, so);
  ASSERT_TRUE(h.ok());
  StatusOr<std::string> r = h->Wait(Clock::now() + 60s);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(*r, Reference(req));
  uint32_t resent = 0;
  for (const ChunkReport& c : h->chunks()) resent += c.attempts - 1;
  EXPECT_GT(resent, 0u);
}

TEST(ClientEmbedded, SplitSweepEqualsRunJobAndProgressReachesTotal) {
  ClientOptions o;
  o.embedded = true;
  o.embedded_threads = 2;
  auto client = Client::Create(o);
  ASSERT_TRUE(client.ok()) << client.status();
  const jobs::JobRequest req = FrfRequest(500);
  std::mutex mu;
  Progress last;
  SubmitOptions so;
  so.max_chunks = 7;
  so.on_progress = [&](const Progress& p) {
    std::lock_guard<std::mutex> lock(mu);
    last = p;
  };
  auto h = client->Submit(req, so);
  ASSERT_TRUE(h.ok());
  StatusOr<std::string> r = h->Wait(Clock::now() + 30s);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(*r, Reference(req));
  EXPECT_EQ(h->chunks().size(), 7u);
  std::lock_guard<std::mutex> lock(mu);
  EXPECT_EQ(last.done, 500u);
  EXPECT_EQ(last.total, 500u);
  EXPECT_EQ(last.chunks_done, 7u);
}

TEST(ClientEmbedded, CancelAndErrorsAndUnknownTarget) {
  ClientOptions o;
  o.embedded = true;
  o.embedded_threads = 1;
  auto client = Client::Create(o);
  ASSERT_TRUE(client.ok());
  SubmitOptions so;
  so.max_chunks = 64;
  auto h = client->Submit(FrfRequest(20000), so);
  ASSERT_TRUE(h.ok());
  h->Cancel();
  StatusOr<std::string> r = h->Wait(Clock::now() + 30s);
  EXPECT_EQ(r.status().code(), StatusCode::kCancelled) << r.status();

  jobs::JobRequest bad = FrfRequest(3);
  bad.sensors = {"nope"};
  auto e = client->Submit(bad);
  ASSERT_TRUE(e.ok());
  StatusOr<std::string> er = e->Wait(Clock::now() + 30s);
  EXPECT_EQ(er.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(er.status().message().find("nope"), std::string::npos) << er.status();

  SubmitOptions elsewhere;
  elsewhere.target = "some-server";
  EXPECT_EQ(client->Submit(bad, elsewhere).status().code(), StatusCode::kInvalidArgument);
}

TEST(ClientDds, NoServerTimesOutNamingTheCause) {
  auto client = MakeClient(kDomainNoServer);
  ASSERT_TRUE(client.ok()) << client.status();
  SubmitOptions so;
  so.timeout = 500ms;
  auto h = client->Submit(FrfRequest(3), so);
  ASSERT_TRUE(h.ok());
  const auto t0 = Clock::now();
  StatusOr<std::string> r = h->Wait(Clock::now() + 10s);
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(r.status().message().find("no live aeromu server"), std::string::npos) << r.status();
  EXPECT_LT(Clock::now() - t0, 2s);
  // Without any configuration the client refuses to start (never Cyclone's default).
  unsetenv("CYCLONEDDS_URI");
  EXPECT_EQ(Client::Create(ClientOptions{}).status().code(), StatusCode::kFailedPrecondition);
}

using testing::CliRun;

// The CLI without any DDS configuration (embedded server) or as given.
CliRun RunCli(const std::string& args, bool embedded) {
  return testing::RunCli(args, embedded ? "env -u CYCLONEDDS_URI " : "");
}

TEST(ClientIntegration, CliServerAutoJsonIdenticalToEmbedded) {
  auto s1 = StartServer(kDomainCli, "cli-a");
  auto s2 = StartServer(kDomainCli, "cli-b");
  ASSERT_TRUE(s1 && s2);
  const std::string remote = " --server auto --dds-config tests/data/cyclonedds-loopback.xml --domain " +
                             std::to_string(kDomainCli) + " --timeout 60";
  for (const std::string& args : {"frf " + kKth + " --speed 10 --freqs 0.5:20:0.05 --json",
                                   "flutter " + kGoland + " --speeds 100:160:1 --theory strip --json",
                                   "modes " + kGoland + " --json"}) {
    const CliRun local = RunCli(args, true);
    const CliRun dds = RunCli(args + remote, false);
    ASSERT_EQ(local.exit_code, 0) << args;
    ASSERT_EQ(dds.exit_code, 0) << args;
    EXPECT_FALSE(local.out.empty());
    EXPECT_EQ(dds.out, local.out) << args;
  }
  // --server ID, and a bad input named on the server path as well.
  const CliRun one = RunCli("modes " + kGoland + " --json --server " + s2->server_id() +
                                " --dds-config tests/data/cyclonedds-loopback.xml --domain " + std::to_string(kDomainCli),
                            false);
  EXPECT_EQ(one.exit_code, 0);
  const CliRun bad = RunCli("frf " + kKth + " --speed 10 --freqs 1:2:1 --sensor nope --json" + remote, false);
  EXPECT_NE(bad.exit_code, 0);
}

}  // namespace
}  // namespace aeromu::client

namespace aeromu::client {
namespace {

// Synthetic KTH data with a coherence column (2 speeds x 8 frequencies x 2 sensors).
std::string NoisyCsvFile() {
  jobs::JobRequest gen;
  gen.kind = jobs::JobKind::kMuval;
  gen.model_toml = io::ReadTextFile(kKth).value();
  gen.uncertainty.alpha = 0.13;
  gen.speeds_m_s = {12.0, 15.0};
  for (double f = 2.0; f <= 9.0 + 1e-9; f += 1.0) gen.frequencies_hz.push_back(f);
  gen.sensors = {"y1", "y3"};
  const auto csv = jobs::MakeSyntheticCsv(gen, 0.9, 0.0, 11);
  EXPECT_TRUE(csv.ok()) << csv.status();
  auto rows = io::ParseMeasuredFrf(csv.ok() ? *csv : std::string()).value();
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].coherence = 0.97 - 0.01 * static_cast<double>(i % 9);
  const std::string path = ::testing::TempDir() + "/client_noise_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(path) << io::FormatMeasuredFrf(rows);
  return path;
}

TEST(ClientIntegration, MuvalNoiseAndValidatedUncertaintyIdenticalOnServersAndEmbedded) {
  // The noise block, alpha(k), the weights and an uncertainty file travel over
  // DDS (ValidationSettings, UncertaintySettings.alpha_table / validated_model_hash);
  // two servers share the muval points and the documents are the embedded ones.
  auto s1 = StartServer(kDomainNoise, "noise-a");
  auto s2 = StartServer(kDomainNoise, "noise-b");
  ASSERT_TRUE(s1 && s2);
  const std::string csv = NoisyCsvFile();
  const std::string u_toml = ::testing::TempDir() + "/client_noise_" + std::to_string(::getpid()) + ".toml";
  const std::string remote = " --server auto --dds-config tests/data/cyclonedds-loopback.xml --domain " +
                             std::to_string(kDomainNoise) + " --timeout 120";
  const std::string muval = "muval " + kKth + " --data " + csv + " --noise coherence --averages 20";
  for (const std::string& args :
       {muval + " --confidence 0.9 --band 3:8 --alpha-intervals 4 --json",
        muval + " --estimate-weights --weight-groups mode --json", muval + " --write-uncertainty " + u_toml,
        "robust " + kKth + " --uncertainty " + u_toml + " --speeds 8:22:0.5 --json",
        "murs " + kKth + " --uncertainty " + u_toml + " --speeds 12:14:2 --freqs 2:4:1 --json"}) {
    const CliRun local = RunCli(args, true);
    const CliRun dds = RunCli(args + remote, false);
    ASSERT_EQ(local.exit_code, 0) << args << ": " << local.err;
    ASSERT_EQ(dds.exit_code, 0) << args << ": " << dds.err;
    EXPECT_FALSE(local.out.empty());
    EXPECT_EQ(dds.out, local.out) << args;
  }
  const nlohmann::json w = nlohmann::json::parse(RunCli(muval + " --estimate-weights --json", true).out);
  EXPECT_TRUE(w["weights"]["statement"].is_string());
  // A bad option is named on the server path as well.
  const CliRun bad = RunCli(muval + " --confidence 1.5 --json" + remote, false);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--confidence"), std::string::npos) << bad.err;
  std::remove(csv.c_str());
  std::remove(u_toml.c_str());
}

TEST(ClientEmbedded, UncertaintyFileGivesTheRobustSpeedOfTheSameAlphaAndWeightsByHand) {
  // muval --write-uncertainty, the file's weights edited to w = 0.5 on the flap,
  // then robust --uncertainty: the same robust flutter speed, bit for bit, as a
  // request that gives those coefficients, weights and alpha by hand; and an
  // alpha(k) table of one value gives the constant alpha's speed.
  const std::string csv = NoisyCsvFile();
  const std::string u_toml = ::testing::TempDir() + "/client_byhand_" + std::to_string(::getpid()) + ".toml";
  CliRun r = RunCli("muval " + kKth + " --data " + csv + " --alpha-intervals 0 --json --write-uncertainty " + u_toml, true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json mv = nlohmann::json::parse(r.out);
  const double alpha = mv["alpha_required"].get<double>();
  std::string text = ReadFile(u_toml);
  ASSERT_NE(text.find("alpha = "), std::string::npos) << text;
  for (std::size_t at = text.find("mode = \"flap\""); at != std::string::npos; at = text.find("mode = \"flap\"", at + 1)) {
    const std::size_t w = text.find("weight = 1", at);
    ASSERT_NE(w, std::string::npos);
    text.replace(w, 10, "weight = 0.5");
  }
  std::ofstream(u_toml) << text;
  r = RunCli("robust " + kKth + " --uncertainty " + u_toml + " --speeds 8:22:0.5 --json", true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json from_file = nlohmann::json::parse(r.out);

  jobs::JobRequest req;
  req.kind = jobs::JobKind::kRobust;
  req.model_toml = io::ReadTextFile(kKth).value();
  req.theory = aero::Theory::kLiftingLine;
  for (double u = 8.0; u <= 22.0 + 1e-9; u += 0.5) req.speeds_m_s.push_back(u);
  req.uncertainty.set = jobs::CoefficientSet::kListed;
  req.uncertainty.coefficients = {{1, 1, 3, 1.0}, {2, 1, 3, 1.0}, {3, 1, 3, 1.0}, {jobs::CoefficientRange::kFlap, 1, 3, 0.5}};
  req.uncertainty.structure = robust::UncertaintyStructure::kPerCoefficient;
  req.uncertainty.alpha = alpha;
  nlohmann::json by_hand = nlohmann::json::parse(Reference(req));
  ASSERT_TRUE(by_hand["robust_flutter_speed_m_s"].is_number());
  EXPECT_EQ(from_file["robust_flutter_speed_m_s"], by_hand["robust_flutter_speed_m_s"]);
  EXPECT_EQ(from_file["sweep"], by_hand["sweep"]);
  EXPECT_EQ(from_file["uncertainty"]["coefficients"], by_hand["uncertainty"]["coefficients"]);
  EXPECT_EQ(from_file["uncertainty"]["alpha"], alpha);

  // alpha(k) with one node = the constant alpha.
  const std::size_t a = text.find("alpha = ");
  const std::size_t eol = text.find('\n', a);
  text.replace(a, eol - a, "[alpha_table]\nk = [0.3]\nalpha = [" + nlohmann::json(alpha).dump() + "]");
  ASSERT_LT(text.find("[alpha_table]"), text.find("[validation]"));  // the last top-level key was alpha
  std::ofstream(u_toml) << text;
  r = RunCli("robust " + kKth + " --uncertainty " + u_toml + " --speeds 8:22:0.5 --json", true);
  ASSERT_EQ(r.exit_code, 0) << r.err << text;
  const nlohmann::json one_node = nlohmann::json::parse(r.out);
  EXPECT_EQ(one_node["uncertainty"]["alpha_table"]["alpha"].size(), 1u);
  EXPECT_EQ(one_node["robust_flutter_speed_m_s"], by_hand["robust_flutter_speed_m_s"]);
  EXPECT_EQ(one_node["sweep"], by_hand["sweep"]);

  // The file is for this model only, and --theory must agree with it.
  r = RunCli("robust " + kGoland + " --uncertainty " + u_toml, true);
  EXPECT_EQ(r.exit_code, 2);
  r = RunCli("robust " + kKth + " --uncertainty " + u_toml + " --theory strip", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("was validated with theory lifting-line"), std::string::npos) << r.err;
  r = RunCli("robust " + kKth + " --uncertainty " + u_toml + " --alpha 0.2", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
  std::remove(csv.c_str());
  std::remove(u_toml.c_str());
}

}  // namespace
}  // namespace aeromu::client
