// A guard for Cyclone DDS 0.10's reader. Its normalisation accepts an
// @appendable sample whose DHEADER leaves out trailing members, and its read
// then fills the missing ones with defaults; for a missing nested @appendable
// struct that filling meets the nested type's DLC instruction and calls abort()
// (fixed upstream after 0.10). One such sample from any peer on the domain
// would stop a server or a client (docs/reliability.md). CheckCdrForRead walks
// a type's ops over the normalised XCDR2 bytes as dds_stream_read does and says
// whether the read would get there, so that the sample is dropped instead. The
// fuzzer found a second hole the same walk closes: a sample normalisation accepts
// whose read then copies past the end of the buffer (heap over-read).
#pragma once

#include <cstdint>

struct ddsi_serdata;
struct dds_topic_descriptor;

namespace aeromu::wire {

enum class CdrReadCheck {
  kSafe,        ///< dds_stream_read fills every member without aborting.
  kWouldAbort,  ///< A DHEADER leaves out a nested @appendable struct.
  kPastTheEnd,  ///< A member runs past the end of the data: the read would over-read the heap.
  kUnknown,     ///< An op this guard does not model (the read goes ahead).
};

/// The verdicts on which the reader drops a sample instead of reading it.
inline bool MustDrop(CdrReadCheck c) { return c == CdrReadCheck::kWouldAbort || c == CdrReadCheck::kPastTheEnd; }

/// `ops`: the topic descriptor's m_ops; `data`, `size`: the sample's whole XCDR2
/// body (after the 4-byte encapsulation header), normalised to native byte order.
/// A member that starts inside its DHEADER's extent is read whole, as Cyclone does.
CdrReadCheck CheckCdrForRead(const uint32_t* ops, const unsigned char* data, uint32_t size);

/// A taken sample of type `desc`: true if reading it would abort or read past its
/// end (only delimited XCDR2, the encoding of @appendable types, is checked).
bool ReadWouldAbort(const ddsi_serdata* sample, const dds_topic_descriptor* desc);

}  // namespace aeromu::wire
