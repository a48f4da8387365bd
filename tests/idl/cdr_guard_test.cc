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

// Every top-level DHEADER from 0 to the whole body: the guard's answer is what Cyclone does.
template <typename V>
void EveryTruncation(const V& value, int* aborts, int* safe) {
  const std::vector<unsigned char> full = Serialised(value);
  ASSERT_GE(full.size(), 8u);
  ASSERT_EQ(CheckCdrForRead(WireTraits<V>::Descriptor()->m_ops, full.data(), static_cast<uint32_t>(full.size())),
            CdrReadCheck::kSafe);
  uint32_t dheader = 0;
  std::memcpy(&dheader, full.data(), 4);
  ASSERT_EQ(dheader, full.size() - 4);
  for (uint32_t d = 0; d <= dheader; ++d) {
    std::vector<unsigned char> bytes = full;
    std::memcpy(bytes.data(), &d, 4);
    std::vector<unsigned char> probe = bytes;
    uint32_t actual = 0;
    if (!dds_stream_normalize(probe.data(), static_cast<uint32_t>(probe.size()), false, fuzz::kXcdr2,
                              &fuzz::CdrType(*WireTraits<V>::Descriptor()).sertype(), false, &actual))
      continue;  // Cyclone drops it itself
    // The whole buffer: a member that starts inside the DHEADER's extent is read whole.
    const CdrReadCheck c =
        CheckCdrForRead(WireTraits<V>::Descriptor()->m_ops, probe.data(), static_cast<uint32_t>(probe.size()));
    ASSERT_TRUE(c == CdrReadCheck::kSafe || c == CdrReadCheck::kWouldAbort) << "DHEADER " << d;
    if (c == CdrReadCheck::kSafe) {
      EXPECT_TRUE(CycloneReads<V>(bytes)) << "DHEADER " << d;
      ++*safe;
    } else {
      EXPECT_DEATH(CycloneReads<V>(bytes), "") << "DHEADER " << d;
      ++*aborts;
    }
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
// values and to its own value less 4 and 8: wherever normalisation accepts, guard = Cyclone.
template <typename V>
void EveryWordShortened(const V& value, int* aborts, int* safe) {
  const std::vector<unsigned char> full = Serialised(value);
  const fuzz::CdrType type(*WireTraits<V>::Descriptor());
  for (std::size_t o = 0; o + 4 <= full.size(); o += 4) {
    uint32_t w = 0;
    std::memcpy(&w, full.data() + o, 4);
    for (uint32_t v : {0u, 1u, 4u, 8u, w >= 4 ? w - 4 : 0u, w >= 8 ? w - 8 : 0u}) {
      if (v >= w) continue;
      std::vector<unsigned char> bytes = full;
      std::memcpy(bytes.data() + o, &v, 4);
      std::vector<unsigned char> probe = bytes;
      uint32_t actual = 0;
      if (!dds_stream_normalize(probe.data(), static_cast<uint32_t>(probe.size()), false, fuzz::kXcdr2,
                                &type.sertype(), false, &actual))
        continue;
      const CdrReadCheck c =
          CheckCdrForRead(WireTraits<V>::Descriptor()->m_ops, probe.data(), static_cast<uint32_t>(probe.size()));
      ASSERT_TRUE(c == CdrReadCheck::kSafe || c == CdrReadCheck::kWouldAbort) << "word " << o << " = " << v;
      if (c == CdrReadCheck::kSafe) {
        EXPECT_TRUE(CycloneReads<V>(bytes)) << "word " << o << " = " << v;
        ++*safe;
      } else {
        EXPECT_DEATH(CycloneReads<V>(bytes), "") << "word " << o << " = " << v;
        ++*aborts;
      }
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

// What fuzz_wire found: a 13-byte JobResult with DHEADER 0.
TEST(CdrGuard, TheFuzzersReproducerIsCaught) {
  std::ifstream f(std::string(AEROMU_SOURCE_DIR) + "/tests/fuzz/corpus/wire/cyclone-0.10-read-abort-jobresult",
                  std::ios::binary);
  ASSERT_TRUE(f) << "reproducer missing";
  std::vector<unsigned char> in((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  ASSERT_EQ(in.size(), 14u);
  ASSERT_EQ(in[0] & 1, 1);  // the JobResult topic
  std::vector<unsigned char> bytes(in.begin() + 1, in.end());
  EXPECT_EQ(CheckCdrForRead(aeromu_JobResult_desc.m_ops, bytes.data(), static_cast<uint32_t>(bytes.size())),
            CdrReadCheck::kWouldAbort);
}

// What fuzz_wire found next, once the guard let it past the abort: a request that
// normalisation accepts and whose read copies 512 bytes past the end of its 2831
// (AddressSanitizer, heap-buffer-overflow inside dds_stream_read_sample).
TEST(CdrGuard, TheFuzzersOverReadIsCaught) {
  std::ifstream f(std::string(AEROMU_SOURCE_DIR) + "/tests/fuzz/corpus/wire/cyclone-0.10-read-overread-jobrequest",
                  std::ios::binary);
  ASSERT_TRUE(f) << "reproducer missing";
  std::vector<unsigned char> in((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  ASSERT_EQ(in.size(), 2832u);
  ASSERT_EQ(in[0] & 1, 0);  // the JobRequest topic
  std::vector<unsigned char> bytes(in.begin() + 1, in.end());
  const fuzz::CdrType type(aeromu_JobRequest_desc);
  std::vector<unsigned char> probe = bytes;
  uint32_t actual = 0;
  ASSERT_TRUE(dds_stream_normalize(probe.data(), static_cast<uint32_t>(probe.size()), false, fuzz::kXcdr2,
                                   &type.sertype(), false, &actual))
      << "Cyclone now refuses it itself: the premise changed";
  EXPECT_EQ(CheckCdrForRead(aeromu_JobRequest_desc.m_ops, probe.data(), static_cast<uint32_t>(probe.size())),
            CdrReadCheck::kPastTheEnd);
}

}  // namespace
}  // namespace aeromu::wire
