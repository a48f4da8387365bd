// libFuzzer: what a server or client does with bytes that arrive on a topic:
// Cyclone's normalisation and key extraction, our reader's guard (cdr_guard.h),
// Cyclone's read of the CDR sample, then FromC and, for a request, the job
// checks the server runs before accepting it. The first byte's bit 0 picks the
// topic (requests reach servers, results reach clients), bit 1 a key-only sample.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "idl/aeromu.h"
#include "idl/wire/values.h"
#include "jobs/run_job.h"
#include "tests/fuzz/cdr_type.h"

namespace {

template <typename C>
void Decode(const aeromu::fuzz::CdrType& type, std::vector<unsigned char>& bytes) {
  if (!type.ExtractKey(bytes)) return;  // the receive path drops it before any reader sees it
  C sample;
  std::memset(&sample, 0, sizeof sample);
  if (!type.Read(bytes, &sample)) return;
  const auto value = aeromu::wire::FromC(sample);
  if constexpr (std::is_same_v<C, aeromu_JobRequest>) {
    if (value.ok()) (void)aeromu::jobs::CheckRequest(value->job);
  }
  type.Free(&sample);
}

// A dispose or unregister: only the key travels, and a take converts only the key fields.
template <typename C>
void DecodeKey(const aeromu::fuzz::CdrType& type, const std::vector<unsigned char>& bytes) {
  C sample;
  std::memset(&sample, 0, sizeof sample);
  if (type.ReadKey(bytes, &sample)) (void)aeromu::wire::FromC(sample);
  type.Free(&sample);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const aeromu::fuzz::CdrType request(aeromu_JobRequest_desc);
  static const aeromu::fuzz::CdrType result(aeromu_JobResult_desc);
  if (size < 1) return 0;
  std::vector<unsigned char> bytes(data + 1, data + size);
  const bool key_only = data[0] & 2;
  if (data[0] & 1) key_only ? DecodeKey<aeromu_JobResult>(result, bytes) : Decode<aeromu_JobResult>(result, bytes);
  else key_only ? DecodeKey<aeromu_JobRequest>(request, bytes) : Decode<aeromu_JobRequest>(request, bytes);
  return 0;
}
