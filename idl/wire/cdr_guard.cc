#include "idl/wire/cdr_guard.h"

#include <cstring>

extern "C" {
#include <dds/dds.h>
#include <dds/ddsc/dds_opcodes.h>
#include <dds/ddsi/ddsi_serdata.h>
}

namespace aeromu::wire {
namespace {

// The op layouts are those of dds_opcodes.h; XCDR2 aligns to at most 4 bytes.
class Walk {
 public:
  Walk(const unsigned char* d, uint32_t size) : d_(d), size_(size) {}

  // dds_stream_read: a struct's ops up to its RTS.
  const uint32_t* Stream(const uint32_t* ops) {
    while (ops && *ops != DDS_OP_RTS) {
      const uint32_t insn = *ops;
      switch (DDS_OP(insn)) {
        case DDS_OP_ADR: ops = Member(insn, ops); break;
        case DDS_OP_DLC: ops = Delimited(ops); break;
        case DDS_OP_JSR:
          if (!Stream(ops + DDS_OP_JUMP(insn))) return nullptr;
          ++ops;
          break;
        default: return Fail(CdrReadCheck::kUnknown);
      }
    }
    return ops;
  }

  CdrReadCheck result() const { return result_; }

 private:
  const uint32_t* Fail(CdrReadCheck r) {
    if (result_ == CdrReadCheck::kSafe) result_ = r;
    return nullptr;
  }
  bool Align(uint32_t a) {
    const uint64_t o = (static_cast<uint64_t>(off_) + a - 1) & ~static_cast<uint64_t>(a - 1);
    if (o > size_) return false;
    off_ = static_cast<uint32_t>(o);
    return true;
  }
  bool Skip(uint64_t n) {
    if (n > size_ - off_) return false;
    off_ += static_cast<uint32_t>(n);
    return true;
  }
  bool U32(uint32_t* v) {
    if (!Align(4) || size_ - off_ < 4) return false;
    std::memcpy(v, d_ + off_, 4);
    off_ += 4;
    return true;
  }
  bool String() {
    uint32_t n = 0;
    return U32(&n) && Skip(n);
  }

  // dds_stream_read_delimited: members past the DHEADER's end are default-filled.
  const uint32_t* Delimited(const uint32_t* ops) {
    uint32_t dsize = 0;
    if (!U32(&dsize)) return Fail(CdrReadCheck::kPastTheEnd);
    const uint32_t start = off_;
    ++ops;
    while (ops && *ops != DDS_OP_RTS) {
      const uint32_t insn = *ops;
      if (DDS_OP(insn) == DDS_OP_ADR)
        ops = off_ - start < dsize ? Member(insn, ops) : Default(insn, ops);
      else if (DDS_OP(insn) == DDS_OP_JSR) {
        if (!Stream(ops + DDS_OP_JUMP(insn))) return nullptr;
        ++ops;
      } else {
        return Fail(CdrReadCheck::kUnknown);
      }
    }
    if (ops && off_ - start < dsize && !Skip(dsize - (off_ - start))) return Fail(CdrReadCheck::kPastTheEnd);
    return ops;
  }

  static bool Primitive(uint32_t t) {
    return t == DDS_OP_VAL_1BY || t == DDS_OP_VAL_2BY || t == DDS_OP_VAL_4BY || t == DDS_OP_VAL_8BY ||
           t == DDS_OP_VAL_BLN;
  }
  static uint32_t PrimitiveSize(uint32_t t) {
    switch (t) {
      case DDS_OP_VAL_2BY: return 2;
      case DDS_OP_VAL_4BY: return 4;
      case DDS_OP_VAL_8BY: return 8;
      default: return 1;
    }
  }

  // dds_stream_read_adr for the member types the aeromu IDL uses.
  const uint32_t* Member(uint32_t insn, const uint32_t* ops) {
    const uint32_t t = DDS_OP_TYPE(insn);
    if (Primitive(t)) {
      const uint32_t n = PrimitiveSize(t);
      if (!Align(n < 4 ? n : 4) || !Skip(n)) return Fail(CdrReadCheck::kPastTheEnd);
      return ops + 2;
    }
    switch (t) {
      case DDS_OP_VAL_ENU: {
        const uint32_t n = DDS_OP_TYPE_SZ(insn);
        if (!Align(n) || !Skip(n)) return Fail(CdrReadCheck::kPastTheEnd);
        return ops + 3;
      }
      case DDS_OP_VAL_STR:
        if (!String()) return Fail(CdrReadCheck::kPastTheEnd);
        return ops + 2;
      case DDS_OP_VAL_BST:
        if (!String()) return Fail(CdrReadCheck::kPastTheEnd);
        return ops + 3;
      case DDS_OP_VAL_SEQ:
      case DDS_OP_VAL_BSQ: return Sequence(insn, ops);
      case DDS_OP_VAL_EXT: {
        if (!Stream(ops + DDS_OP_ADR_JSR(ops[2]))) return nullptr;
        const uint32_t jmp = DDS_OP_ADR_JMP(ops[2]);
        return ops + (jmp ? jmp : 3);
      }
      default: return Fail(CdrReadCheck::kUnknown);
    }
  }

  const uint32_t* Sequence(uint32_t insn, const uint32_t* ops) {
    const uint32_t bound = DDS_OP_TYPE(insn) == DDS_OP_VAL_BSQ ? 1 : 0;
    const uint32_t sub = DDS_OP_SUBTYPE(insn);
    uint32_t dheader = 0, n = 0;
    if (!Primitive(sub) && !U32(&dheader)) return Fail(CdrReadCheck::kPastTheEnd);  // XCDR2: non-primitive elements
    if (!U32(&n)) return Fail(CdrReadCheck::kPastTheEnd);
    if (Primitive(sub)) {
      const uint32_t s = PrimitiveSize(sub);
      if (n > 0 && (!Align(s < 4 ? s : 4) || !Skip(static_cast<uint64_t>(n) * s))) return Fail(CdrReadCheck::kPastTheEnd);
      return ops + 2 + bound;
    }
    switch (sub) {
      case DDS_OP_VAL_STR:
      case DDS_OP_VAL_BST:
        for (uint32_t i = 0; i < n; ++i)
          if (!String()) return Fail(CdrReadCheck::kPastTheEnd);
        return ops + (sub == DDS_OP_VAL_STR ? 2 : 3) + bound;
      case DDS_OP_VAL_STU: {
        const uint32_t* elem = ops + DDS_OP_ADR_JSR(ops[3 + bound]);
        for (uint32_t i = 0; i < n; ++i)
          if (!Stream(elem)) return nullptr;
        const uint32_t jmp = DDS_OP_ADR_JMP(ops[3 + bound]);
        return ops + (jmp ? jmp : 4 + bound);
      }
      default: return Fail(CdrReadCheck::kUnknown);
    }
  }

  // dds_stream_skip_adr_default: the member is absent from the data.
  const uint32_t* Default(uint32_t insn, const uint32_t* ops) {
    const uint32_t t = DDS_OP_TYPE(insn);
    if (Primitive(t) || t == DDS_OP_VAL_STR) return ops + 2;
    switch (t) {
      case DDS_OP_VAL_ENU:
      case DDS_OP_VAL_BST: return ops + 3;
      case DDS_OP_VAL_SEQ:
      case DDS_OP_VAL_BSQ: {  // length 0
        const uint32_t bound = t == DDS_OP_VAL_BSQ ? 1 : 0, sub = DDS_OP_SUBTYPE(insn);
        if (Primitive(sub) || sub == DDS_OP_VAL_STR) return ops + 2 + bound;
        if (sub == DDS_OP_VAL_BST) return ops + 3 + bound;
        const uint32_t jmp = DDS_OP_ADR_JMP(ops[3 + bound]);
        return ops + (jmp ? jmp : 4 + bound);
      }
      case DDS_OP_VAL_EXT: {
        if (!DefaultStruct(ops + DDS_OP_ADR_JSR(ops[2]))) return nullptr;
        const uint32_t jmp = DDS_OP_ADR_JMP(ops[2]);
        return ops + (jmp ? jmp : 3);
      }
      default: return Fail(CdrReadCheck::kUnknown);
    }
  }

  // dds_stream_skip_default: a nested type's ops; a DLC (appendable) there aborts.
  bool DefaultStruct(const uint32_t* ops) {
    while (ops && *ops != DDS_OP_RTS) {
      const uint32_t insn = *ops;
      if (DDS_OP(insn) == DDS_OP_ADR) {
        ops = Default(insn, ops);
      } else if (DDS_OP(insn) == DDS_OP_JSR) {
        if (!DefaultStruct(ops + DDS_OP_JUMP(insn))) return false;
        ++ops;
      } else {
        Fail(DDS_OP(insn) == DDS_OP_DLC || DDS_OP(insn) == DDS_OP_PLC ? CdrReadCheck::kWouldAbort
                                                                        : CdrReadCheck::kUnknown);
        return false;
      }
    }
    return ops != nullptr;
  }

  const unsigned char* d_;
  uint32_t size_, off_ = 0;
  CdrReadCheck result_ = CdrReadCheck::kSafe;
};

}  // namespace

CdrReadCheck CheckCdrForRead(const uint32_t* ops, const unsigned char* data, uint32_t size) {
  Walk w(data, size);
  const uint32_t* end = w.Stream(ops);
  return end ? CdrReadCheck::kSafe : w.result();
}

bool ReadWouldAbort(const ddsi_serdata* sample, const dds_topic_descriptor* desc) {
  const uint32_t size = ddsi_serdata_size(sample);
  if (size < 8) return false;
  ddsrt_iovec_t ref;
  ddsi_serdata* held = ddsi_serdata_to_ser_ref(sample, 0, size, &ref);
  const auto* bytes = static_cast<const unsigned char*>(ref.iov_base);
  bool abort = false;
  // The encapsulation identifier, big-endian on the wire: 0x0008/0x0009 = D_CDR2 BE/LE
  // (delimited XCDR2, the encoding of @appendable types; q_protocol.h).
  if (ref.iov_len >= 8 && bytes[0] == 0 && (bytes[1] == 0x08 || bytes[1] == 0x09))
    abort = MustDrop(CheckCdrForRead(desc->m_ops, bytes + 4, static_cast<uint32_t>(ref.iov_len - 4)));
  ddsi_serdata_to_ser_unref(held, &ref);
  return abort;
}

}  // namespace aeromu::wire
