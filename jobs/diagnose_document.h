// The documents of the diagnose job kind (jobs/diagnose_jobs.cc).
//
//  * A fits document, what a range of the candidates gives before the merge:
//    {"none": FIT, "fits": [FIT, ...], "failed": FAILED}, every fitted hypothesis with its values,
//    nuisance, chi^2 and prediction at every data point, so that the merged
//    fits conclude (diagnosis::ConcludeDiagnosis) to the bits of the whole
//    diagnosis wherever they ran.
//  * The result document: the contract JSON of `aeromu diagnose --json`
//    (DiagnosisJson, docs/diagnosis.md) plus "detail", the rest of the
//    DiagnosisResult (the written model, the FRFs before and after, the order
//    of the parameters, ...), from which a client writes --write-model and
//    --report. The CLI prints the document without "detail".
//
// Numbers travel exactly: JSON numbers print the shortest text that parses
// back to the same double; NaN and +-inf travel as the strings "nan", "inf",
// "-inf" (DiagnosisJson's own fields keep the contract's null).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/common/status.h"
#include "core/diagnosis/diagnose.h"

namespace aeromu::jobs {

/// The key of the result document's detail (not part of the printed JSON).
inline constexpr const char* kDiagnosisDetailKey = "detail";

/// The contract JSON of a diagnosis (docs/diagnosis.md).
nlohmann::json DiagnosisJson(const diagnosis::DiagnosisResult& r);

/// DiagnosisJson plus "detail": the result document of the diagnose kind.
nlohmann::json DiagnosisDocument(const diagnosis::DiagnosisResult& r);

/// The DiagnosisResult of a result document; `data` is the data set it was
/// computed from (the client's own rows, diagnosis::BuildDataSet), which the
/// document does not repeat. kInvalidArgument naming the field if malformed.
StatusOr<diagnosis::DiagnosisResult> ReadDiagnosisDocument(const nlohmann::json& doc, diagnosis::DataSet data);

/// The hypotheses whose fit failed: [{"effects": "a" or "a+b", "error": "..."}];
/// ReadFailedFits reads doc[key], none when absent.
nlohmann::json FailedFitsJson(const std::vector<diagnosis::FailedFit>& failed);
StatusOr<std::vector<diagnosis::FailedFit>> ReadFailedFits(const nlohmann::json& doc, const char* key);

/// One fitted hypothesis, without loss.
nlohmann::json FitJson(const diagnosis::FitResult& f);
StatusOr<diagnosis::FitResult> ReadFit(const nlohmann::json& j);

}  // namespace aeromu::jobs
