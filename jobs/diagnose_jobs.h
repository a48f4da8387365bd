// The diagnose job kind: the sim-to-real gap diagnosis (core/diagnosis/diagnose.h)
// as a job whose points are the single candidates. Preparing it sets the
// diagnosis up (data set, forward model, WHERE) and fits `none`; a range of
// points fits those candidates; the merged fits are concluded once (pair
// fits, ranking, written model, before/after) on the executor, or by a client
// that spread the candidates over servers (PrepareConclusion: it sets up its own
// diagnosis while they fit). Every chunk's
// preparation is the same deterministic computation, so every split gives the
// bits of diagnosis::Diagnose. Documents: jobs/diagnose_document.h.
#pragma once

#include <nlohmann/json.hpp>

#include "core/common/status.h"
#include "core/diagnosis/diagnose.h"
#include "jobs/job.h"

namespace aeromu::jobs {

/// The diagnosis options of a diagnose request (after CheckRequest):
/// everything but the threads, which are the runner's.
StatusOr<diagnosis::DiagnosisOptions> DiagnosisOptionsFor(const JobRequest& request);

/// The DiagnosisResult of a diagnose result document, its data set rebuilt
/// from the request's own measured points (for --write-model and --report).
StatusOr<diagnosis::DiagnosisResult> DiagnosisResultOf(const JobRequest& request, const nlohmann::json& doc);

/// The document as `aeromu diagnose --json` prints it: without the detail.
nlohmann::json PrintedDiagnosis(nlohmann::json doc);

}  // namespace aeromu::jobs
