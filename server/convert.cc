#include "server/convert.h"

#include <cmath>

namespace aeromu::service {
namespace {

std::string EnumValue(int v) { return std::to_string(v); }

}  // namespace

StatusOr<jobs::JobKind> ToJobKind(wire::JobKind kind) {
  switch (kind) {
    case wire::JobKind::kModes: return jobs::JobKind::kModes;
    case wire::JobKind::kFrf: return jobs::JobKind::kFrf;
    case wire::JobKind::kFlutter: return jobs::JobKind::kFlutter;
    case wire::JobKind::kMuval: return jobs::JobKind::kMuval;
    case wire::JobKind::kMurs: return jobs::JobKind::kMurs;
    case wire::JobKind::kRobust: return jobs::JobKind::kRobust;
    case wire::JobKind::kMu: return jobs::JobKind::kMu;
  }
  return InvalidArgument("JobRequest.kind: unknown value " + EnumValue(static_cast<int>(kind)));
}

wire::JobKind ToWireKind(jobs::JobKind kind) {
  switch (kind) {
    case jobs::JobKind::kModes: return wire::JobKind::kModes;
    case jobs::JobKind::kFrf: return wire::JobKind::kFrf;
    case jobs::JobKind::kFlutter: return wire::JobKind::kFlutter;
    case jobs::JobKind::kMuval: return wire::JobKind::kMuval;
    case jobs::JobKind::kMurs: return wire::JobKind::kMurs;
    case jobs::JobKind::kRobust: return wire::JobKind::kRobust;
    case jobs::JobKind::kMu: return wire::JobKind::kMu;
  }
  return wire::JobKind::kModes;  // unreachable for valid enum values
}

StatusOr<std::optional<std::string>> ToJobTheory(wire::Theory theory) {
  switch (theory) {
    case wire::Theory::kModelDefault: return std::optional<std::string>();
    case wire::Theory::kStrip: return std::optional<std::string>("strip");
    case wire::Theory::kLiftingLine: return std::optional<std::string>("lifting-line");
  }
  return InvalidArgument("JobRequest.theory: unknown value " + EnumValue(static_cast<int>(theory)));
}

StatusOr<wire::Theory> ToWireTheory(const std::optional<std::string>& theory) {
  if (!theory) return wire::Theory::kModelDefault;
  if (*theory == "strip") return wire::Theory::kStrip;
  if (*theory == "lifting-line") return wire::Theory::kLiftingLine;
  return InvalidArgument("JobRequest.theory: \"" + BoundedText(*theory, 64) +
                         "\" is not \"strip\" or \"lifting-line\"");
}

StatusOr<std::string> ToJobStructure(wire::UncertaintyStructure structure) {
  switch (structure) {
    case wire::UncertaintyStructure::kDefault: return std::string();
    case wire::UncertaintyStructure::kRepeatedComplex: return std::string("repeated-complex");
    case wire::UncertaintyStructure::kRepeatedReal: return std::string("repeated-real");
    case wire::UncertaintyStructure::kFullComplex: return std::string("full-complex");
  }
  return InvalidArgument("JobRequest.uncertainty.structure: unknown value " +
                         EnumValue(static_cast<int>(structure)));
}

StatusOr<wire::UncertaintyStructure> ToWireStructure(const std::string& structure) {
  if (structure.empty()) return wire::UncertaintyStructure::kDefault;
  if (structure == "repeated-complex") return wire::UncertaintyStructure::kRepeatedComplex;
  if (structure == "repeated-real") return wire::UncertaintyStructure::kRepeatedReal;
  if (structure == "full-complex") return wire::UncertaintyStructure::kFullComplex;
  return InvalidArgument("JobRequest.uncertainty.structure: \"" + BoundedText(structure, 64) +
                         "\" is not \"repeated-complex\", \"repeated-real\" or \"full-complex\"");
}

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

StatusOr<jobs::JobRequest> ToJobRequest(const wire::JobRequestValue& w) {
  jobs::JobRequest r;
  AEROMU_ASSIGN_OR_RETURN(r.kind, ToJobKind(w.kind));
  r.model_toml = w.model_document;
  r.model_source = "model_document";
  r.model_hash = w.model_hash;
  AEROMU_ASSIGN_OR_RETURN(r.theory, ToJobTheory(w.theory));
  r.speeds_m_s = w.speeds_m_s;
  r.frequencies_hz = w.frequencies_hz;
  r.sensors = w.sensors;
  if (!std::isfinite(w.uncertainty.alpha) || w.uncertainty.alpha < 0.0)
    return InvalidArgument("JobRequest.uncertainty.alpha = " + std::to_string(w.uncertainty.alpha) +
                           ": must be finite and >= 0 (0 = not given)");
  if (w.uncertainty.alpha > 0.0) r.alpha = w.uncertainty.alpha;
  r.uncertain_coefficients = w.uncertainty.coefficients;
  AEROMU_ASSIGN_OR_RETURN(r.uncertainty_structure, ToJobStructure(w.uncertainty.structure));
  r.measured.reserve(w.measured.size());
  for (const wire::MeasuredPointValue& m : w.measured)
    r.measured.push_back(jobs::MeasuredPoint{m.speed_m_s, m.frequency_hz, m.sensor, m.re, m.im});
  return r;
}

StatusOr<wire::JobRequestValue> ToWireRequest(const jobs::JobRequest& r,
                                              const wire::RequestHeaderValue& header,
                                              const wire::ChunkInfoValue& chunk) {
  wire::JobRequestValue w;
  w.header = header;
  w.kind = ToWireKind(r.kind);
  w.model_document = r.model_toml;
  w.model_hash = r.model_hash;
  w.speeds_m_s = r.speeds_m_s;
  w.frequencies_hz = r.frequencies_hz;
  w.sensors = r.sensors;
  AEROMU_ASSIGN_OR_RETURN(w.theory, ToWireTheory(r.theory));
  w.uncertainty.coefficients = r.uncertain_coefficients;
  AEROMU_ASSIGN_OR_RETURN(w.uncertainty.structure, ToWireStructure(r.uncertainty_structure));
  if (!std::isfinite(r.alpha) || r.alpha < 0.0)
    return InvalidArgument("JobRequest.alpha = " + std::to_string(r.alpha) + ": must be finite and >= 0");
  w.uncertainty.alpha = r.alpha;
  w.measured.reserve(r.measured.size());
  for (const jobs::MeasuredPoint& m : r.measured)
    w.measured.push_back(wire::MeasuredPointValue{m.speed_m_s, m.frequency_hz, m.sensor, m.re, m.im});
  w.chunk = chunk;
  return w;
}

wire::JobResultValue ToWireResult(const jobs::JobResult& result, const wire::RequestHeaderValue& header,
                                  const wire::ChunkInfoValue& chunk, const std::string& server_id) {
  wire::JobResultValue w;
  w.header = header;
  w.server_id = BoundedText(server_id, wire::kMaxIdLength);
  w.chunk = chunk;
  w.status = result.status.code();
  w.message = BoundedText(result.status.message(), wire::kMaxMessageLength);
  if (result.status.ok()) {
    if (result.json.size() > wire::kMaxResultJsonBytes) {
      w.status = StatusCode::kOutOfRange;
      w.message = "result_json: " + std::to_string(result.json.size()) + " bytes exceeds the limit of " +
                  std::to_string(wire::kMaxResultJsonBytes) + "; split the sweep into smaller jobs";
    } else {
      w.result_json = result.json;
    }
  }
  return w;
}

jobs::JobResult ToJobResult(const wire::JobResultValue& w) {
  jobs::JobResult r;
  r.status = w.ToStatus();
  if (w.status == StatusCode::kOk) r.json = w.result_json;
  return r;
}

}  // namespace aeromu::service
