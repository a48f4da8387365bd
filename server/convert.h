// Conversions between the wire value types (idl/wire/values.h) and the job
// layer's value types (server/jobs/job.h). The server uses them on every
// request and result; the client uses them to build requests and read results.
//
// Every wire field that has a job-layer counterpart is mapped, in both
// directions. A value the other side cannot represent fails with
// kInvalidArgument naming the field ("JobRequest.kind: ...").
//
// Field map (wire JobRequestValue <-> jobs::JobRequest):
//   kind                      <-> kind (one to one; a value outside the enum: kInvalidArgument)
//   model_document            <-> model_toml
//   model_hash                <-> model_hash
//   speeds_m_s, frequencies_hz, sensors, measured <-> same
//   theory THEORY_MODEL_DEFAULT / STRIP / LIFTING_LINE <-> nullopt / "strip" / "lifting-line"
//   uncertainty.coefficients  <-> uncertain_coefficients
//   uncertainty.structure DEFAULT / PER_COEFFICIENT / MODAL_PARTICIPATION
//                             <-> uncertainty_structure "" / "per-coefficient" / "modal-participation"
//                                 (REPEATED_COMPLEX / REPEATED_REAL / FULL_COMPLEX are reserved: kInvalidArgument)
//   uncertainty.alpha (0 = not given) <-> alpha (0 -> the job default 1.0)
//   uncertainty.realisation DEFAULT / MINIMAL / PAPER
//                             <-> lft_realisation "" / "minimal" / "paper"
//   envelope_min_speed_m_s, envelope_max_frequency_hz (0 = not given) <-> same
//                                 (both ways: not finite or < 0 -> kInvalidArgument)
//   model_source              <-> model_source (wire "" -> "model_document"; cut to
//                                 kMaxSourceLength bytes with BoundedText both ways)
//   header, chunk             :  not in jobs::JobRequest; passed separately
#pragma once

#include <string>

#include "core/common/status.h"
#include "idl/wire/values.h"
#include "server/jobs/job.h"

namespace aeromu::service {

/// Wire request -> job request. Fails with kInvalidArgument naming the field
/// for an enum value without a counterpart (a reserved structure included) or
/// a non-finite / negative alpha or envelope.
StatusOr<jobs::JobRequest> ToJobRequest(const wire::JobRequestValue& request);

/// Job request -> wire request with the given header and chunk info. Fails with
/// kInvalidArgument naming the field for an unknown theory, structure or
/// realisation name, or a non-finite / negative alpha or envelope.
/// Bounds (4 MiB model, 65536 points, ...) are checked by Writer::Write (ToC).
StatusOr<wire::JobRequestValue> ToWireRequest(const jobs::JobRequest& request,
                                              const wire::RequestHeaderValue& header,
                                              const wire::ChunkInfoValue& chunk = {});

/// Job result -> wire result, echoing `header` and `chunk` and naming `server_id`.
/// Never fails: the message is cut to kMaxMessageLength bytes (at a UTF-8
/// boundary, NULs replaced), and a JSON document beyond kMaxResultJsonBytes
/// becomes a kOutOfRange result that says so.
wire::JobResultValue ToWireResult(const jobs::JobResult& result,
                                  const wire::RequestHeaderValue& header,
                                  const wire::ChunkInfoValue& chunk,
                                  const std::string& server_id);

/// Wire result -> job result (status, message and JSON). Header, chunk and
/// server id stay in the wire value.
jobs::JobResult ToJobResult(const wire::JobResultValue& result);

// Enum helpers (exposed for the CLI/client and for tests).
StatusOr<jobs::JobKind> ToJobKind(wire::JobKind kind);
wire::JobKind ToWireKind(jobs::JobKind kind);
StatusOr<std::optional<std::string>> ToJobTheory(wire::Theory theory);
StatusOr<wire::Theory> ToWireTheory(const std::optional<std::string>& theory);
StatusOr<std::string> ToJobStructure(wire::UncertaintyStructure structure);
StatusOr<wire::UncertaintyStructure> ToWireStructure(const std::string& structure);
StatusOr<std::string> ToJobRealisation(wire::LftRealisation realisation);
StatusOr<wire::LftRealisation> ToWireRealisation(const std::string& realisation);

/// `text` cut to at most `max_bytes` bytes at a UTF-8 boundary, NULs replaced by '?'.
std::string BoundedText(const std::string& text, size_t max_bytes);

}  // namespace aeromu::service
