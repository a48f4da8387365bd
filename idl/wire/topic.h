// Topic<V>, Writer<V>, Reader<V>: typed wrappers whose samples are the value
// types of values.h (V = JobRequestValue, JobProgressValue, JobResultValue,
// ServerStatusValue). Conversion to/from the C types happens inside
// Write/Take; no idlc type leaks out.
#pragma once

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "idl/wire/cdr_guard.h"
#include "idl/wire/dds_error.h"
#include "idl/wire/entity.h"
#include "idl/wire/participant.h"
#include "idl/wire/qos.h"
#include "idl/wire/values.h"
#include "idl/wire/waitset.h"

namespace aeromu::wire {

template <typename V>
class Topic : public Entity {
 public:
  /// Creates (or finds) topic `name` (default: the aeromu name for V, e.g.
  /// "aeromu/job/request"). Topic QoS is left at Cyclone's default; QoS is set
  /// on writers and readers.
  static StatusOr<Topic> Create(const Participant& participant, const std::string& name = WireTraits<V>::kTopicName) {
    const dds_entity_t h = dds_create_topic(participant.handle(), WireTraits<V>::Descriptor(), name.c_str(),
                                            nullptr, nullptr);
    if (h < 0) return DdsStatus(h, std::string("Topic<") + WireTraits<V>::kTypeName + ">::Create('" + name + "')");
    return Topic(h);
  }
  Topic(Topic&&) noexcept = default;
  Topic& operator=(Topic&&) noexcept = default;

 private:
  explicit Topic(dds_entity_t h) : Entity(h) {}
};

template <typename V>
class Writer : public Entity {
 public:
  /// `parent` is a Participant or a Publisher (for a partition).
  static StatusOr<Writer> Create(const Entity& parent, const Topic<V>& topic, const Qos& qos) {
    const dds_entity_t h = dds_create_writer(parent.handle(), topic.handle(), qos.get(), nullptr);
    if (h < 0) return DdsStatus(h, std::string("Writer<") + WireTraits<V>::kTypeName + ">::Create");
    return Writer(h);
  }
  Writer(Writer&&) noexcept = default;
  Writer& operator=(Writer&&) noexcept = default;

  /// Converts (bounds-checked, naming the field) and writes. A reliable KEEP_ALL
  /// writer whose history is full blocks up to max_blocking_time and then fails
  /// with kDeadlineExceeded (docs/wire.md P7). Thread-safe.
  Status Write(const V& value) { return Apply(value, &dds_write, "Write"); }
  /// Disposes the instance with value's key: for JobRequest, "cancel this job".
  Status Dispose(const V& value) { return Apply(value, &dds_dispose, "Dispose"); }
  /// Unregisters the instance with value's key: for JobRequest, "done" (the
  /// request QoS has autodispose off, so this is not a cancel; docs/wire.md P3).
  Status Unregister(const V& value) { return Apply(value, &dds_unregister_instance, "Unregister"); }

  StatusOr<uint32_t> MatchedReaders() const { return internal::MatchedCount(handle(), true); }
  /// Waits (bounded) until at least `count` readers have matched (docs/wire.md P5).
  Status WaitForReaders(uint32_t count, std::chrono::nanoseconds timeout) const {
    return internal::WaitForMatch(handle(), true, count, timeout, "Writer::WaitForReaders");
  }

 private:
  explicit Writer(dds_entity_t h) : Entity(h) {}
  Status Apply(const V& value, dds_return_t (*op)(dds_entity_t, const void*), const char* what) {
    CSample<typename WireTraits<V>::CType> sample;
    AEROMU_RETURN_IF_ERROR(ToC(value, &sample));
    return DdsStatus(op(handle(), &sample.c()),
                     std::string("Writer<") + WireTraits<V>::kTypeName + ">::" + what);
  }
};

/// A taken sample: the value (only key fields are meaningful when
/// !info.valid_data, i.e. for dispose/unregister notifications) and its info.
template <typename V>
struct Sample {
  V value;
  dds_sample_info_t info;
  bool valid() const { return info.valid_data; }
};

template <typename V>
class Reader : public Entity {
 public:
  /// `parent` is a Participant or a Subscriber (for a partition).
  static StatusOr<Reader> Create(const Entity& parent, const Topic<V>& topic, const Qos& qos) {
    const dds_entity_t h = dds_create_reader(parent.handle(), topic.handle(), qos.get(), nullptr);
    if (h < 0) return DdsStatus(h, std::string("Reader<") + WireTraits<V>::kTypeName + ">::Create");
    return Reader(h);
  }
  Reader(Reader&&) noexcept = default;
  Reader& operator=(Reader&&) noexcept = default;

  /// Takes up to `max_samples` samples (does not block) and copies them out of
  /// Cyclone's loan, which is always returned. A sample that fails conversion is
  /// dropped and reported to the LogHook, and so is one whose read would abort
  /// Cyclone DDS 0.10 or run past the sample's end (cdr_guard.h), before anything reads it.
  StatusOr<std::vector<Sample<V>>> Take(uint32_t max_samples = 64) {
    if (max_samples == 0) return std::vector<Sample<V>>{};
    AEROMU_RETURN_IF_ERROR(DropWouldAbort(max_samples));
    std::vector<void*> buffers(max_samples, nullptr);  // nullptr: Cyclone lends the samples
    std::vector<dds_sample_info_t> infos(max_samples);
    // Only the samples DropWouldAbort has looked at: one arriving in between waits for the next Take.
    const dds_return_t n =
        dds_take_mask(handle(), buffers.data(), infos.data(), max_samples, max_samples, DDS_READ_SAMPLE_STATE);
    if (n < 0) return DdsStatus(n, std::string("Reader<") + WireTraits<V>::kTypeName + ">::Take");
    Loan loan{handle(), buffers.data(), n};
    std::vector<Sample<V>> out;
    out.reserve(static_cast<size_t>(n));
    for (int32_t i = 0; i < n; ++i) {
      const auto* c = static_cast<const typename WireTraits<V>::CType*>(buffers[static_cast<size_t>(i)]);
      StatusOr<V> value = FromC(*c);
      if (!value.ok()) {
        LogError(value.status());
        continue;
      }
      out.push_back(Sample<V>{std::move(value).value(), infos[static_cast<size_t>(i)]});
    }
    return out;
  }

  StatusOr<uint32_t> MatchedWriters() const { return internal::MatchedCount(handle(), false); }
  /// Waits (bounded) until at least `count` writers have matched.
  Status WaitForWriters(uint32_t count, std::chrono::nanoseconds timeout) const {
    return internal::WaitForMatch(handle(), false, count, timeout, "Reader::WaitForWriters");
  }

 private:
  explicit Reader(dds_entity_t h) : Entity(h) {}

  // Looks at the samples not yet read in their serialised form (dds_readcdr marks
  // them read, converts nothing) and takes away, unconverted, every instance that
  // holds one whose read would abort or over-read.
  Status DropWouldAbort(uint32_t max_samples) {
    std::vector<ddsi_serdata*> data(max_samples, nullptr);
    std::vector<dds_sample_info_t> infos(max_samples);
    const dds_return_t n = dds_readcdr(handle(), data.data(), max_samples, infos.data(), DDS_NOT_READ_SAMPLE_STATE);
    if (n < 0) return DdsStatus(n, std::string("Reader<") + WireTraits<V>::kTypeName + ">::Take (readcdr)");
    std::vector<dds_instance_handle_t> bad;
    for (int32_t i = 0; i < n; ++i) {
      const dds_sample_info_t& info = infos[static_cast<size_t>(i)];
      if (info.valid_data && ReadWouldAbort(data[static_cast<size_t>(i)], WireTraits<V>::Descriptor()) &&
          std::find(bad.begin(), bad.end(), info.instance_handle) == bad.end())
        bad.push_back(info.instance_handle);
      ddsi_serdata_unref(data[static_cast<size_t>(i)]);
    }
    for (dds_instance_handle_t h : bad) {
      int dropped = 0;
      for (int round = 0; round < 1024; ++round) {  // bounded: the instance's samples, 64 at a time
        ddsi_serdata* junk[64];
        dds_sample_info_t junk_info[64];
        const dds_return_t k = dds_takecdr_instance(handle(), junk, 64, junk_info, h, DDS_ANY_STATE);
        if (k <= 0) break;
        for (int32_t i = 0; i < k; ++i) ddsi_serdata_unref(junk[i]);
        dropped += k;
      }
      LogError(Status(StatusCode::kInvalidArgument,
                      std::string("Reader<") + WireTraits<V>::kTypeName + ">::Take: dropped " +
                          std::to_string(dropped) +
                          " sample(s) of an instance holding one that Cyclone DDS 0.10 would abort or "
                          "over-read on reading (a DHEADER leaving out a nested struct, a member past the end)"));
    }
    return Status::Ok();
  }

  // Returns a loan on every exit path (issue #2102: a forgotten loan leaks).
  struct Loan {
    dds_entity_t reader;
    void** buffers;
    int32_t n;
    Loan(dds_entity_t r, void** b, int32_t count) : reader(r), buffers(b), n(count) {}
    Loan(const Loan&) = delete;
    Loan& operator=(const Loan&) = delete;
    ~Loan() {
      if (n > 0) {
        const dds_return_t rc = dds_return_loan(reader, buffers, n);
        if (rc < 0) LogError(DdsStatus(rc, "dds_return_loan"));
      }
    }
  };
};

}  // namespace aeromu::wire
