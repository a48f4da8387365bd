// CheckCdrForRead against Cyclone DDS 0.10 itself: over every top-level DHEADER
// that normalisation accepts, a sample the guard calls safe is read in process,
// and one it says would abort does abort (a death test, in a child process).
#include "idl/wire/cdr_guard.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "idl/wire/values.h"
#include "tests/fuzz/cdr_type.h"

namespace aeromu::wire {
namespace {

template <typename V>
std::vector<unsigned char> Serialised(const V& value) {
  CSample<typename WireTraits<V>::CType> c;
  EXPECT_TRUE(ToC(value, &c).ok());
  return fuzz::CdrType(*WireTraits<V>::Descriptor()).Write(&c.c());
}

JobResultValue TypicalResult() {
  JobResultValue r;
  r.header = {"client-1", 42, "server-a"};
  r.server_id = "server-a";
  r.chunk = {42, 1, 3};
  r.message = "done";
  r.result_json = R"({"flutter":[]})";
  r.arrays.push_back({"g", 2, 1, {1.0, 2.0}});
  return r;
}

JobRequestValue TypicalRequest() {
  JobRequestValue r;
  r.header = {"client-1", 7, ""};
  r.job.model_toml = "name = \"w\"\n";
  r.job.speeds_m_s = {10.0, 12.0};
  r.job.frequencies_hz = {1.0, 2.0, 3.0};
  return r;
}

// Reads `bytes` as a reader would: normalise, then dds_stream_read_sample.
template <typename V>
bool CycloneReads(std::vector<unsigned char> bytes) {
  typename WireTraits<V>::CType sample;
  std::memset(&sample, 0, sizeof sample);
  const fuzz::CdrType type(*WireTraits<V>::Descriptor());
  const bool ok = type.Read(bytes, &sample, /*guard=*/false);
  if (ok) type.Free(&sample);
  return ok;
}

// `bytes`, a variant of a whole sample: if normalisation accepts them, the guard's answer
// (on the whole buffer: a member that starts inside its DHEADER's extent is read whole)
// is what Cyclone does, read in process or an abort in a death test.
template <typename V>
void ExpectGuardIsCyclone(const std::vector<unsigned char>& bytes, const std::string& what, int* aborts, int* safe) {
  const fuzz::CdrType type(*WireTraits<V>::Descriptor());
  std::vector<unsigned char> probe = bytes;
  uint32_t actual = 0;
  if (!type.Normalise(probe, false, &actual)) return;  // Cyclone drops it itself
  const CdrReadCheck c = type.Check(probe);
  ASSERT_TRUE(c == CdrReadCheck::kSafe || c == CdrReadCheck::kWouldAbort) << what;
  if (c == CdrReadCheck::kSafe) {
    EXPECT_TRUE(CycloneReads<V>(bytes)) << what;
    ++*safe;
  } else {
    EXPECT_DEATH(CycloneReads<V>(bytes), "") << what;
    ++*aborts;
  }
}

// Every top-level DHEADER from 0 to the whole body.
template <typename V>
void EveryTruncation(const V& value, int* aborts, int* safe) {
  const std::vector<unsigned char> full = Serialised(value);
  ASSERT_GE(full.size(), 8u);
  ASSERT_EQ(fuzz::CdrType(*WireTraits<V>::Descriptor()).Check(full), CdrReadCheck::kSafe);
  uint32_t dheader = 0;
  std::memcpy(&dheader, full.data(), 4);
  ASSERT_EQ(dheader, full.size() - 4);
  for (uint32_t d = 0; d <= dheader; ++d) {
    std::vector<unsigned char> bytes = full;
    std::memcpy(bytes.data(), &d, 4);
    ASSERT_NO_FATAL_FAILURE(ExpectGuardIsCyclone<V>(bytes, "DHEADER " + std::to_string(d), aborts, safe));
  }
}

TEST(CdrGuard, JobResultTruncationsAbortExactlyWhereTheGuardSays) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  int aborts = 0, safe = 0;
  EveryTruncation(TypicalResult(), &aborts, &safe);
  // The header and the chunk are nested structs: a DHEADER short of the chunk aborts.
  EXPECT_GT(aborts, 0);
  EXPECT_GT(safe, 0);
}

TEST(CdrGuard, JobRequestTruncationsAbortExactlyWhereTheGuardSays) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  int aborts = 0, safe = 0;
  EveryTruncation(TypicalRequest(), &aborts, &safe);
  EXPECT_GT(aborts, 0);
  EXPECT_GT(safe, 0);
}

// Every aligned 32-bit word (a nested DHEADER or sequence length among them) set to small
// values and to its own value less 4 and 8.
template <typename V>
void EveryWordShortened(const V& value, int* aborts, int* safe) {
  const std::vector<unsigned char> full = Serialised(value);
  for (std::size_t o = 0; o + 4 <= full.size(); o += 4) {
    uint32_t w = 0;
    std::memcpy(&w, full.data() + o, 4);
    for (uint32_t v : {0u, 1u, 4u, 8u, w >= 4 ? w - 4 : 0u, w >= 8 ? w - 8 : 0u}) {
      if (v >= w) continue;
      std::vector<unsigned char> bytes = full;
      std::memcpy(bytes.data() + o, &v, 4);
      ASSERT_NO_FATAL_FAILURE(
          ExpectGuardIsCyclone<V>(bytes, "word " + std::to_string(o) + " = " + std::to_string(v), aborts, safe));
    }
  }
}

TEST(CdrGuard, ShortenedWordsAnywhereAbortExactlyWhereTheGuardSays) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  JobRequestValue request = TypicalRequest();
  request.job.uncertainty.alpha_table = {{0.0, 0.1}, {1.0, 0.2}};
  request.job.uncertainty.coefficients.push_back({1, 1, 2, 0.5});
  int aborts = 0, safe = 0;
  EveryWordShortened(request, &aborts, &safe);
  EveryWordShortened(TypicalResult(), &aborts, &safe);
  EXPECT_GT(aborts, 0);
  EXPECT_GT(safe, 0);
  std::printf("shortened words: %d abort, %d read\n", aborts, safe);
}

// A reproducer of the replayed corpus (tests/fuzz/corpus/wire): its topic selector and body.
std::pair<unsigned char, std::vector<unsigned char>> Reproducer(const std::string& name) {
  std::ifstream f(std::string(AEROMU_SOURCE_DIR) + "/tests/fuzz/corpus/wire/" + name, std::ios::binary);
  EXPECT_TRUE(f) << name << " missing";
  std::vector<unsigned char> in((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (in.empty()) return {0, {}};
  return {in[0], std::vector<unsigned char>(in.begin() + 1, in.end())};
}

// What fuzz_wire found: a 13-byte JobResult with DHEADER 0.
TEST(CdrGuard, TheFuzzersReproducerIsCaught) {
  const auto [selector, bytes] = Reproducer("cyclone-0.10-read-abort-jobresult");
  ASSERT_EQ(bytes.size(), 13u);
  ASSERT_EQ(selector & 1, 1);  // the JobResult topic
  EXPECT_EQ(fuzz::CdrType(aeromu_JobResult_desc).Check(bytes), CdrReadCheck::kWouldAbort);
}

// What fuzz_wire found next, once the guard let it past the abort: a request that
// normalisation accepts and whose read copies 512 bytes past the end of its 2831
// (AddressSanitizer, heap-buffer-overflow inside dds_stream_read_sample).
TEST(CdrGuard, TheFuzzersOverReadIsCaught) {
  auto [selector, bytes] = Reproducer("cyclone-0.10-read-overread-jobrequest");
  ASSERT_EQ(bytes.size(), 2831u);
  ASSERT_EQ(selector & 1, 0);  // the JobRequest topic
  const fuzz::CdrType type(aeromu_JobRequest_desc);
  uint32_t actual = 0;
  ASSERT_TRUE(type.Normalise(bytes, false, &actual)) << "Cyclone now refuses it itself: the premise changed";
  EXPECT_EQ(type.Check(bytes), CdrReadCheck::kPastTheEnd);
}

}  // namespace
}  // namespace aeromu::wire
