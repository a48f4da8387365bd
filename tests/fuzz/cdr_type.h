// The Cyclone DDS 0.10 (de)serialiser for one IDL type, without a domain: the
// same dds_stream_normalize / dds_stream_read_sample a reader runs on every
// received sample, driven by the type's generated topic descriptor.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "idl/wire/cdr_guard.h"

extern "C" {
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata_default.h>
}

namespace aeromu::fuzz {

inline constexpr uint32_t kXcdr2 = 2;  // CDR_ENC_VERSION_2: appendable types travel as XCDR2

class CdrType {
 public:
  explicit CdrType(const dds_topic_descriptor_t& desc) : desc_(desc) {
    for (uint32_t i = 0; i < desc.m_nkeys; ++i) keys_.push_back({desc.m_keys[i].m_offset, desc.m_keys[i].m_idx});
    st_.type.size = desc.m_size;
    st_.type.align = desc.m_align;
    st_.type.flagset = desc.m_flagset;
    st_.type.keys.nkeys = desc.m_nkeys;
    st_.type.keys.keys = keys_.empty() ? nullptr : keys_.data();
    st_.type.ops.nops = dds_stream_countops(desc.m_ops, desc.m_nkeys, desc.m_keys);
    st_.type.ops.ops = const_cast<uint32_t*>(desc.m_ops);
    st_.encoding_format = 0;
    st_.write_encoding_version = kXcdr2;
  }

  /// Cyclone's dds_stream_normalize of `bytes` in place (as a key with `just_key`):
  /// false if Cyclone would drop them; `actual` is the size it accounts for.
  bool Normalise(std::vector<unsigned char>& bytes, bool just_key, uint32_t* actual) const {
    if (bytes.empty() || bytes.size() > UINT32_MAX) return false;  // an empty vector's data() may be null
    return dds_stream_normalize(bytes.data(), static_cast<uint32_t>(bytes.size()), false, kXcdr2, &st_, just_key,
                                actual);
  }

  /// The reader's guard on normalised `bytes`, all of them (idl/wire/cdr_guard.h).
  aeromu::wire::CdrReadCheck Check(const std::vector<unsigned char>& bytes) const {
    return aeromu::wire::CheckCdrForRead(desc_.m_ops, bytes.data(), static_cast<uint32_t>(bytes.size()));
  }

  /// Normalises (validates, in place) and reads `bytes` into a zeroed `sample`
  /// of the descriptor's size; false if Cyclone would drop the sample or, with
  /// `guard`, the aeromu reader would (idl/wire/cdr_guard.h: its read would abort
  /// or run past the end).
  bool Read(std::vector<unsigned char>& bytes, void* sample, bool guard = true) const {
    uint32_t actual = 0;
    if (!Normalise(bytes, false, &actual)) return false;
    if (guard && aeromu::wire::MustDrop(Check(bytes))) return false;
    dds_istream_t is;
    dds_istream_init(&is, actual, bytes.data(), kXcdr2);
    dds_stream_read_sample(&is, sample, &st_);
    dds_istream_fini(&is);
    return true;
  }

  /// What a reader's receive path does before it stores a sample: normalise a copy of
  /// `bytes` and extract the key from it; false if Cyclone would drop the sample there.
  bool ExtractKey(std::vector<unsigned char> bytes) const {
    uint32_t actual = 0;
    if (!Normalise(bytes, false, &actual)) return false;
    dds_istream_t is;
    dds_istream_init(&is, actual, bytes.data(), kXcdr2);
    dds_ostream_t os;
    dds_ostream_init(&os, 0, kXcdr2);
    const bool ok = dds_stream_extract_key_from_data(&is, &os, &st_);
    dds_ostream_fini(&os);
    dds_istream_fini(&is);
    return ok;
  }

  /// A key-only sample (a dispose or unregister): normalise `bytes` as a key, let
  /// Cyclone build its key buffer from it, and read that into `sample`'s key fields,
  /// as the receive path and a take of the invalid sample do.
  bool ReadKey(std::vector<unsigned char> bytes, void* sample) const {
    uint32_t actual = 0;
    if (!Normalise(bytes, true, &actual)) return false;
    dds_istream_t is;
    dds_istream_init(&is, actual, bytes.data(), kXcdr2);
    dds_ostream_t os;
    dds_ostream_init(&os, 0, kXcdr2);
    dds_stream_extract_key_from_key(&is, &os, &st_);
    dds_istream_fini(&is);
    dds_istream_t ks;
    dds_istream_init(&ks, os.m_index, os.m_buffer, kXcdr2);
    dds_stream_read_key(&ks, static_cast<char*>(sample), &st_);
    dds_istream_fini(&ks);
    dds_ostream_fini(&os);
    return true;
  }

  /// The bytes a writer would send for `sample`.
  std::vector<unsigned char> Write(const void* sample) const {
    dds_ostream_t os;
    dds_ostream_init(&os, 0, kXcdr2);
    std::vector<unsigned char> out;
    if (dds_stream_write_sample(&os, sample, &st_)) out.assign(os.m_buffer, os.m_buffer + os.m_index);
    dds_ostream_fini(&os);
    return out;
  }

  /// `body` (a whole sample) cut back as an older peer sends one, the bytes ending
  /// where a shorter DHEADER says, for every DHEADER at which the guard says the read
  /// would abort; longest first, each after a D_CDR2_LE encapsulation header.
  std::vector<std::vector<unsigned char>> CutsThatWouldAbort(const std::vector<unsigned char>& body) const {
    std::vector<std::vector<unsigned char>> cuts;
    for (uint32_t d = body.size() >= 8 ? static_cast<uint32_t>(body.size()) - 4 : 0; d > 0; --d) {
      std::vector<unsigned char> cut = {0x00, 0x09, 0x00, 0x00};  // D_CDR2_LE
      cut.insert(cut.end(), body.begin(), body.begin() + 4 + d);
      std::memcpy(cut.data() + 4, &d, 4);
      if (aeromu::wire::CheckCdrForRead(desc_.m_ops, cut.data() + 4, d + 4) == aeromu::wire::CdrReadCheck::kWouldAbort)
        cuts.push_back(std::move(cut));
    }
    return cuts;
  }

  void Free(void* sample) const { dds_stream_free_sample(sample, desc_.m_ops); }


 private:
  const dds_topic_descriptor_t& desc_;
  std::vector<ddsi_sertype_default_desc_key_t> keys_;
  ddsi_sertype_default st_{};
};

}  // namespace aeromu::fuzz
