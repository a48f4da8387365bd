// aeromu::wire on loopback (integration): participants use
// tests/data/cyclonedds-loopback.xml (lo only, multicast off, peer 127.0.0.1),
// taken from CYCLONEDDS_URI as set by CTest. Each test has its own domain id
// (171..189) and every wait is bounded in count and time. Samples are filtered
// by a per-process client id, so a concurrent run on the same host cannot
// confuse a test.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "idl/wire/wire.h"
#include "tests/common/raw_sample.h"
#include "tests/fuzz/cdr_type.h"

// Cyclone 0.10.2 leaks a 256-byte serialisation buffer when dds_write fails on
// an enum outside its literals (measured with LSan: one leak per such write; a
// sequence beyond its bound was refused without a leak in the isolated run).
// CycloneRejectsSampleBeyondIdlBound does both on purpose; our Writer never
// can, because ToC refuses such samples first. The suppression names only leaks allocated inside dds_write; libddsc
// has no frame pointers, so the slow unwinder is needed to see that frame.
// Both hooks are read only by the ASan/LSan build.
extern "C" const char* __lsan_default_suppressions() { return "leak:dds_write\n"; }
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace aeromu::wire {
namespace {

using namespace std::chrono_literals;

constexpr auto kWait = 5s;        // upper bound of any single wait
constexpr int kMaxRounds = 100;   // upper bound of any polling loop

std::string TestDataConfig() { return std::string(AEROMU_SOURCE_DIR) + "/tests/data/cyclonedds-loopback.xml"; }

// "" (= use CYCLONEDDS_URI, as CTest sets it) or, when run by hand, the file itself.
std::string LoopbackConfig() {
  const char* env = std::getenv("CYCLONEDDS_URI");
  return (env != nullptr && env[0] != '\0') ? std::string() : TestDataConfig();
}

std::string UniqueClientId() {
  std::random_device rd;
  return "test-" + std::to_string(::getpid()) + "-" + std::to_string(rd());
}

// Restores CYCLONEDDS_URI on scope exit.
class ScopedEnv {
 public:
  explicit ScopedEnv(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// Takes samples of `reader` until `want` samples pass `keep` or kWait passes.
template <typename V, typename Keep>
std::vector<Sample<V>> TakeUntil(const Participant& p, Reader<V>& reader, size_t want, Keep keep) {
  std::vector<Sample<V>> got;
  auto ws = WaitSet::Create(p);
  auto rc = ReadCondition::Create(reader);
  EXPECT_TRUE(ws.ok() && rc.ok());
  if (!ws.ok() || !rc.ok()) return got;
  EXPECT_TRUE(ws->Attach(*rc, 1).ok());
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  for (int round = 0; round < kMaxRounds && got.size() < want && std::chrono::steady_clock::now() < deadline;
       ++round) {
    auto woke = ws->Wait(std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now()));
    EXPECT_TRUE(woke.ok()) << woke.status();
    auto taken = reader.Take();
    EXPECT_TRUE(taken.ok()) << taken.status();
    if (!taken.ok()) break;
    for (auto& s : *taken) {
      if (keep(s)) got.push_back(std::move(s));
    }
  }
  return got;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

TEST(WireParticipant, CtestSetsLoopbackUri) {
  // tests/idl/CMakeLists.txt sets CYCLONEDDS_URI for every case; run by hand, export it too.
  const char* env = std::getenv("CYCLONEDDS_URI");
  ASSERT_NE(env, nullptr) << "CYCLONEDDS_URI is not set";
  EXPECT_EQ(std::string(env), "file://" + TestDataConfig());
}

TEST(WireParticipant, RefusesToStartWithoutConfig) {
  ScopedEnv env("CYCLONEDDS_URI");
  ::unsetenv("CYCLONEDDS_URI");
  StatusOr<Participant> p = Participant::Create(171);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(p.status().message().find("no Cyclone DDS configuration"), std::string::npos) << p.status();
  EXPECT_NE(p.status().message().find("CYCLONEDDS_URI"), std::string::npos) << p.status();
  EXPECT_NE(p.status().message().find("--dds-config"), std::string::npos) << p.status();

  ::setenv("CYCLONEDDS_URI", "", 1);  // set but empty counts as not set
  EXPECT_EQ(Participant::Create(171).status().code(), StatusCode::kFailedPrecondition);
}

TEST(WireParticipant, MissingConfigFileIsNamed) {
  StatusOr<Participant> p = Participant::Create(172, "/nonexistent/aeromu-dds.xml");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(p.status().message().find("/nonexistent/aeromu-dds.xml"), std::string::npos) << p.status();

  ScopedEnv env("CYCLONEDDS_URI");
  ::setenv("CYCLONEDDS_URI", "file:///nonexistent/env.xml", 1);
  p = Participant::Create(172);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("CYCLONEDDS_URI"), std::string::npos) << p.status();
}

TEST(WireParticipant, ExplicitPathAndEnvBothWork) {
  {
    StatusOr<Participant> p = Participant::Create(173, TestDataConfig());
    ASSERT_TRUE(p.ok()) << p.status();
    EXPECT_EQ(p->config(), "file://" + TestDataConfig());
    // A second participant of the same domain must agree on the configuration.
    StatusOr<Participant> same = Participant::Create(173, "file://" + TestDataConfig());
    EXPECT_TRUE(same.ok()) << same.status();
    StatusOr<Participant> other = Participant::Create(173, "<CycloneDDS/>");
    ASSERT_FALSE(other.ok());
    EXPECT_EQ(other.status().code(), StatusCode::kFailedPrecondition);
  }
  ScopedEnv env("CYCLONEDDS_URI");
  ::setenv("CYCLONEDDS_URI", ("file://" + TestDataConfig()).c_str(), 1);
  StatusOr<Participant> p = Participant::Create(173);  // the domain was released above
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_EQ(Participant::Create(231, TestDataConfig()).status().code(), StatusCode::kInvalidArgument);
}

// The loopback configuration as inline XML, with `from` replaced by `to`.
std::string EditedLoopbackXml(const std::string& from, const std::string& to) {
  std::ifstream in(TestDataConfig());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const size_t at = xml.find(from);
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  return xml;
}

TEST(WireParticipant, ExhaustedParticipantIndexIsExplained) {
  // Cyclone logs "Failed to find a free participant index" and returns a bare
  // DDS_RETCODE_ERROR. Here the only index is taken by a socket on its unicast
  // discovery port: MaxAutoParticipantIndex 1, because Cyclone 0.10.2 never
  // hands out the last index (its search loop counts one past the free index
  // it found and then compares that with the maximum).
  constexpr int kDomain = 195;
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = htons(static_cast<uint16_t>(7400 + 250 * kDomain + 10));
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0) << "port in use by another process";
  const std::string xml = EditedLoopbackXml("<MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>",
                                            "<MaxAutoParticipantIndex>1</MaxAutoParticipantIndex>");
  ASSERT_NE(xml.find("<MaxAutoParticipantIndex>1<"), std::string::npos);
  StatusOr<Participant> p = Participant::Create(kDomain, xml);
  ::close(fd);

  ASSERT_FALSE(p.ok());
  const std::string& m = p.status().message();
  EXPECT_NE(m.find("no free DDS participant index on this host for domain 195"), std::string::npos) << m;
  EXPECT_NE(m.find("Raise Discovery/MaxAutoParticipantIndex"), std::string::npos) << m;
  EXPECT_NE(m.find("Failed to find a free participant index"), std::string::npos) << m;  // Cyclone's own line
  // The same domain works once the index is free again.
  StatusOr<Participant> again = Participant::Create(kDomain, xml);
  EXPECT_TRUE(again.ok()) << again.status();
}

TEST(WireParticipant, UnknownInterfaceIsExplained) {
  const std::string xml = EditedLoopbackXml("<NetworkInterface name=\"lo\"", "<NetworkInterface name=\"aeromu-no-nic0\"");
  StatusOr<Participant> p = Participant::Create(196, xml);
  ASSERT_FALSE(p.ok());
  const std::string& m = p.status().message();
  EXPECT_NE(m.find("names a network interface this host does not have"), std::string::npos) << m;
  EXPECT_NE(m.find("aeromu-no-nic0"), std::string::npos) << m;
}

TEST(WireLoopback, RequestPublishedReceivedAndIdentical) {
  auto server = Participant::Create(174, LoopbackConfig());
  auto client = Participant::Create(174, LoopbackConfig());
  ASSERT_TRUE(server.ok()) << server.status();
  ASSERT_TRUE(client.ok()) << client.status();
  auto server_topic = Topic<JobRequestValue>::Create(*server);
  auto client_topic = Topic<JobRequestValue>::Create(*client);
  ASSERT_TRUE(server_topic.ok()) << server_topic.status();
  ASSERT_TRUE(client_topic.ok()) << client_topic.status();
  auto reader = Reader<JobRequestValue>::Create(*server, *server_topic, JobRequestReaderQos());
  auto writer = Writer<JobRequestValue>::Create(*client, *client_topic, JobRequestWriterQos());
  ASSERT_TRUE(reader.ok()) << reader.status();
  ASSERT_TRUE(writer.ok()) << writer.status();
  ASSERT_TRUE(writer->WaitForReaders(1, kWait).ok());  // docs/wire.md P5: wait for the match first
  ASSERT_TRUE(reader->WaitForWriters(1, kWait).ok());

  const std::string client_id = UniqueClientId();
  JobRequestValue req;
  jobs::JobRequest& j = req.job;
  req.header = {client_id, 1, "server-x"};
  j.kind = jobs::JobKind::kFlutter;
  j.model_toml.assign(1 << 20, 'm');  // 1 MiB: fragmented on the wire
  j.model_hash = "sha256:feed";
  for (int i = 0; i < 10000; ++i) j.speeds_m_s.push_back(10.0 + 0.01 * i);
  j.speeds_m_s[17] = std::numeric_limits<double>::quiet_NaN();
  j.frequencies_hz = {};
  j.sensors = {"y1", "y2"};
  j.theory = aero::Theory::kStrip;
  j.uncertainty = {jobs::CoefficientSet::kListed,
                   {{2, 1, 3, 0.5}, {jobs::CoefficientRange::kFlap, 1, jobs::CoefficientRange::kLastTerm, 1.0}},
                   robust::UncertaintyStructure::kModalParticipation,
                   0.13,
                   robust::LftRealisation::kPaper,
                   {{0.1, 0.2}, {0.3, 0.25}},
                   "0123456789abcdef"};
  j.validation = {robust::NoiseModel::kCoherence, 29, 0.9, 1.0, 12.0, 4, true, robust::WeightGrouping::kMode, 7};
  j.measured = {{15.0, 1.0, "y1", 1e-3, -4e-4, 0.95}};
  req.chunk = {1, 0, 1};
  j.envelope_min_speed_m_s = 7.25;
  j.envelope_max_frequency_hz = 41.5;
  j.model_source = std::string(kMaxSourceLength - 5, 'p') + ".toml";  // the bound, exactly
  ASSERT_TRUE(writer->Write(req).ok());

  auto got = TakeUntil(*server, *reader, 1, [&](const Sample<JobRequestValue>& s) {
    return s.valid() && s.value.header.client_id == client_id;
  });
  ASSERT_EQ(got.size(), 1u);
  const jobs::JobRequest& r = got[0].value.job;
  EXPECT_EQ(got[0].value.header, req.header);
  EXPECT_EQ(r.kind, j.kind);
  EXPECT_EQ(r.model_toml, j.model_toml);
  EXPECT_TRUE(SameBits(r.speeds_m_s, j.speeds_m_s));
  EXPECT_TRUE(std::isnan(r.speeds_m_s[17]));
  EXPECT_EQ(r.sensors, j.sensors);
  EXPECT_EQ(r.theory, j.theory);
  EXPECT_EQ(r.uncertainty, j.uncertainty);
  EXPECT_EQ(r.validation, j.validation);
  ASSERT_EQ(r.measured.size(), 1u);
  EXPECT_EQ(r.measured[0].coherence, 0.95);
  EXPECT_EQ(r.measured[0].sensor, "y1");
  EXPECT_EQ(r.measured[0].im, -4e-4);
  EXPECT_EQ(got[0].value.chunk, req.chunk);
  EXPECT_EQ(r.envelope_min_speed_m_s, j.envelope_min_speed_m_s);
  EXPECT_EQ(r.envelope_max_frequency_hz, j.envelope_max_frequency_hz);
  EXPECT_EQ(r.model_source, j.model_source);

  // Unregister = "done" (not alive, no writers), dispose = "cancel" (docs/wire.md P3).
  JobRequestValue cancel = req;
  cancel.header.job_id = 2;
  ASSERT_TRUE(writer->Write(cancel).ok());
  ASSERT_TRUE(writer->Unregister(req).ok());
  ASSERT_TRUE(writer->Dispose(cancel).ok());
  std::optional<dds_instance_state_t> job1, job2;
  // Job 2's valid sample may still be unread when its dispose arrives; then it carries
  // the DISPOSED state itself instead of an extra invalid sample.
  auto states = TakeUntil(*server, *reader, 2, [&](const Sample<JobRequestValue>& s) {
    if (s.value.header.client_id != client_id || s.info.instance_state == DDS_IST_ALIVE) return false;
    (s.value.header.job_id == 1 ? job1 : job2) = s.info.instance_state;
    return true;
  });
  ASSERT_EQ(states.size(), 2u);
  for (const auto& s : states) {
    if (s.value.header.job_id == 1) {
      EXPECT_FALSE(s.valid());  // unregister notification: key fields only
    }
  }
  EXPECT_EQ(job1, DDS_IST_NOT_ALIVE_NO_WRITERS);
  EXPECT_EQ(job2, DDS_IST_NOT_ALIVE_DISPOSED);
}

// A peer's JobRequest whose DHEADER leaves out the nested header (what fuzz_wire found on
// JobResult): Cyclone DDS 0.10 accepts it and its read would abort the server. The
// reader drops it, says so, and the next valid request still arrives.
TEST(WireLoopback, ASampleThatWouldAbortCycloneIsDroppedNotRead) {
  std::vector<Status> logged;
  SetLogHook([&](const Status& s) { logged.push_back(s); });
  {
    auto server = Participant::Create(170, LoopbackConfig());
    auto client = Participant::Create(170, LoopbackConfig());
    ASSERT_TRUE(server.ok() && client.ok());
    auto server_topic = Topic<JobRequestValue>::Create(*server);
    auto client_topic = Topic<JobRequestValue>::Create(*client);
    ASSERT_TRUE(server_topic.ok() && client_topic.ok());
    auto reader = Reader<JobRequestValue>::Create(*server, *server_topic, JobRequestReaderQos());
    auto writer = Writer<JobRequestValue>::Create(*client, *client_topic, JobRequestWriterQos());
    ASSERT_TRUE(reader.ok() && writer.ok());
    ASSERT_TRUE(writer->WaitForReaders(1, kWait).ok());
    ASSERT_TRUE(reader->WaitForWriters(1, kWait).ok());

    // The topic's sertype, from a sample of its own read back serialised on the client side.
    JobRequestValue first;
    first.header = {UniqueClientId(), 1, ""};
    auto st = testing::TopicSertype(*client, *client_topic, *writer, first);
    ASSERT_TRUE(st.ok()) << st.status();
    // A whole request (delimited XCDR2, little-endian) whose DHEADER is cut back until it leaves out a
    // nested struct but still holds the key (a sample without its key Cyclone drops itself).
    CSample<aeromu_JobRequest> c;
    ASSERT_TRUE(ToC(first, &c).ok());
    std::vector<unsigned char> body = fuzz::CdrType(aeromu_JobRequest_desc).Write(&c.c());
    ASSERT_GE(body.size(), 8u);
    std::vector<unsigned char> bytes = {0x00, 0x09, 0x00, 0x00};  // D_CDR2_LE
    bytes.insert(bytes.end(), body.begin(), body.end());
    {
      auto whole = testing::SerdataOf(*st, bytes);
      ASSERT_TRUE(whole.ok()) << "the whole sample is refused";
      ddsi_serdata_unref(*whole);
    }
    // As an older peer sends it: the bytes end where the DHEADER says.
    Status sent(StatusCode::kFailedPrecondition, "no truncation both accepted by Cyclone and caught by the guard");
    for (const auto& cut : fuzz::CdrType(aeromu_JobRequest_desc).CutsThatWouldAbort(body))
      if ((sent = testing::WriteSerialised(*writer, *st, cut)).ok()) break;
    ASSERT_TRUE(sent.ok()) << sent;

    const std::string client_id = UniqueClientId();
    JobRequestValue good;
    good.header = {client_id, 1, ""};
    good.job.kind = jobs::JobKind::kFlutter;
    ASSERT_TRUE(writer->Write(good).ok());
    auto got = TakeUntil(*server, *reader, 1, [&](const Sample<JobRequestValue>& s) {
      return s.valid() && s.value.header.client_id == client_id;
    });
    ASSERT_EQ(got.size(), 1u);
  }
  SetLogHook(nullptr);
  bool dropped = false;
  for (const auto& s : logged) dropped = dropped || s.message().find("would abort") != std::string::npos;
  EXPECT_TRUE(dropped) << logged.size() << " log lines";
}

TEST(WireLoopback, CycloneRejectsSampleBeyondIdlBound) {
  // The IDL bounds are enforced by Cyclone itself, not only by ToC.
  auto p = Participant::Create(175, LoopbackConfig());
  ASSERT_TRUE(p.ok()) << p.status();
  auto topic = Topic<JobRequestValue>::Create(*p);
  ASSERT_TRUE(topic.ok()) << topic.status();
  auto writer = Writer<JobRequestValue>::Create(*p, *topic, JobRequestWriterQos());
  ASSERT_TRUE(writer.ok()) << writer.status();
  std::vector<double> too_many(kMaxSweepPoints + 1, 1.0);
  CSample<aeromu_JobRequest> c;
  ASSERT_TRUE(ToC(JobRequestValue{}, &c).ok());
  c.c().speeds_m_s._length = c.c().speeds_m_s._maximum = static_cast<uint32_t>(too_many.size());
  c.c().speeds_m_s._buffer = too_many.data();
  EXPECT_LT(dds_write(writer->handle(), &c.c()), 0);

  // So are the enum ranges: one past the last literal is not serialised. (ToC
  // refuses both cases first, by name: Cyclone 0.10.2 leaks 256 bytes on every
  // write that fails in serialisation; see the LSan suppression above.)
  CSample<aeromu_JobRequest> e;
  ASSERT_TRUE(ToC(JobRequestValue{}, &e).ok());
  const uint32_t past_last = aeromu_LFT_PAPER + 1;
  std::memcpy(&e.c().uncertainty.realisation, &past_last, sizeof past_last);
  EXPECT_LT(dds_write(writer->handle(), &e.c()), 0);
}

TEST(WireLoopback, ResultsRoutedByClientPartition) {
  auto server = Participant::Create(176, LoopbackConfig());
  auto client = Participant::Create(176, LoopbackConfig());
  ASSERT_TRUE(server.ok() && client.ok());
  const std::string client_id = UniqueClientId();
  auto pub = Publisher::Create(*server, PartitionQos(ClientPartition(client_id)));
  auto mine = Subscriber::Create(*client, PartitionQos(ClientPartition(client_id)));
  auto other = Subscriber::Create(*client, PartitionQos(ClientPartition(client_id + "-other")));
  ASSERT_TRUE(pub.ok() && mine.ok() && other.ok());
  auto st = Topic<JobResultValue>::Create(*server);
  auto ct = Topic<JobResultValue>::Create(*client);
  ASSERT_TRUE(st.ok() && ct.ok());
  auto writer = Writer<JobResultValue>::Create(*pub, *st, JobResultQos());
  auto my_reader = Reader<JobResultValue>::Create(*mine, *ct, JobResultQos());
  auto other_reader = Reader<JobResultValue>::Create(*other, *ct, JobResultQos());
  ASSERT_TRUE(writer.ok() && my_reader.ok() && other_reader.ok());
  ASSERT_TRUE(my_reader->WaitForWriters(1, kWait).ok());
  EXPECT_EQ(*other_reader->MatchedWriters(), 0u);

  JobResultValue result;
  result.header = {client_id, 5, ""};
  result.server_id = "server-x";
  result.status = StatusCode::kNumericalIssue;
  result.message = "CHOLMOD: not positive definite";
  result.result_json = "{}";
  result.arrays = {{"omega", 3, 1, {1.0, 2.0, std::numeric_limits<double>::quiet_NaN()}}};
  ASSERT_TRUE(writer->Write(result).ok());
  auto got = TakeUntil(*client, *my_reader, 1, [&](const Sample<JobResultValue>& s) {
    return s.valid() && s.value.header.client_id == client_id;
  });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].value.ToStatus(), result.ToStatus());
  EXPECT_EQ(got[0].value.result_json, "{}");
  ASSERT_EQ(got[0].value.arrays.size(), 1u);
  EXPECT_TRUE(SameBits(got[0].value.arrays[0].data, result.arrays[0].data));
  auto none = other_reader->Take();
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->empty());
}

TEST(WireLoopback, LateJoinerGetsLastServerStatus) {
  auto server = Participant::Create(177, LoopbackConfig());
  ASSERT_TRUE(server.ok()) << server.status();
  auto st = Topic<ServerStatusValue>::Create(*server);
  ASSERT_TRUE(st.ok());
  auto writer = Writer<ServerStatusValue>::Create(*server, *st, ServerStatusWriterQos());
  ASSERT_TRUE(writer.ok()) << writer.status();
  const std::string server_id = UniqueClientId();
  ServerStatusValue status{server_id, "0.1.0", ServerState::kReady, 2, 0, 16, 0, 0.5, 0};
  ASSERT_TRUE(writer->Write(status).ok());
  status.queue_length = 3;
  status.state = ServerState::kBusy;
  ASSERT_TRUE(writer->Write(status).ok());

  auto client = Participant::Create(177, LoopbackConfig());  // joins after the writes
  ASSERT_TRUE(client.ok());
  auto ct = Topic<ServerStatusValue>::Create(*client);
  ASSERT_TRUE(ct.ok());
  auto reader = Reader<ServerStatusValue>::Create(*client, *ct, ServerStatusReaderQos());
  ASSERT_TRUE(reader.ok()) << reader.status();
  auto got = TakeUntil(*client, *reader, 1, [&](const Sample<ServerStatusValue>& s) {
    return s.valid() && s.value.server_id == server_id;
  });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].value, status);  // KEEP_LAST 1: only the latest
}

TEST(WireRaii, DeletingParticipantBeforeChildrenIsSafe) {
  std::vector<Status> logged;
  SetLogHook([&](const Status& s) { logged.push_back(s); });
  {
    std::optional<Participant> p;
    {
      auto created = Participant::Create(178, LoopbackConfig());
      ASSERT_TRUE(created.ok()) << created.status();
      p.emplace(std::move(created).value());
    }
    auto topic = Topic<JobProgressValue>::Create(*p);
    ASSERT_TRUE(topic.ok());
    auto writer = Writer<JobProgressValue>::Create(*p, *topic, JobProgressQos());
    auto reader = Reader<JobProgressValue>::Create(*p, *topic, JobProgressQos());
    auto ws = WaitSet::Create(*p);
    auto guard = GuardCondition::Create(*p);
    ASSERT_TRUE(writer.ok() && reader.ok() && ws.ok() && guard.ok());
    auto rc = ReadCondition::Create(*reader);
    ASSERT_TRUE(rc.ok());
    ASSERT_TRUE(ws->Attach(*guard, 7).ok());
    ASSERT_TRUE(guard->Trigger().ok());
    auto woke = ws->Wait(kWait);
    ASSERT_TRUE(woke.ok());
    ASSERT_EQ(*woke, std::vector<intptr_t>{7});
    EXPECT_TRUE(*guard->TakeTriggered());

    // Participant (and its domain, so the whole library) goes first ...
    p.reset();
    // ... the children's handles are dead: calls fail cleanly with a Status ...
    JobProgressValue progress;
    progress.header.client_id = "c";
    const Status w = writer->Write(progress);
    EXPECT_FALSE(w.ok());
    EXPECT_NE(w.message().find("Writer<JobProgress>::Write"), std::string::npos) << w;
    EXPECT_FALSE(reader->Take().ok());
    EXPECT_FALSE(guard->Trigger().ok());
    // ... and their destructors (end of scope) tolerate the deleted parent.
  }
  // Moved-from wrappers own nothing.
  {
    auto created = Participant::Create(178, LoopbackConfig());
    ASSERT_TRUE(created.ok()) << created.status();
    Participant a = std::move(created).value();
    Participant b = std::move(a);
    EXPECT_FALSE(a.valid());
    EXPECT_TRUE(b.valid());
    auto t = Topic<JobResultValue>::Create(b);
    ASSERT_TRUE(t.ok());
    b.Reset();  // explicit early delete of the participant only
  }
  SetLogHook(nullptr);
  EXPECT_TRUE(logged.empty()) << logged.front();
}

TEST(WireQos, ProfilesMatchBetweenWriterAndReader) {
  // Offered deadline/lease must not exceed the requested ones, and a
  // TRANSIENT_LOCAL reader needs a TRANSIENT_LOCAL writer; check each profile pair matches.
  auto p = Participant::Create(179, LoopbackConfig());
  ASSERT_TRUE(p.ok()) << p.status();
  auto progress = Topic<JobProgressValue>::Create(*p);
  auto result = Topic<JobResultValue>::Create(*p);
  auto status = Topic<ServerStatusValue>::Create(*p);
  ASSERT_TRUE(progress.ok() && result.ok() && status.ok());
  auto pw = Writer<JobProgressValue>::Create(*p, *progress, JobProgressQos());
  auto pr = Reader<JobProgressValue>::Create(*p, *progress, JobProgressQos());
  auto rw = Writer<JobResultValue>::Create(*p, *result, JobResultQos());
  auto rr = Reader<JobResultValue>::Create(*p, *result, JobResultQos());
  auto sw = Writer<ServerStatusValue>::Create(*p, *status, ServerStatusWriterQos());
  auto sr = Reader<ServerStatusValue>::Create(*p, *status, ServerStatusReaderQos());
  ASSERT_TRUE(pw.ok() && pr.ok() && rw.ok() && rr.ok() && sw.ok() && sr.ok());
  EXPECT_TRUE(pw->WaitForReaders(1, kWait).ok());
  EXPECT_TRUE(rw->WaitForReaders(1, kWait).ok());
  EXPECT_TRUE(sw->WaitForReaders(1, kWait).ok());
  // A bounded wait that cannot succeed reports kDeadlineExceeded.
  const Status timeout = pw->WaitForReaders(2, 50ms);
  EXPECT_EQ(timeout.code(), StatusCode::kDeadlineExceeded) << timeout;
}

}  // namespace
}  // namespace aeromu::wire
