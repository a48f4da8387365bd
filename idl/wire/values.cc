#include "idl/wire/values.h"

#include <array>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>

namespace aeromu::wire {

// The IDL enums mirror the C++ enums one to one.
#define AEROMU_SAME(c_value, cpp_value) static_assert(static_cast<int>(c_value) == static_cast<int>(cpp_value))
AEROMU_SAME(aeromu_STATUS_OK, StatusCode::kOk);
AEROMU_SAME(aeromu_STATUS_INVALID_ARGUMENT, StatusCode::kInvalidArgument);
AEROMU_SAME(aeromu_STATUS_FAILED_PRECONDITION, StatusCode::kFailedPrecondition);
AEROMU_SAME(aeromu_STATUS_NUMERICAL_ISSUE, StatusCode::kNumericalIssue);
AEROMU_SAME(aeromu_STATUS_NOT_CONVERGED, StatusCode::kNotConverged);
AEROMU_SAME(aeromu_STATUS_OUT_OF_RANGE, StatusCode::kOutOfRange);
AEROMU_SAME(aeromu_STATUS_CANCELLED, StatusCode::kCancelled);
AEROMU_SAME(aeromu_STATUS_DEADLINE_EXCEEDED, StatusCode::kDeadlineExceeded);
AEROMU_SAME(aeromu_STATUS_UNAVAILABLE, StatusCode::kUnavailable);
AEROMU_SAME(aeromu_STATUS_INTERNAL, StatusCode::kInternal);
AEROMU_SAME(aeromu_JOB_MODES, jobs::JobKind::kModes);
AEROMU_SAME(aeromu_JOB_FRF, jobs::JobKind::kFrf);
AEROMU_SAME(aeromu_JOB_FLUTTER, jobs::JobKind::kFlutter);
AEROMU_SAME(aeromu_JOB_MUVAL, jobs::JobKind::kMuval);
AEROMU_SAME(aeromu_JOB_MURS, jobs::JobKind::kMurs);
AEROMU_SAME(aeromu_JOB_ROBUST, jobs::JobKind::kRobust);
AEROMU_SAME(aeromu_JOB_MU, jobs::JobKind::kMu);
AEROMU_SAME(aeromu_JOB_DIAGNOSE, jobs::JobKind::kDiagnose);
AEROMU_SAME(aeromu_COEFFICIENTS_PAPER, jobs::CoefficientSet::kPaper);
AEROMU_SAME(aeromu_COEFFICIENTS_ALL, jobs::CoefficientSet::kAll);
AEROMU_SAME(aeromu_COEFFICIENTS_LISTED, jobs::CoefficientSet::kListed);
AEROMU_SAME(aeromu_NOISE_NONE, robust::NoiseModel::kNone);
AEROMU_SAME(aeromu_NOISE_COHERENCE, robust::NoiseModel::kCoherence);
AEROMU_SAME(aeromu_SERVER_STARTING, ServerState::kStarting);
AEROMU_SAME(aeromu_SERVER_READY, ServerState::kReady);
AEROMU_SAME(aeromu_SERVER_BUSY, ServerState::kBusy);
AEROMU_SAME(aeromu_SERVER_DRAINING, ServerState::kDraining);
AEROMU_SAME(aeromu_SERVER_STOPPING, ServerState::kStopping);

// The last literal of each IDL enum bounds what ToC writes and FromC accepts.
// Appending a literal to the IDL means updating its line here (and, for
// theories, structures and realisations, the switches below, which -Wswitch
// points at when the core enum grows).
constexpr auto kLastStatus = aeromu_STATUS_INTERNAL;
constexpr auto kLastKind = aeromu_JOB_DIAGNOSE;
constexpr auto kLastTheory = aeromu_THEORY_DLM;
constexpr auto kLastStructure = aeromu_STRUCTURE_MODAL_PARTICIPATION;
constexpr auto kLastCoefficientSet = aeromu_COEFFICIENTS_LISTED;
constexpr auto kLastRealisation = aeromu_LFT_PAPER;
constexpr auto kLastState = aeromu_SERVER_STOPPING;
constexpr auto kLastNoise = aeromu_NOISE_COHERENCE;
constexpr auto kLastWeightGrouping = aeromu_WEIGHTS_PER_MODE;
AEROMU_SAME(kLastStatus, StatusCode::kInternal);
AEROMU_SAME(kLastKind, jobs::kLastJobKind);
AEROMU_SAME(kLastCoefficientSet, jobs::CoefficientSet::kListed);
AEROMU_SAME(kLastState, ServerState::kStopping);
AEROMU_SAME(kLastNoise, robust::NoiseModel::kCoherence);
#undef AEROMU_SAME

// Every field of a measured point travels (ToC/FromC below); a new one in
// io::MeasuredFrfRow needs its IDL member first, or server mode would drop it.
static_assert(sizeof(jobs::MeasuredPoint) == 4 * sizeof(double) + sizeof(std::string) + sizeof(std::optional<double>),
              "jobs::MeasuredPoint changed: add the new field to idl/aeromu.idl MeasuredPoint and to ToC/FromC");

std::string BoundedText(const std::string& text, size_t max_bytes) {
  std::string out = text.size() <= max_bytes ? text : text.substr(0, max_bytes);
  if (out.size() < text.size()) {
    // Do not cut inside a UTF-8 sequence: drop trailing continuation bytes and their lead byte.
    size_t end = out.size();
    while (end > 0 && (static_cast<unsigned char>(out[end - 1]) & 0xC0) == 0x80) --end;
    if (end > 0 && (static_cast<unsigned char>(out[end - 1]) & 0x80)) --end;
    out.resize(end);
  }
  for (char& c : out)
    if (c == '\0') c = '?';
  return out;
}

namespace {

using NameStorage = std::array<char, sizeof(aeromu_Name)>;
static_assert(sizeof(NameStorage) == sizeof(aeromu_Name) && alignof(NameStorage) == 1);

Status TooLong(std::string_view field, size_t size, size_t limit, const char* unit) {
  return InvalidArgument(std::string(field) + ": " + std::to_string(size) + " " + unit +
                         " exceeds the limit of " + std::to_string(limit));
}

Status CheckCount(std::string_view field, size_t size, size_t limit, const char* unit = "elements") {
  return size > limit ? TooLong(field, size, limit, unit) : Status::Ok();
}

// std::string → bounded C string char[N] (at most N-1 bytes plus the NUL).
template <size_t N>
Status PutString(std::string_view field, const std::string& s, char (&dst)[N]) {
  AEROMU_RETURN_IF_ERROR(CheckCount(field, s.size(), N - 1, "bytes"));
  if (s.find('\0') != std::string::npos) {
    return InvalidArgument(std::string(field) + ": contains a NUL byte at offset " +
                           std::to_string(s.find('\0')));
  }
  std::memcpy(dst, s.data(), s.size());
  dst[s.size()] = '\0';
  return Status::Ok();
}

template <size_t N>
std::string GetString(const char (&src)[N]) {
  return std::string(src, strnlen(src, N - 1));
}

// Sequences that borrow the value's contiguous storage (read-only in dds_write).
template <typename Seq, typename E>
void Borrow(Seq& seq, const std::vector<E>& v) {
  seq._maximum = seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = v.empty() ? nullptr : const_cast<E*>(v.data());
  seq._release = false;
}
void Borrow(dds_sequence_char& seq, const std::string& s) {
  seq._maximum = seq._length = static_cast<uint32_t>(s.size());
  seq._buffer = s.empty() ? nullptr : const_cast<char*>(s.data());
  seq._release = false;
}

template <typename E>
std::vector<E> CopySeq(const E* buffer, uint32_t length) {
  if (length == 0 || buffer == nullptr) return {};
  return std::vector<E>(buffer, buffer + length);
}

template <typename Sample>
Status PutNames(std::string_view field, const std::vector<std::string>& names, size_t limit,
                dds_sequence_aeromu_Name& seq, Sample* out) {
  AEROMU_RETURN_IF_ERROR(CheckCount(field, names.size(), limit));
  std::vector<NameStorage> storage(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    aeromu_Name& dst = *reinterpret_cast<aeromu_Name*>(storage[i].data());
    AEROMU_RETURN_IF_ERROR(PutString(std::string(field) + "[" + std::to_string(i) + "]", names[i], dst));
  }
  seq._maximum = seq._length = static_cast<uint32_t>(names.size());
  seq._buffer = names.empty() ? nullptr : reinterpret_cast<aeromu_Name*>(out->Keep(std::move(storage)));
  seq._release = false;
  return Status::Ok();
}

StatusOr<std::vector<std::string>> GetNames(std::string_view field, const dds_sequence_aeromu_Name& seq,
                                            size_t limit) {
  AEROMU_RETURN_IF_ERROR(CheckCount(field, seq._length, limit));
  std::vector<std::string> names;
  names.reserve(seq._length);
  for (uint32_t i = 0; i < seq._length && seq._buffer != nullptr; ++i) names.push_back(GetString(seq._buffer[i]));
  return names;
}

Status UnknownEnum(std::string_view field, int64_t v, int64_t max) {
  return InvalidArgument(std::string(field) + ": unknown value " + std::to_string(v) + " (the IDL enum has 0.." +
                         std::to_string(max) + ")");
}

// A contract enum holding none of its enumerators (a static_cast'ed integer).
Status UnknownValue(std::string_view field, int64_t v) {
  return InvalidArgument(std::string(field) + ": unknown value " + std::to_string(v));
}

// C enum -> C++ enum. The C field may hold any 32-bit value (a foreign writer,
// a newer IDL), so it is range-checked instead of cast. It is read as its
// underlying integer: loading an out-of-range value through the C enum type is
// undefined behaviour in C++ (UBSan: "not a valid value for type").
template <typename E, typename C>
StatusOr<E> GetEnum(std::string_view field, const C& c_field, C c_max) {
  std::underlying_type_t<C> raw;
  static_assert(sizeof raw == sizeof c_field);
  std::memcpy(&raw, &c_field, sizeof raw);
  const auto v = static_cast<int64_t>(raw);
  if (v < 0 || v > static_cast<int64_t>(c_max)) return UnknownEnum(field, v, static_cast<int64_t>(c_max));
  return static_cast<E>(v);
}

// C boolean -> bool, for the same reason as GetEnum: Cyclone DDS 0.10 does not check
// a boolean's byte, and a bool holding anything but 0 or 1 is undefined behaviour in
// C++ (UBSan, fuzz_wire: "load of value 8, which is not a valid value for type 'bool'").
StatusOr<bool> GetBool(std::string_view field, const bool& c_field) {
  static_assert(sizeof c_field == 1);
  unsigned char raw;
  std::memcpy(&raw, &c_field, 1);
  if (raw > 1) return InvalidArgument(std::string(field) + " = " + std::to_string(raw) + ": a boolean is 0 or 1");
  return raw == 1;
}

// C++ enum -> C enum; a static_cast'ed out-of-range value is refused by name.
// Left to Cyclone, dds_write would fail without naming the field, and Cyclone
// 0.10.2 leaks 256 bytes on every write that fails in serialisation (LSan).
template <typename C, typename E>
Status PutEnum(std::string_view field, E value, C c_max, C& dst) {
  const auto v = static_cast<int64_t>(value);
  if (v < 0 || v > static_cast<int64_t>(c_max)) return UnknownEnum(field, v, static_cast<int64_t>(c_max));
  dst = static_cast<C>(v);
  return Status::Ok();
}

Status PutHeader(std::string_view type, const RequestHeaderValue& v, aeromu_RequestHeader& c) {
  const std::string prefix = std::string(type) + ".header.";
  AEROMU_RETURN_IF_ERROR(PutString(prefix + "client_id", v.client_id, c.client_id));
  AEROMU_RETURN_IF_ERROR(PutString(prefix + "target_server", v.target_server, c.target_server));
  c.job_id = v.job_id;
  return Status::Ok();
}

RequestHeaderValue GetHeader(const aeromu_RequestHeader& c) {
  return RequestHeaderValue{GetString(c.client_id), c.job_id, GetString(c.target_server)};
}

void PutChunk(const ChunkInfoValue& v, aeromu_ChunkInfo& c) {
  c.sweep_id = v.sweep_id;
  c.index = v.index;
  c.count = v.count;
}
ChunkInfoValue GetChunk(const aeromu_ChunkInfo& c) { return ChunkInfoValue{c.sweep_id, c.index, c.count}; }

}  // namespace

// ---- JobRequest -----------------------------------------------------------------
namespace {

// The contract's enums <-> their IDL literals. No default cases: a new core
// enumerator stops the build here (-Wswitch) until it has its literal.
Status PutTheory(const std::optional<aero::Theory>& theory, aeromu_Theory& c) {
  if (!theory) {
    c = aeromu_THEORY_MODEL_DEFAULT;
    return Status::Ok();
  }
  switch (*theory) {
    case aero::Theory::kStrip: c = aeromu_THEORY_STRIP; return Status::Ok();
    case aero::Theory::kLiftingLine: c = aeromu_THEORY_LIFTING_LINE; return Status::Ok();
    case aero::Theory::kDlm: c = aeromu_THEORY_DLM; return Status::Ok();
  }
  return UnknownValue("JobRequest.theory", static_cast<int64_t>(*theory));
}

StatusOr<std::optional<aero::Theory>> GetTheory(const aeromu_Theory& c) {
  AEROMU_ASSIGN_OR_RETURN(const auto v, (GetEnum<aeromu_Theory>("JobRequest.theory", c, kLastTheory)));
  switch (v) {
    case aeromu_THEORY_MODEL_DEFAULT: return std::optional<aero::Theory>();
    case aeromu_THEORY_STRIP: return std::optional<aero::Theory>(aero::Theory::kStrip);
    case aeromu_THEORY_LIFTING_LINE: return std::optional<aero::Theory>(aero::Theory::kLiftingLine);
    case aeromu_THEORY_DLM: return std::optional<aero::Theory>(aero::Theory::kDlm);
  }
  return UnknownEnum("JobRequest.theory", v, kLastTheory);
}

Status PutStructure(const std::optional<robust::UncertaintyStructure>& structure, aeromu_UncertaintyStructure& c) {
  if (!structure) {
    c = aeromu_STRUCTURE_DEFAULT;
    return Status::Ok();
  }
  const robust::UncertaintyStructure s = *structure;
  switch (s) {
    case robust::UncertaintyStructure::kPerCoefficient: c = aeromu_STRUCTURE_PER_COEFFICIENT; return Status::Ok();
    case robust::UncertaintyStructure::kModalParticipation:
      c = aeromu_STRUCTURE_MODAL_PARTICIPATION;
      return Status::Ok();
  }
  return UnknownValue("JobRequest.uncertainty.structure", static_cast<int64_t>(s));
}

StatusOr<std::optional<robust::UncertaintyStructure>> GetStructure(const aeromu_UncertaintyStructure& c) {
  constexpr const char* kField = "JobRequest.uncertainty.structure";
  AEROMU_ASSIGN_OR_RETURN(const auto v, (GetEnum<aeromu_UncertaintyStructure>(kField, c, kLastStructure)));
  const char* reserved = nullptr;
  switch (v) {
    case aeromu_STRUCTURE_DEFAULT: return std::optional<robust::UncertaintyStructure>();
    case aeromu_STRUCTURE_PER_COEFFICIENT: return std::optional(robust::UncertaintyStructure::kPerCoefficient);
    case aeromu_STRUCTURE_MODAL_PARTICIPATION: return std::optional(robust::UncertaintyStructure::kModalParticipation);
    case aeromu_STRUCTURE_REPEATED_COMPLEX: reserved = "STRUCTURE_REPEATED_COMPLEX"; break;
    case aeromu_STRUCTURE_REPEATED_REAL: reserved = "STRUCTURE_REPEATED_REAL"; break;
    case aeromu_STRUCTURE_FULL_COMPLEX: reserved = "STRUCTURE_FULL_COMPLEX"; break;
  }
  if (reserved == nullptr) return UnknownEnum(kField, v, kLastStructure);
  return InvalidArgument(std::string(kField) + ": " + reserved + " (" + std::to_string(static_cast<int>(v)) +
                         ") is reserved and not supported; use STRUCTURE_DEFAULT, STRUCTURE_PER_COEFFICIENT "
                         "or STRUCTURE_MODAL_PARTICIPATION");
}

Status PutRealisation(robust::LftRealisation r, aeromu_LftRealisation& c) {
  switch (r) {
    case robust::LftRealisation::kMinimal: c = aeromu_LFT_MINIMAL; return Status::Ok();
    case robust::LftRealisation::kPaper: c = aeromu_LFT_PAPER; return Status::Ok();
  }
  return UnknownValue("JobRequest.uncertainty.realisation", static_cast<int64_t>(r));
}

StatusOr<robust::LftRealisation> GetRealisation(const aeromu_LftRealisation& c) {
  constexpr const char* kField = "JobRequest.uncertainty.realisation";
  AEROMU_ASSIGN_OR_RETURN(const auto v, (GetEnum<aeromu_LftRealisation>(kField, c, kLastRealisation)));
  switch (v) {
    case aeromu_LFT_DEFAULT:
    case aeromu_LFT_MINIMAL: return robust::LftRealisation::kMinimal;
    case aeromu_LFT_PAPER: return robust::LftRealisation::kPaper;
  }
  return UnknownEnum(kField, v, kLastRealisation);
}

Status PutUncertainty(const jobs::UncertaintySpec& u, aeromu_UncertaintySettings& c,
                      CSample<aeromu_JobRequest>* out) {
  c.coefficients = {};  // reserved: never written
  AEROMU_RETURN_IF_ERROR(PutStructure(u.structure, c.structure));
  c.alpha = u.alpha;
  AEROMU_RETURN_IF_ERROR(PutRealisation(u.realisation, c.realisation));
  AEROMU_RETURN_IF_ERROR(
      PutEnum("JobRequest.uncertainty.coefficient_set", u.set, kLastCoefficientSet, c.coefficient_set));
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.uncertainty.coefficient_ranges", u.coefficients.size(),
                                    kMaxCoefficients));
  std::vector<aeromu_CoefficientRange> ranges(u.coefficients.size());
  for (size_t i = 0; i < ranges.size(); ++i) {
    const jobs::CoefficientRange& r = u.coefficients[i];
    ranges[i] = {r.mode, r.first_term, r.last_term, r.weight};
  }
  c.coefficient_ranges._maximum = c.coefficient_ranges._length = static_cast<uint32_t>(ranges.size());
  c.coefficient_ranges._buffer = ranges.empty() ? nullptr : out->Keep(std::move(ranges));
  c.coefficient_ranges._release = false;
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.uncertainty.alpha_table", u.alpha_table.size(), kMaxAlphaNodes));
  std::vector<aeromu_AlphaNode> nodes(u.alpha_table.size());
  for (size_t i = 0; i < nodes.size(); ++i) nodes[i] = {u.alpha_table[i].first, u.alpha_table[i].second};
  c.alpha_table._maximum = c.alpha_table._length = static_cast<uint32_t>(nodes.size());
  c.alpha_table._buffer = nodes.empty() ? nullptr : out->Keep(std::move(nodes));
  c.alpha_table._release = false;
  AEROMU_RETURN_IF_ERROR(
      PutString("JobRequest.uncertainty.validated_model_hash", u.validated_model_hash, c.validated_model_hash));
  return Status::Ok();
}

StatusOr<jobs::UncertaintySpec> GetUncertainty(const aeromu_UncertaintySettings& c) {
  if (c.coefficients._length > 0)
    return InvalidArgument("JobRequest.uncertainty.coefficients: " + std::to_string(c.coefficients._length) +
                           " coefficient names, a reserved member that is no longer read; send "
                           "coefficient_set and coefficient_ranges");
  jobs::UncertaintySpec u;
  AEROMU_ASSIGN_OR_RETURN(u.structure, GetStructure(c.structure));
  u.alpha = c.alpha == 0.0 ? jobs::UncertaintySpec{}.alpha : c.alpha;  // 0 = not given
  AEROMU_ASSIGN_OR_RETURN(u.realisation, GetRealisation(c.realisation));
  AEROMU_ASSIGN_OR_RETURN(u.set, (GetEnum<jobs::CoefficientSet>("JobRequest.uncertainty.coefficient_set",
                                                                 c.coefficient_set, kLastCoefficientSet)));
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.uncertainty.coefficient_ranges", c.coefficient_ranges._length,
                                    kMaxCoefficients));
  u.coefficients.reserve(c.coefficient_ranges._length);
  for (uint32_t i = 0; i < c.coefficient_ranges._length && c.coefficient_ranges._buffer != nullptr; ++i) {
    const aeromu_CoefficientRange& r = c.coefficient_ranges._buffer[i];
    u.coefficients.push_back(jobs::CoefficientRange{r.mode, r.first_term, r.last_term, r.weight});
  }
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.uncertainty.alpha_table", c.alpha_table._length, kMaxAlphaNodes));
  u.alpha_table.reserve(c.alpha_table._length);
  for (uint32_t i = 0; i < c.alpha_table._length && c.alpha_table._buffer != nullptr; ++i)
    u.alpha_table.push_back({c.alpha_table._buffer[i].k, c.alpha_table._buffer[i].alpha});
  u.validated_model_hash = GetString(c.validated_model_hash);
  return u;
}

Status PutWeightGrouping(robust::WeightGrouping g, aeromu_WeightGrouping& c) {
  switch (g) {
    case robust::WeightGrouping::kCoefficient: c = aeromu_WEIGHTS_PER_COEFFICIENT; return Status::Ok();
    case robust::WeightGrouping::kMode: c = aeromu_WEIGHTS_PER_MODE; return Status::Ok();
  }
  return UnknownValue("JobRequest.validation.weight_grouping", static_cast<int64_t>(g));
}

StatusOr<robust::WeightGrouping> GetWeightGrouping(const aeromu_WeightGrouping& c) {
  constexpr const char* kField = "JobRequest.validation.weight_grouping";
  AEROMU_ASSIGN_OR_RETURN(const auto v, (GetEnum<aeromu_WeightGrouping>(kField, c, kLastWeightGrouping)));
  switch (v) {
    case aeromu_WEIGHTS_PER_COEFFICIENT: return robust::WeightGrouping::kCoefficient;
    case aeromu_WEIGHTS_PER_MODE: return robust::WeightGrouping::kMode;
  }
  return UnknownEnum(kField, v, kLastWeightGrouping);
}

// Values travel as given (the job kind's check refuses bad ones, naming them);
// only a confidence of 0 means "not given", as an older client sends.
Status PutValidation(const jobs::ValidationSpec& v, aeromu_ValidationSettings& c) {
  AEROMU_RETURN_IF_ERROR(PutEnum("JobRequest.validation.noise", v.noise, kLastNoise, c.noise));
  c.averages = v.averages;
  c.confidence = v.confidence;
  c.band_min_hz = v.band_min_hz;
  c.band_max_hz = v.band_max_hz;
  c.alpha_intervals = v.alpha_intervals;
  c.estimate_weights = v.estimate_weights;
  AEROMU_RETURN_IF_ERROR(PutWeightGrouping(v.weight_grouping, c.weight_grouping));
  c.points_total = v.points_total;
  return Status::Ok();
}

StatusOr<jobs::ValidationSpec> GetValidation(const aeromu_ValidationSettings& c) {
  jobs::ValidationSpec v;
  AEROMU_ASSIGN_OR_RETURN(v.noise,
                          (GetEnum<robust::NoiseModel>("JobRequest.validation.noise", c.noise, kLastNoise)));
  v.averages = c.averages;
  v.confidence = c.confidence == 0.0 ? jobs::ValidationSpec{}.confidence : c.confidence;
  v.band_min_hz = c.band_min_hz;
  v.band_max_hz = c.band_max_hz;
  v.alpha_intervals = c.alpha_intervals;
  AEROMU_ASSIGN_OR_RETURN(v.estimate_weights, GetBool("JobRequest.validation.estimate_weights", c.estimate_weights));
  AEROMU_ASSIGN_OR_RETURN(v.weight_grouping, GetWeightGrouping(c.weight_grouping));
  v.points_total = c.points_total;
  return v;
}

// Values travel as given (the diagnose kind's check names bad ones); names
// beyond their bound are refused here, naming the field.
Status PutDiagnosis(const jobs::DiagnosisSpec& d, aeromu_JobRequest& c, CSample<aeromu_JobRequest>* out) {
  c.diagnosis_averages = d.averages;
  AEROMU_RETURN_IF_ERROR(
      CheckCount("JobRequest.diagnosis.holdout_speeds_m_s", d.holdout_speeds_m_s.size(), kMaxSweepPoints));
  Borrow(c.diagnosis_holdout_speeds_m_s, d.holdout_speeds_m_s);
  AEROMU_RETURN_IF_ERROR(PutNames("JobRequest.diagnosis.candidates", d.candidates, kMaxCandidates, c.diagnosis_candidates, out));
  c.diagnosis_hann_window = d.hann_window;
  AEROMU_RETURN_IF_ERROR(PutString("JobRequest.diagnosis.aero_correction", d.aero_correction, c.diagnosis_aero_correction));
  c.diagnosis_aero_correction_degree = d.aero_correction_degree;
  c.diagnosis_aero_correction_motion_only = d.aero_correction_motion_only;
  c.diagnosis_has_measured_flutter = d.measured_flutter_speed_m_s.has_value();
  c.diagnosis_measured_flutter_speed_m_s = d.measured_flutter_speed_m_s.value_or(0.0);
  c.diagnosis_measured_flutter_frequency_hz = d.measured_flutter_frequency_hz;
  AEROMU_RETURN_IF_ERROR(
      PutString("JobRequest.diagnosis.measured_flutter_kind", d.measured_flutter_kind, c.diagnosis_measured_flutter_kind));
  c.diagnosis_alpha_points = d.alpha_points;
  // A name for error messages only: cut rather than refused.
  AEROMU_RETURN_IF_ERROR(PutString("JobRequest.diagnosis.data_source", BoundedText(d.data_source, kMaxSourceLength),
                                   c.diagnosis_data_source));
  c.diagnosis_fits_only = d.fits_only;
  c.diagnosis_flutter_speed_sigma = d.flutter_speed_sigma;
  c.diagnosis_flutter_not_evidence = d.flutter_speed_sigma == 0.0;
  return Status::Ok();
}

StatusOr<jobs::DiagnosisSpec> GetDiagnosis(const aeromu_JobRequest& c) {
  jobs::DiagnosisSpec d;
  d.averages = c.diagnosis_averages;
  AEROMU_RETURN_IF_ERROR(
      CheckCount("JobRequest.diagnosis.holdout_speeds_m_s", c.diagnosis_holdout_speeds_m_s._length, kMaxSweepPoints));
  d.holdout_speeds_m_s = CopySeq(c.diagnosis_holdout_speeds_m_s._buffer, c.diagnosis_holdout_speeds_m_s._length);
  AEROMU_ASSIGN_OR_RETURN(d.candidates, GetNames("JobRequest.diagnosis.candidates", c.diagnosis_candidates, kMaxCandidates));
  AEROMU_ASSIGN_OR_RETURN(d.hann_window, GetBool("JobRequest.diagnosis_hann_window", c.diagnosis_hann_window));
  d.aero_correction = GetString(c.diagnosis_aero_correction);
  d.aero_correction_degree = c.diagnosis_aero_correction_degree;
  AEROMU_ASSIGN_OR_RETURN(d.aero_correction_motion_only, GetBool("JobRequest.diagnosis_aero_correction_motion_only",
                                                                   c.diagnosis_aero_correction_motion_only));
  AEROMU_ASSIGN_OR_RETURN(const bool has_flutter,
                          GetBool("JobRequest.diagnosis_has_measured_flutter", c.diagnosis_has_measured_flutter));
  if (has_flutter) d.measured_flutter_speed_m_s = c.diagnosis_measured_flutter_speed_m_s;
  d.measured_flutter_frequency_hz = c.diagnosis_measured_flutter_frequency_hz;
  d.measured_flutter_kind = GetString(c.diagnosis_measured_flutter_kind);
  d.alpha_points = c.diagnosis_alpha_points;
  d.data_source = GetString(c.diagnosis_data_source);
  AEROMU_ASSIGN_OR_RETURN(d.fits_only, GetBool("JobRequest.diagnosis_fits_only", c.diagnosis_fits_only));
  AEROMU_ASSIGN_OR_RETURN(const bool not_evidence,
                          GetBool("JobRequest.diagnosis_flutter_not_evidence", c.diagnosis_flutter_not_evidence));
  d.flutter_speed_sigma = not_evidence ? 0.0
                          : c.diagnosis_flutter_speed_sigma == 0.0 ? jobs::DiagnosisSpec{}.flutter_speed_sigma
                                                                   : c.diagnosis_flutter_speed_sigma;
  return d;
}

// The job layer's name for a model without one (the wire's empty model_source).
constexpr const char* kDefaultModelSource = "model_document";

}  // namespace

Status ToC(const JobRequestValue& v, CSample<aeromu_JobRequest>* out) {
  aeromu_JobRequest& c = out->c();
  const jobs::JobRequest& j = v.job;
  AEROMU_RETURN_IF_ERROR(PutHeader("JobRequest", v.header, c.header));
  AEROMU_RETURN_IF_ERROR(PutEnum("JobRequest.kind", j.kind, kLastKind, c.kind));
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.model_document", j.model_toml.size(), kMaxModelBytes, "bytes"));
  Borrow(c.model_document, j.model_toml);
  AEROMU_RETURN_IF_ERROR(PutString("JobRequest.model_hash", j.model_hash, c.model_hash));
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.speeds_m_s", j.speeds_m_s.size(), kMaxSweepPoints));
  Borrow(c.speeds_m_s, j.speeds_m_s);
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.frequencies_hz", j.frequencies_hz.size(), kMaxSweepPoints));
  Borrow(c.frequencies_hz, j.frequencies_hz);
  AEROMU_RETURN_IF_ERROR(PutNames("JobRequest.sensors", j.sensors, kMaxSensors, c.sensors, out));
  AEROMU_RETURN_IF_ERROR(PutTheory(j.theory, c.theory));
  AEROMU_RETURN_IF_ERROR(PutUncertainty(j.uncertainty, c.uncertainty, out));
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.measured", j.measured.size(), kMaxMeasuredRows, "rows"));
  std::vector<aeromu_MeasuredPoint> rows(j.measured.size());
  for (size_t i = 0; i < j.measured.size(); ++i) {
    const jobs::MeasuredPoint& m = j.measured[i];
    rows[i].speed_m_s = m.speed_m_s;
    rows[i].frequency_hz = m.frequency_hz;
    rows[i].re = m.re;
    rows[i].im = m.im;
    rows[i].has_coherence = m.coherence.has_value();
    rows[i].coherence = m.coherence.value_or(0.0);
    AEROMU_RETURN_IF_ERROR(
        PutString("JobRequest.measured[" + std::to_string(i) + "].sensor", m.sensor, rows[i].sensor));
  }
  c.measured._maximum = c.measured._length = static_cast<uint32_t>(rows.size());
  c.measured._buffer = rows.empty() ? nullptr : out->Keep(std::move(rows));
  c.measured._release = false;
  PutChunk(v.chunk, c.chunk);
  c.envelope_min_speed_m_s = j.envelope_min_speed_m_s;
  c.envelope_max_frequency_hz = j.envelope_max_frequency_hz;
  // A name for error messages only: a long path is cut rather than refused.
  AEROMU_RETURN_IF_ERROR(
      PutString("JobRequest.model_source", BoundedText(j.model_source, kMaxSourceLength), c.model_source));
  AEROMU_RETURN_IF_ERROR(PutValidation(j.validation, c.validation));
  AEROMU_RETURN_IF_ERROR(PutDiagnosis(j.diagnosis, c, out));
  return Status::Ok();
}

StatusOr<JobRequestValue> FromC(const aeromu_JobRequest& c) {
  JobRequestValue v;
  jobs::JobRequest& j = v.job;
  v.header = GetHeader(c.header);
  AEROMU_ASSIGN_OR_RETURN(j.kind, (GetEnum<jobs::JobKind>("JobRequest.kind", c.kind, kLastKind)));
  AEROMU_RETURN_IF_ERROR(
      CheckCount("JobRequest.model_document", c.model_document._length, kMaxModelBytes, "bytes"));
  if (c.model_document._length > 0 && c.model_document._buffer != nullptr) {
    j.model_toml.assign(c.model_document._buffer, c.model_document._length);
  }
  j.model_hash = GetString(c.model_hash);
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.speeds_m_s", c.speeds_m_s._length, kMaxSweepPoints));
  j.speeds_m_s = CopySeq(c.speeds_m_s._buffer, c.speeds_m_s._length);
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.frequencies_hz", c.frequencies_hz._length, kMaxSweepPoints));
  j.frequencies_hz = CopySeq(c.frequencies_hz._buffer, c.frequencies_hz._length);
  AEROMU_ASSIGN_OR_RETURN(j.sensors, GetNames("JobRequest.sensors", c.sensors, kMaxSensors));
  AEROMU_ASSIGN_OR_RETURN(j.theory, GetTheory(c.theory));
  AEROMU_ASSIGN_OR_RETURN(j.uncertainty, GetUncertainty(c.uncertainty));
  AEROMU_RETURN_IF_ERROR(CheckCount("JobRequest.measured", c.measured._length, kMaxMeasuredRows, "rows"));
  j.measured.reserve(c.measured._length);
  for (uint32_t i = 0; i < c.measured._length && c.measured._buffer != nullptr; ++i) {
    const aeromu_MeasuredPoint& m = c.measured._buffer[i];
    AEROMU_ASSIGN_OR_RETURN(const bool has_coherence,
                            GetBool("JobRequest.measured[" + std::to_string(i) + "].has_coherence", m.has_coherence));
    j.measured.push_back(jobs::MeasuredPoint{m.speed_m_s, m.frequency_hz, GetString(m.sensor), m.re, m.im,
                                             has_coherence ? std::optional<double>(m.coherence) : std::nullopt});
  }
  v.chunk = GetChunk(c.chunk);
  j.envelope_min_speed_m_s = c.envelope_min_speed_m_s;
  j.envelope_max_frequency_hz = c.envelope_max_frequency_hz;
  j.model_source = GetString(c.model_source);
  if (j.model_source.empty()) j.model_source = kDefaultModelSource;
  AEROMU_ASSIGN_OR_RETURN(j.validation, GetValidation(c.validation));
  AEROMU_ASSIGN_OR_RETURN(j.diagnosis, GetDiagnosis(c));
  return v;
}

// ---- JobProgress ----------------------------------------------------------------

Status ToC(const JobProgressValue& v, CSample<aeromu_JobProgress>* out) {
  aeromu_JobProgress& c = out->c();
  AEROMU_RETURN_IF_ERROR(PutHeader("JobProgress", v.header, c.header));
  AEROMU_RETURN_IF_ERROR(PutString("JobProgress.server_id", v.server_id, c.server_id));
  c.done = v.done;
  c.total = v.total;
  AEROMU_RETURN_IF_ERROR(PutString("JobProgress.message", v.message, c.message));
  return Status::Ok();
}

StatusOr<JobProgressValue> FromC(const aeromu_JobProgress& c) {
  JobProgressValue v;
  v.header = GetHeader(c.header);
  v.server_id = GetString(c.server_id);
  v.done = c.done;
  v.total = c.total;
  v.message = GetString(c.message);
  return v;
}

// ---- JobResult ------------------------------------------------------------------

Status ToC(const JobResultValue& v, CSample<aeromu_JobResult>* out) {
  aeromu_JobResult& c = out->c();
  AEROMU_RETURN_IF_ERROR(PutHeader("JobResult", v.header, c.header));
  AEROMU_RETURN_IF_ERROR(PutString("JobResult.server_id", v.server_id, c.server_id));
  PutChunk(v.chunk, c.chunk);
  AEROMU_RETURN_IF_ERROR(PutEnum("JobResult.status", v.status, kLastStatus, c.status));
  AEROMU_RETURN_IF_ERROR(PutString("JobResult.message", v.message, c.message));
  AEROMU_RETURN_IF_ERROR(CheckCount("JobResult.result_json", v.result_json.size(), kMaxResultJsonBytes, "bytes"));
  Borrow(c.result_json, v.result_json);
  AEROMU_RETURN_IF_ERROR(CheckCount("JobResult.arrays", v.arrays.size(), kMaxResultArrays, "arrays"));
  std::vector<aeromu_NamedArray> arrays(v.arrays.size());
  for (size_t i = 0; i < v.arrays.size(); ++i) {
    const NamedArrayValue& a = v.arrays[i];
    const std::string field = "JobResult.arrays[" + std::to_string(i) + "]";
    AEROMU_RETURN_IF_ERROR(PutString(field + ".name", a.name, arrays[i].name));
    AEROMU_RETURN_IF_ERROR(CheckCount(field + ".data", a.data.size(), kMaxArrayDoubles));
    if (static_cast<uint64_t>(a.rows) * a.cols != a.data.size()) {
      return InvalidArgument(field + ".data: " + std::to_string(a.data.size()) + " values but rows x cols = " +
                             std::to_string(a.rows) + " x " + std::to_string(a.cols));
    }
    arrays[i].rows = a.rows;
    arrays[i].cols = a.cols;
    Borrow(arrays[i].data, a.data);
  }
  c.arrays._maximum = c.arrays._length = static_cast<uint32_t>(arrays.size());
  c.arrays._buffer = arrays.empty() ? nullptr : out->Keep(std::move(arrays));
  c.arrays._release = false;
  return Status::Ok();
}

StatusOr<JobResultValue> FromC(const aeromu_JobResult& c) {
  JobResultValue v;
  v.header = GetHeader(c.header);
  v.server_id = GetString(c.server_id);
  v.chunk = GetChunk(c.chunk);
  AEROMU_ASSIGN_OR_RETURN(v.status, (GetEnum<StatusCode>("JobResult.status", c.status, kLastStatus)));
  v.message = GetString(c.message);
  AEROMU_RETURN_IF_ERROR(CheckCount("JobResult.result_json", c.result_json._length, kMaxResultJsonBytes, "bytes"));
  if (c.result_json._length > 0 && c.result_json._buffer != nullptr) {
    v.result_json.assign(c.result_json._buffer, c.result_json._length);
  }
  AEROMU_RETURN_IF_ERROR(CheckCount("JobResult.arrays", c.arrays._length, kMaxResultArrays, "arrays"));
  v.arrays.reserve(c.arrays._length);
  for (uint32_t i = 0; i < c.arrays._length && c.arrays._buffer != nullptr; ++i) {
    const aeromu_NamedArray& a = c.arrays._buffer[i];
    AEROMU_RETURN_IF_ERROR(CheckCount("JobResult.arrays[" + std::to_string(i) + "].data", a.data._length,
                                      kMaxArrayDoubles));
    v.arrays.push_back(NamedArrayValue{GetString(a.name), a.rows, a.cols, CopySeq(a.data._buffer, a.data._length)});
  }
  return v;
}

// ---- ServerStatus ---------------------------------------------------------------

Status ToC(const ServerStatusValue& v, CSample<aeromu_ServerStatus>* out) {
  aeromu_ServerStatus& c = out->c();
  AEROMU_RETURN_IF_ERROR(PutString("ServerStatus.server_id", v.server_id, c.server_id));
  AEROMU_RETURN_IF_ERROR(PutString("ServerStatus.version", v.version, c.version));
  AEROMU_RETURN_IF_ERROR(PutEnum("ServerStatus.state", v.state, kLastState, c.state));
  c.threads = v.threads;
  c.queue_length = v.queue_length;
  c.queue_capacity = v.queue_capacity;
  c.cached_models = v.cached_models;
  c.uptime_s = v.uptime_s;
  c.jobs_completed = v.jobs_completed;
  return Status::Ok();
}

StatusOr<ServerStatusValue> FromC(const aeromu_ServerStatus& c) {
  ServerStatusValue v;
  v.server_id = GetString(c.server_id);
  v.version = GetString(c.version);
  AEROMU_ASSIGN_OR_RETURN(v.state, (GetEnum<ServerState>("ServerStatus.state", c.state, kLastState)));
  v.threads = c.threads;
  v.queue_length = c.queue_length;
  v.queue_capacity = c.queue_capacity;
  v.cached_models = c.cached_models;
  v.uptime_s = c.uptime_s;
  v.jobs_completed = c.jobs_completed;
  return v;
}

}  // namespace aeromu::wire
