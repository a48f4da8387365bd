#include "jobs/diagnose_jobs.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/format.h"
#include "core/io/model_file.h"
#include "jobs/chunking.h"
#include "jobs/diagnose_document.h"
#include "jobs/job_common.h"
#include "jobs/job_kinds.h"

namespace aeromu::jobs {

using nlohmann::json;

namespace {

// The CLI's --aero-correction words.
StatusOr<diagnosis::AeroCorrectionForm> ParseAeroCorrection(const std::string& s) {
  if (s == "none") return diagnosis::AeroCorrectionForm::kNone;
  if (s == "common") return diagnosis::AeroCorrectionForm::kCommon;
  if (s == "per-mode") return diagnosis::AeroCorrectionForm::kPerMode;
  if (s == "per-term") return diagnosis::AeroCorrectionForm::kPerTerm;
  return InvalidArgument("diagnosis.aero_correction = \"" + s + "\": must be none, common, per-mode or per-term");
}

std::string EffectList() {
  std::string out;
  for (diagnosis::Effect e : diagnosis::AllEffects()) out += (out.empty() ? "" : ", ") + std::string(diagnosis::EffectName(e));
  return out;
}

// The candidate names of the request, every effect when it lists none.
std::vector<std::string> CandidateNames(const JobRequest& r) {
  if (!r.diagnosis.candidates.empty()) return r.diagnosis.candidates;
  std::vector<std::string> out;
  for (diagnosis::Effect e : diagnosis::AllEffects()) out.push_back(diagnosis::EffectName(e));
  return out;
}

Status CheckDiagnose(const JobRequest& r) {
  const DiagnosisSpec& s = r.diagnosis;
  if (r.measured.empty()) return InvalidArgument("diagnose: measured: no data points");
  if (!r.frequencies_hz.empty())
    return InvalidArgument("diagnose: frequencies_hz: not used (the data's lines are diagnosed); send none");
  if (!r.sensors.empty())
    return InvalidArgument("diagnose: sensors: not used (every sensor of the data is diagnosed); send none");
  if (!r.speeds_m_s.empty()) AEROMU_RETURN_IF_ERROR(CheckSpeeds(r.speeds_m_s, "speeds_m_s (flutter)", kMaxSpeeds));
  if (s.averages < 1 || s.averages > kMaxAverages)
    return InvalidArgument("diagnosis.averages = " + std::to_string(s.averages) + ": must be 1.." +
                           std::to_string(kMaxAverages));
  if (s.holdout_speeds_m_s.size() > kMaxSpeeds)
    return InvalidArgument("diagnosis.holdout_speeds_m_s: " + std::to_string(s.holdout_speeds_m_s.size()) +
                           " speeds exceed the limit of " + std::to_string(kMaxSpeeds));
  for (std::size_t i = 0; i < s.holdout_speeds_m_s.size(); ++i) {
    const double u = s.holdout_speeds_m_s[i];
    if (!std::isfinite(u) || u <= 0.0 || u > kMaxSpeedMs)
      return InvalidValue("diagnosis.holdout_speeds_m_s[" + std::to_string(i) + "]", u,
                          "must be a speed in (0, " + FormatNumber(kMaxSpeedMs) + "] m/s");
  }
  for (std::size_t i = 0; i < s.candidates.size(); ++i) {
    const std::string field = "diagnosis.candidates[" + std::to_string(i) + "] = \"" + s.candidates[i] + "\"";
    if (!diagnosis::ParseEffect(s.candidates[i]).ok())
      return InvalidArgument(field + ": not a candidate effect (" + EffectList() + ")");
    if (std::find(s.candidates.begin(), s.candidates.begin() + static_cast<std::ptrdiff_t>(i), s.candidates[i]) !=
        s.candidates.begin() + static_cast<std::ptrdiff_t>(i))
      return InvalidArgument(field + ": listed twice");
  }
  AEROMU_RETURN_IF_ERROR(ParseAeroCorrection(s.aero_correction).status());
  if (s.aero_correction_degree < 0 || s.aero_correction_degree > 3)
    return InvalidArgument("diagnosis.aero_correction_degree = " + std::to_string(s.aero_correction_degree) +
                           ": must be 0..3");
  if (s.measured_flutter_speed_m_s) {
    const double u = *s.measured_flutter_speed_m_s, f = s.measured_flutter_frequency_hz;
    if (!std::isfinite(u) || u <= 0.0) return InvalidValue("diagnosis.measured_flutter_speed_m_s", u, "must be > 0");
    if (!std::isfinite(f) || f <= 0.0) return InvalidValue("diagnosis.measured_flutter_frequency_hz", f, "must be > 0");
    if (s.measured_flutter_kind.size() > 64)
      return InvalidArgument("diagnosis.measured_flutter_kind: " + std::to_string(s.measured_flutter_kind.size()) +
                             " bytes exceed the limit of 64");
  }
  if (!(std::isfinite(s.flutter_speed_sigma) && s.flutter_speed_sigma >= 0.0 && s.flutter_speed_sigma <= 1.0))
    return InvalidValue("diagnosis.flutter_speed_sigma", s.flutter_speed_sigma, "must be in [0, 1] (0: not evidence)");
  if (s.alpha_points < 0 || s.alpha_points > kMaxAlphaPoints)
    return InvalidArgument("diagnosis.alpha_points = " + std::to_string(s.alpha_points) + ": must be 0.." +
                           std::to_string(kMaxAlphaPoints));
  return Status::Ok();
}

// The setup and `none`, as every chunk computes them.
StatusOr<diagnosis::DiagnosisSetup> SetUp(const JobRequest& r, const diagnosis::DiagnosisOptions& o) {
  AEROMU_ASSIGN_OR_RETURN(const Prepared p, PrepareModel(r));
  return diagnosis::SetUpDiagnosis(p.model, r.measured, o, r.diagnosis.data_source);
}

// Fits from documents (a server's, maybe another build's) are what the
// conclusion indexes blindly: `none` first, then single candidates of the
// request in its order (ConcludeFits sorts them), each once, values and intervals per the
// effect's parameters, a prediction at every data point.
Status CheckFits(const diagnosis::DiagnosisSetup& setup, const diagnosis::DiagnosisOptions& o,
                 const std::vector<diagnosis::FitResult>& fits) {
  const std::size_t n = setup.data->points.size();
  std::size_t next = 0;  // candidates before it are taken
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const diagnosis::FitResult& f = fits[i];
    const std::string which = i == 0 ? std::string("diagnose: none") : "diagnose: fits[" + std::to_string(i - 1) + "]";
    if (f.prediction.size() != n)
      return InvalidArgument(which + ": " + std::to_string(f.prediction.size()) + " predictions for " +
                             std::to_string(n) + " data points");
    if (i == 0) {
      if (!f.hypothesis.effects.empty() || !f.values.empty()) return InvalidArgument(which + ": not the `none` fit");
      continue;
    }
    if (f.hypothesis.effects.size() != 1) return InvalidArgument(which + ": not a single-candidate fit");
    const diagnosis::Effect e = f.hypothesis.effects[0];
    const auto at = std::find(o.candidates.begin() + static_cast<std::ptrdiff_t>(next), o.candidates.end(), e);
    if (at == o.candidates.end())
      return InvalidArgument(which + " = " + diagnosis::EffectName(e) +
                             (std::find(o.candidates.begin(), o.candidates.end(), e) == o.candidates.end()
                                  ? ": not a candidate of the request"
                                  : ": fitted twice"));
    next = static_cast<std::size_t>(at - o.candidates.begin()) + 1;
    const std::size_t params = diagnosis::SpecFor(e, setup.model).params.size();
    if (f.values.size() != 1 || f.values[0].size() != params ||
        !(f.intervals.empty() || (f.intervals.size() == 1 && f.intervals[0].size() == params)))
      return InvalidArgument(which + " = " + diagnosis::EffectName(e) + ": not " + std::to_string(params) +
                             " values (and intervals)");
  }
  return Status::Ok();
}

// The merged fits document of `setup` concluded into the result document
// (the chunks' provenance, e.g. the version, kept).
Status ConcludeFits(const diagnosis::DiagnosisSetup& setup, diagnosis::DiagnosisOptions o, json& doc) {
  if (!doc.contains("none") || !doc.contains("fits") || !doc["fits"].is_array())
    return InvalidArgument("diagnose: the merged document has no \"none\" and \"fits\"");
  std::vector<diagnosis::FitResult> fits;
  AEROMU_ASSIGN_OR_RETURN(diagnosis::FitResult none, ReadFit(doc["none"]));
  fits.push_back(std::move(none));
  for (const json& f : doc["fits"]) {
    AEROMU_ASSIGN_OR_RETURN(diagnosis::FitResult fit, ReadFit(f));
    fits.push_back(std::move(fit));
  }
  // The chunks' fits in candidate order, as the whole job has them (cost-balanced chunks
  // are not contiguous); not a candidate: last, for CheckFits to name.
  auto index = [&](diagnosis::Effect e) {
    return std::find(o.candidates.begin(), o.candidates.end(), e) - o.candidates.begin();
  };
  auto rank = [&](const diagnosis::FitResult& f) {
    return f.hypothesis.effects.size() == 1 ? index(f.hypothesis.effects[0])
                                            : static_cast<std::ptrdiff_t>(o.candidates.size());
  };
  std::stable_sort(fits.begin() + 1, fits.end(),
                   [&](const diagnosis::FitResult& a, const diagnosis::FitResult& b) { return rank(a) < rank(b); });
  AEROMU_RETURN_IF_ERROR(CheckFits(setup, o, fits));
  AEROMU_ASSIGN_OR_RETURN(std::vector<diagnosis::FailedFit> failed, ReadFailedFits(doc, "failed"));
  for (std::size_t i = 0; i < failed.size(); ++i) {
    const StatusOr<diagnosis::Effect> e = diagnosis::ParseEffect(failed[i].hypothesis);
    const std::string which = "diagnose: failed[" + std::to_string(i) + "].effects = \"" + failed[i].hypothesis + "\"";
    if (!e.ok() || index(*e) == static_cast<std::ptrdiff_t>(o.candidates.size()))
      return InvalidArgument(which + ": not a candidate of the request");
    for (std::size_t k = 1; k < fits.size(); ++k)
      if (fits[k].hypothesis.effects[0] == *e) return InvalidArgument(which + ": also fitted");
    for (std::size_t k = 0; k < i; ++k)
      if (failed[k].hypothesis == failed[i].hypothesis) return InvalidArgument(which + ": listed twice");
  }
  std::stable_sort(failed.begin(), failed.end(), [&](const diagnosis::FailedFit& a, const diagnosis::FailedFit& b) {
    return index(*diagnosis::ParseEffect(a.hypothesis)) < index(*diagnosis::ParseEffect(b.hypothesis));
  });
  // The pair fit(s) and the four before/after figures on this job's helpers.
  o.parallel_for = TableParallelFor();
  AEROMU_ASSIGN_OR_RETURN(const diagnosis::DiagnosisResult r,
                          diagnosis::ConcludeDiagnosis(setup, std::move(fits), o, std::move(failed)));
  json out = DiagnosisDocument(r);
  if (doc.contains("provenance")) out["provenance"] = std::move(doc["provenance"]);
  doc = std::move(out);
  return Status::Ok();
}

class DiagnoseJob final : public PreparedJob {
 public:
  DiagnoseJob(diagnosis::DiagnosisSetup setup, diagnosis::FitResult none, diagnosis::DiagnosisOptions o,
              bool fits_only)
      : setup_(std::move(setup)), none_(FitJson(none)), none_fit_(std::move(none)), o_(std::move(o)),
        fits_only_(fits_only), order_(diagnosis::CostliestFirst(o_.candidates)) {}

  std::size_t points() const override { return o_.candidates.size(); }
  std::vector<double> PointCosts() const override {
    std::vector<double> cost;
    for (std::size_t i : order_) cost.push_back(diagnosis::RelativeFitCost(o_.candidates[i]));
    return cost;
  }
  // Re and im of every data point, at least "0," each, per FRF in the document.
  std::size_t MinResultBytes() const override {
    const std::size_t frfs = fits_only_ ? points() + 1 : 4;
    return frfs * setup_.data->points.size() * 4;
  }

  StatusOr<json> Run(std::size_t begin, std::size_t end, std::stop_token stop,
                     const PointProgress& on_point) const override {
    json fits = json::array();
    std::vector<diagnosis::FailedFit> failed;
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t c = order_[i];  // point i: the i-th costliest candidate
      if (stop.stop_requested()) return Cancelled("cancelled at candidate " + std::to_string(c));
      // One candidate per call: the executor's workers spread the candidates.
      diagnosis::SingleFits one = diagnosis::FitSingles(setup_, none_fit_, o_, c, c + 1);
      for (const diagnosis::FitResult& f : one.fits) fits.push_back(FitJson(f));
      failed.insert(failed.end(), one.failed.begin(), one.failed.end());
      if (on_point) on_point(i + 1 - begin);
    }
    return json{{"none", none_}, {"fits", std::move(fits)}, {"failed", FailedFitsJson(failed)}};
  }

  Status Conclude(json& merged, std::stop_token stop) const override {
    if (fits_only_) return Status::Ok();  // a chunk: its client concludes
    if (stop.stop_requested()) return Cancelled("cancelled before the conclusion");
    return ConcludeFits(setup_, o_, merged);
  }

 private:
  const diagnosis::DiagnosisSetup setup_;
  const json none_;
  const diagnosis::FitResult none_fit_;
  const diagnosis::DiagnosisOptions o_;  // parallel_for empty: a range runs on its worker
  const bool fits_only_;
  // Point -> candidate index, costliest first, so that the executor's cost ranges
  // (CostRanges) start the costliest fit first and alone: in request order the store's
  // fit, 3.6 s of the benchmark's 11 s, started last (docs/benchmarks.md). The
  // conclusion puts the fits back in order.
  const std::vector<std::size_t> order_;
};

StatusOr<std::unique_ptr<const PreparedJob>> PrepareDiagnose(const JobRequest& r, aero::AeroTableCache*) {
  AEROMU_RETURN_IF_ERROR(CheckDiagnose(r));
  AEROMU_ASSIGN_OR_RETURN(diagnosis::DiagnosisOptions o, DiagnosisOptionsFor(r));
  // A chunk fits candidates only: no WHERE, no nominal table (its client concludes).
  o.forward.nominal_table = !r.diagnosis.fits_only;
  AEROMU_ASSIGN_OR_RETURN(diagnosis::DiagnosisSetup setup, SetUp(r, o));
  AEROMU_ASSIGN_OR_RETURN(diagnosis::FitResult none, diagnosis::FitNone(setup, o));
  return std::unique_ptr<const PreparedJob>(
      new DiagnoseJob(std::move(setup), std::move(none), o, r.diagnosis.fits_only));
}

std::size_t DiagnosePoints(const JobRequest& r) { return CandidateNames(r).size(); }

// Chunks of the candidates of about equal fitting cost (diagnosis::RelativeFitCost: one
// end-plate fit costs about ten of the lightest); each fits `none` itself and
// returns its fits.
std::vector<JobRequest> SplitDiagnose(const JobRequest& r, int max_chunks) {
  const std::vector<std::string> names = CandidateNames(r);
  if (max_chunks <= 1 || names.size() < 2 || r.diagnosis.fits_only) return {r};
  std::vector<double> cost;
  for (const std::string& n : names) {
    const StatusOr<diagnosis::Effect> e = diagnosis::ParseEffect(n);
    cost.push_back(e.ok() ? diagnosis::RelativeFitCost(*e) : 1.0);  // a bad name is refused by its chunk
  }
  std::vector<JobRequest> out;
  for (const std::vector<std::size_t>& group : CostBalancedChunks(cost, static_cast<std::size_t>(max_chunks))) {
    out.push_back(r);
    out.back().diagnosis.candidates.clear();
    for (std::size_t i : group) out.back().diagnosis.candidates.push_back(names[i]);
    out.back().diagnosis.fits_only = true;
  }
  return out;
}

// The chunks' fits; every chunk must have fitted the same `none`. The conclusion puts
// them in candidate order.
Status MergeDiagnose(json& merged, json& part, std::size_t) {
  for (const json* d : {&merged, &part})
    if (!d->contains("none") || !d->contains("fits") || !(*d)["fits"].is_array())
      return InvalidArgument("diagnose: not a fits document (\"none\", \"fits\")");
  if (merged["none"] != part["none"])
    return Status(StatusCode::kFailedPrecondition,
                  "diagnose: the chunks fitted different `none` hypotheses (other data, model or settings)");
  // Failed fits in candidate order, as the fits (a chunk of an older build has none).
  if (part.contains("failed")) {
    if (!part["failed"].is_array()) return InvalidArgument("diagnose: \"failed\": not a list");
    if (!merged.contains("failed")) merged["failed"] = json::array();
    AEROMU_RETURN_IF_ERROR(AppendPoints(merged["failed"], part["failed"]));
  }
  return AppendPoints(merged["fits"], part["fits"]);
}

// A client's conclusion of the servers' fits: the setup (model, data, forward model)
// prepared from the request while they fit, then ConcludeFits.
class DiagnoseConclusion final : public Conclusion {
 public:
  DiagnoseConclusion() = default;  // a chunk's request: nothing to conclude
  DiagnoseConclusion(diagnosis::DiagnosisSetup setup, diagnosis::DiagnosisOptions o)
      : setup_(std::move(setup)), o_(std::move(o)) {}
  Status Conclude(json& merged, std::stop_token stop) const override {
    if (!setup_ || !merged.contains("fits")) return Status::Ok();  // a chunk, or concluded on a server
    if (stop.stop_requested()) return Cancelled("cancelled before the conclusion");
    return ConcludeFits(*setup_, o_, merged);
  }

 private:
  const std::optional<diagnosis::DiagnosisSetup> setup_;
  const diagnosis::DiagnosisOptions o_;
};

StatusOr<std::unique_ptr<const Conclusion>> PrepareDiagnoseConclusion(const JobRequest& r, std::stop_token stop) {
  if (r.diagnosis.fits_only) return std::unique_ptr<const Conclusion>(new DiagnoseConclusion());
  AEROMU_RETURN_IF_ERROR(CheckDiagnose(r));
  AEROMU_ASSIGN_OR_RETURN(diagnosis::DiagnosisOptions o, DiagnosisOptionsFor(r));
  if (stop.stop_requested()) return Cancelled("cancelled before the conclusion");
  AEROMU_ASSIGN_OR_RETURN(diagnosis::DiagnosisSetup setup, SetUp(r, o));
  return std::unique_ptr<const Conclusion>(new DiagnoseConclusion(std::move(setup), std::move(o)));
}

}  // namespace

StatusOr<diagnosis::DiagnosisOptions> DiagnosisOptionsFor(const JobRequest& r) {
  const DiagnosisSpec& s = r.diagnosis;
  diagnosis::DiagnosisOptions o;
  o.data.averages = s.averages;
  o.data.holdout_speeds_m_s = s.holdout_speeds_m_s;
  if (r.theory) o.forward.theory = r.theory;  // else the diagnosis's own default (the lattice)
  o.forward.table_parallel_for = TableParallelFor();  // fresh threads: it nests
  o.forward.hann_window = s.hann_window;
  AEROMU_ASSIGN_OR_RETURN(o.fit.aero_correction, ParseAeroCorrection(s.aero_correction));
  o.fit.aero_correction_degree = s.aero_correction_degree;
  o.fit.aero_correction_flap_loads = !s.aero_correction_motion_only;
  if (!s.candidates.empty()) {
    o.candidates.clear();
    for (const std::string& name : s.candidates) {
      AEROMU_ASSIGN_OR_RETURN(const diagnosis::Effect e, diagnosis::ParseEffect(name));
      o.candidates.push_back(e);
    }
  }
  if (s.measured_flutter_speed_m_s)
    o.measured_flutter = diagnosis::MeasuredFlutter{*s.measured_flutter_speed_m_s, s.measured_flutter_frequency_hz,
                                                    s.measured_flutter_kind};
  o.flutter_speed_sigma = s.flutter_speed_sigma;
  o.flutter_speeds_m_s = r.speeds_m_s;
  o.alpha_points = s.alpha_points;
  return o;
}

StatusOr<diagnosis::DiagnosisResult> DiagnosisResultOf(const JobRequest& r, const json& doc) {
  AEROMU_ASSIGN_OR_RETURN(const diagnosis::DiagnosisOptions o, DiagnosisOptionsFor(r));
  AEROMU_ASSIGN_OR_RETURN(const Prepared p, PrepareModel(r));
  std::vector<std::string> sensors;
  for (const auto& s : p.model.structure.sensors) sensors.push_back(s.name);
  AEROMU_ASSIGN_OR_RETURN(diagnosis::DataSet data,
                          diagnosis::BuildDataSet(r.measured, sensors, o.data, r.diagnosis.data_source));
  return ReadDiagnosisDocument(doc, std::move(data));
}

json PrintedDiagnosis(json doc) {
  if (doc.is_object()) doc.erase(kDiagnosisDetailKey);
  return doc;
}

namespace kinds {
extern const JobKindSpec kDiagnose{JobKind::kDiagnose, CheckDiagnose,    PrepareDiagnose, DiagnosePoints,
                                   SplitDiagnose,      MergeDiagnose,    PrepareDiagnoseConclusion,
                                   /*one_chunk_per_server=*/true};
}  // namespace kinds

}  // namespace aeromu::jobs
