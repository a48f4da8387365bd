// Plain C++ value types of the aeromu topics and their conversions to/from
// the idlc-generated C types (idl/aeromu.idl). Samples cross the boundary
// only here: the rest of the project never sees an idlc type.
//
// Ownership (docs/wire.md, Loans): ToC() fills a CSample whose C struct *borrows* the
// value's vectors and strings (_release = false) and owns the rest (arrays of
// bounded strings, nested structs) in C++ storage; nothing in it is ever
// dds_free'd. dds_write serialises synchronously, so the borrowed memory only
// has to live for the duration of the call. FromC() deep-copies out of a
// sample, typically a loan that the Reader then returns.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"
#include "idl/aeromu.h"
#include "jobs/job.h"

namespace aeromu::wire {

// ---- limits: the IDL constants, named for C++ ------------------------------
inline constexpr size_t kMaxIdLength = aeromu_MAX_ID_LENGTH;
inline constexpr size_t kMaxNameLength = aeromu_MAX_NAME_LENGTH;
inline constexpr size_t kMaxHashLength = aeromu_MAX_HASH_LENGTH;
inline constexpr size_t kMaxMessageLength = aeromu_MAX_MESSAGE_LENGTH;
inline constexpr size_t kMaxModelBytes = aeromu_MAX_MODEL_BYTES;
inline constexpr size_t kMaxSweepPoints = aeromu_MAX_SWEEP_POINTS;
inline constexpr size_t kMaxSensors = aeromu_MAX_SENSORS;
inline constexpr size_t kMaxCoefficients = aeromu_MAX_COEFFICIENTS;
inline constexpr size_t kMaxMeasuredRows = aeromu_MAX_MEASURED_ROWS;
inline constexpr size_t kMaxResultJsonBytes = aeromu_MAX_RESULT_JSON_BYTES;
inline constexpr size_t kMaxResultArrays = aeromu_MAX_RESULT_ARRAYS;
inline constexpr size_t kMaxArrayDoubles = aeromu_MAX_ARRAY_DOUBLES;
inline constexpr size_t kMaxSourceLength = aeromu_MAX_SOURCE_LENGTH;
inline constexpr size_t kMaxAlphaNodes = aeromu_MAX_ALPHA_NODES;
inline constexpr size_t kMaxCandidates = aeromu_MAX_CANDIDATES;

// ---- topic names -------------------------------------------------------------
inline constexpr const char* kJobRequestTopic = "aeromu/job/request";
inline constexpr const char* kJobProgressTopic = "aeromu/job/progress";
inline constexpr const char* kJobResultTopic = "aeromu/job/result";
inline constexpr const char* kServerStatusTopic = "aeromu/server/status";

// ---- enums ------------------------------------------------------------------------
// Requests carry the job contract's own types (jobs/job.h); only the server
// state is the wire's alone. Same order and values as the IDL.
enum class ServerState { kStarting, kReady, kBusy, kDraining, kStopping };

/// `text` cut to at most `max_bytes` bytes at a UTF-8 boundary, NULs replaced by '?'.
std::string BoundedText(const std::string& text, size_t max_bytes);

// ---- values ---------------------------------------------------------------------
// operator== compares doubles with ==, so NaN != NaN; tests compare bitwise.

struct RequestHeaderValue {
  std::string client_id;      ///< Key. Unique per client process, <= kMaxIdLength bytes.
  uint64_t job_id = 0;        ///< Key. Per-client counter.
  std::string target_server;  ///< Server that must run the job; empty = any.
  friend bool operator==(const RequestHeaderValue&, const RequestHeaderValue&) = default;
};

struct ChunkInfoValue {
  uint64_t sweep_id = 0;  ///< job_id of the whole sweep (= job_id when not split).
  uint32_t index = 0;     ///< 0-based chunk index.
  uint32_t count = 1;     ///< Number of chunks.
  friend bool operator==(const ChunkInfoValue&, const ChunkInfoValue&) = default;
};

struct NamedArrayValue {
  std::string name;
  uint32_t rows = 0;
  uint32_t cols = 0;
  std::vector<double> data;  ///< Column-major, size rows * cols.
  friend bool operator==(const NamedArrayValue&, const NamedArrayValue&) = default;
};

/// A job request on the wire: the contract's request plus who asks (header) and
/// where it belongs in a split sweep (chunk). ToC/FromC map every field of
/// `job` to the IDL and back; docs/wire.md has the field table.
struct JobRequestValue {
  RequestHeaderValue header;
  jobs::JobRequest job;
  ChunkInfoValue chunk;
};

struct JobProgressValue {
  RequestHeaderValue header;
  std::string server_id;
  uint64_t done = 0;
  uint64_t total = 0;
  std::string message;
  friend bool operator==(const JobProgressValue&, const JobProgressValue&) = default;
};

struct JobResultValue {
  RequestHeaderValue header;
  std::string server_id;
  ChunkInfoValue chunk;
  StatusCode status = StatusCode::kOk;
  std::string message;
  std::string result_json;  ///< The CLI's --json document; empty unless status is kOk.
  std::vector<NamedArrayValue> arrays;
  /// The status carried by this result, as a Status.
  Status ToStatus() const { return status == StatusCode::kOk ? Status::Ok() : Status(status, message); }
  friend bool operator==(const JobResultValue&, const JobResultValue&) = default;
};

struct ServerStatusValue {
  std::string server_id;  ///< Key.
  std::string version;
  ServerState state = ServerState::kStarting;
  uint32_t threads = 0;
  uint32_t queue_length = 0;
  uint32_t queue_capacity = 0;
  uint32_t cached_models = 0;
  double uptime_s = 0.0;
  uint64_t jobs_completed = 0;
  friend bool operator==(const ServerStatusValue&, const ServerStatusValue&) = default;
};

// ---- C samples ---------------------------------------------------------------------

/// A generated C sample plus the storage its sequences point into. Move-only;
/// moving keeps every pointer valid (the storage is heap-allocated).
template <typename C>
class CSample {
 public:
  CSample() = default;
  CSample(const CSample&) = delete;
  CSample& operator=(const CSample&) = delete;
  CSample(CSample&&) noexcept = default;
  CSample& operator=(CSample&&) noexcept = default;

  const C& c() const { return *c_; }
  C& c() { return *c_; }

  /// Keeps `storage` alive as long as this sample and returns its data pointer.
  template <typename E>
  E* Keep(std::vector<E> storage) {
    auto owned = std::make_shared<std::vector<E>>(std::move(storage));
    E* data = owned->data();
    keep_.push_back(std::move(owned));
    return data;
  }

 private:
  std::unique_ptr<C> c_ = std::make_unique<C>();  // value-initialised: all zero
  std::vector<std::shared_ptr<void>> keep_;
};

/// Value → C. Fails with kInvalidArgument naming the field
/// ("JobRequest.model_document: 4194305 bytes exceeds the limit of 4194304")
/// if a string or sequence exceeds its IDL bound, a string holds a NUL byte
/// (it would be cut in a bounded C string) or an enum holds a value outside
/// its IDL literals. JobRequest.model_source is cut to its bound (BoundedText)
/// rather than refused: it only names the model in error messages. The result
/// borrows from `value`. On failure `out` may be partly filled; it still owns
/// (and frees) everything it holds.
Status ToC(const JobRequestValue& value, CSample<aeromu_JobRequest>* out);
Status ToC(const JobProgressValue& value, CSample<aeromu_JobProgress>* out);
Status ToC(const JobResultValue& value, CSample<aeromu_JobResult>* out);
Status ToC(const ServerStatusValue& value, CSample<aeromu_ServerStatus>* out);

/// C → value (deep copy). Fails with kInvalidArgument naming the field on an
/// out-of-range enum, a reserved literal or reserved member (STRUCTURE_REPEATED_*,
/// STRUCTURE_FULL_COMPLEX, coefficient names) or an over-bound sequence
/// (possible only for samples not produced by Cyclone, which enforces the
/// bounds on receipt). JobRequest defaults: alpha 0 -> 1, STRUCTURE_DEFAULT <->
/// an unset structure (the theory's default), LFT_DEFAULT -> minimal,
/// model_source "" -> "model_document".
/// For invalid samples (dispose/unregister) only the key fields are meaningful.
StatusOr<JobRequestValue> FromC(const aeromu_JobRequest& c);
StatusOr<JobProgressValue> FromC(const aeromu_JobProgress& c);
StatusOr<JobResultValue> FromC(const aeromu_JobResult& c);
StatusOr<ServerStatusValue> FromC(const aeromu_ServerStatus& c);

/// Maps value types to their C type, topic descriptor and default topic name.
template <typename V>
struct WireTraits;

template <>
struct WireTraits<JobRequestValue> {
  using CType = aeromu_JobRequest;
  static const dds_topic_descriptor_t* Descriptor() { return &aeromu_JobRequest_desc; }
  static constexpr const char* kTopicName = kJobRequestTopic;
  static constexpr const char* kTypeName = "JobRequest";
};
template <>
struct WireTraits<JobProgressValue> {
  using CType = aeromu_JobProgress;
  static const dds_topic_descriptor_t* Descriptor() { return &aeromu_JobProgress_desc; }
  static constexpr const char* kTopicName = kJobProgressTopic;
  static constexpr const char* kTypeName = "JobProgress";
};
template <>
struct WireTraits<JobResultValue> {
  using CType = aeromu_JobResult;
  static const dds_topic_descriptor_t* Descriptor() { return &aeromu_JobResult_desc; }
  static constexpr const char* kTopicName = kJobResultTopic;
  static constexpr const char* kTypeName = "JobResult";
};
template <>
struct WireTraits<ServerStatusValue> {
  using CType = aeromu_ServerStatus;
  static const dds_topic_descriptor_t* Descriptor() { return &aeromu_ServerStatus_desc; }
  static constexpr const char* kTopicName = kServerStatusTopic;
  static constexpr const char* kTypeName = "ServerStatus";
};

}  // namespace aeromu::wire
