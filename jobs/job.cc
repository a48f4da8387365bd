#include "jobs/job.h"

#include <charconv>
#include <cmath>

#include "core/common/format.h"

namespace aeromu::jobs {
namespace {

// A 1-based number of at least 1, the whole of `text`.
bool PositiveInt(std::string_view text, int* out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && end == text.data() + text.size() && *out >= 1;
}

Status BadItem(std::string_view item, const char* why) {
  return InvalidArgument("--uncertain \"" + std::string(item) + "\": " + why);
}

}  // namespace

const char* JobKindName(JobKind kind) {
  switch (kind) {
    case JobKind::kModes: return "modes";
    case JobKind::kFrf: return "frf";
    case JobKind::kFlutter: return "flutter";
    case JobKind::kMuval: return "muval";
    case JobKind::kMurs: return "murs";
    case JobKind::kRobust: return "robust";
    case JobKind::kMu: return "mu";
    case JobKind::kDiagnose: return "diagnose";
  }
  return "unknown";
}

Status ParseCoefficients(std::string_view text, UncertaintySpec* spec) {
  spec->coefficients.clear();
  if (text.empty() || text == "paper") {
    spec->set = CoefficientSet::kPaper;
    return Status::Ok();
  }
  if (text == "all") {
    spec->set = CoefficientSet::kAll;
    return Status::Ok();
  }
  std::vector<CoefficientRange> ranges;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
    const std::size_t colon = item.find(':');
    if (colon == std::string_view::npos) return BadItem(item, "expected MODE:TERMS, e.g. 1:1-3 or flap:1-3");
    const std::string_view mode = item.substr(0, colon), terms = item.substr(colon + 1);
    CoefficientRange r;
    if (mode == "flap") r.mode = CoefficientRange::kFlap;
    else if (!PositiveInt(mode, &r.mode)) return BadItem(item, "mode must be a mode number (1, 2, ...) or flap");
    if (terms == "*") {
      r.first_term = 1;
      r.last_term = CoefficientRange::kLastTerm;
    } else {
      const std::size_t dash = terms.find('-');
      const bool ok = PositiveInt(terms.substr(0, dash), &r.first_term) &&
                      (dash == std::string_view::npos ? (r.last_term = r.first_term, true)
                                                      : PositiveInt(terms.substr(dash + 1), &r.last_term));
      if (!ok || r.last_term < r.first_term) return BadItem(item, "terms must be N, N-M (1-based, N <= M) or *");
    }
    ranges.push_back(r);
  }
  spec->set = CoefficientSet::kListed;
  spec->coefficients = std::move(ranges);
  return Status::Ok();
}

const char* StructureName(robust::UncertaintyStructure structure) {
  switch (structure) {
    case robust::UncertaintyStructure::kPerCoefficient: return "per-coefficient";
    case robust::UncertaintyStructure::kModalParticipation: return "modal-participation";
  }
  return "unknown";
}

StatusOr<robust::UncertaintyStructure> ParseStructure(std::string_view name) {
  for (auto s : {robust::UncertaintyStructure::kPerCoefficient, robust::UncertaintyStructure::kModalParticipation})
    if (name == StructureName(s)) return s;
  return InvalidArgument("--structure \"" + std::string(name) + "\": must be per-coefficient or modal-participation");
}

const char* RealisationName(robust::LftRealisation realisation) {
  switch (realisation) {
    case robust::LftRealisation::kMinimal: return "minimal";
    case robust::LftRealisation::kPaper: return "paper";
  }
  return "unknown";
}

StatusOr<robust::LftRealisation> ParseRealisation(std::string_view name) {
  for (auto r : {robust::LftRealisation::kMinimal, robust::LftRealisation::kPaper})
    if (name == RealisationName(r)) return r;
  return InvalidArgument("--realisation \"" + std::string(name) + "\": must be minimal or paper");
}

const char* NoiseModelName(robust::NoiseModel model) {
  switch (model) {
    case robust::NoiseModel::kNone: return "none";
    case robust::NoiseModel::kCoherence: return "coherence";
  }
  return "unknown";
}

StatusOr<robust::NoiseModel> ParseNoiseModel(std::string_view name) {
  for (auto m : {robust::NoiseModel::kNone, robust::NoiseModel::kCoherence})
    if (name == NoiseModelName(m)) return m;
  return InvalidArgument("--noise \"" + std::string(name) + "\": must be none or coherence");
}

const char* WeightGroupingName(robust::WeightGrouping grouping) {
  switch (grouping) {
    case robust::WeightGrouping::kCoefficient: return "coefficient";
    case robust::WeightGrouping::kMode: return "mode";
  }
  return "unknown";
}

StatusOr<robust::WeightGrouping> ParseWeightGrouping(std::string_view name) {
  for (auto g : {robust::WeightGrouping::kCoefficient, robust::WeightGrouping::kMode})
    if (name == WeightGroupingName(g)) return g;
  return InvalidArgument("--weight-groups \"" + std::string(name) + "\": must be coefficient or mode");
}

Status CheckValidation(const ValidationSpec& v) {
  const bool noisy = v.noise == robust::NoiseModel::kCoherence;
  if (v.noise != robust::NoiseModel::kNone && !noisy)
    return InvalidArgument("validation.noise: unknown value " + std::to_string(static_cast<int>(v.noise)));
  if (noisy && !(v.averages >= 1 && v.averages <= kMaxAverages))
    return InvalidArgument("validation.averages (--averages) = " + std::to_string(v.averages) + ": must be 1.." +
                           std::to_string(kMaxAverages) + " with the coherence noise model");
  if (!noisy && v.averages != 0)
    return InvalidArgument("validation.averages (--averages) = " + std::to_string(v.averages) +
                           ": only with the coherence noise model (--noise coherence)");
  if (!(v.confidence > 0.0 && v.confidence < 1.0))
    return InvalidValue("validation.confidence (--confidence)", v.confidence, "must be in (0, 1)");
  if (!(std::isfinite(v.band_min_hz) && v.band_min_hz >= 0.0))
    return InvalidValue("validation.band_min_hz (--band)", v.band_min_hz, "must be finite and >= 0");
  if (!(std::isfinite(v.band_max_hz) && v.band_max_hz >= 0.0))
    return InvalidValue("validation.band_max_hz (--band)", v.band_max_hz, "must be finite and >= 0");
  if (v.band_max_hz > 0.0 && v.band_max_hz < v.band_min_hz)
    return InvalidValue("validation.band_max_hz (--band)", v.band_max_hz,
                        "must be >= band_min_hz = " + FormatNumber(v.band_min_hz));
  if (v.band_max_hz == 0.0 && v.band_min_hz > 0.0)
    return InvalidValue("validation.band_min_hz (--band)", v.band_min_hz, "needs band_max_hz > 0");
  if (v.alpha_intervals < 0 || v.alpha_intervals > kMaxAlphaIntervals)
    return InvalidArgument("validation.alpha_intervals (--alpha-intervals) = " + std::to_string(v.alpha_intervals) +
                           ": must be 0.." + std::to_string(kMaxAlphaIntervals));
  if (v.estimate_weights && !noisy)
    return InvalidArgument("validation.estimate_weights (--estimate-weights): needs the coherence noise model "
                           "(--noise coherence --averages N), the weights are fitted against each point's sigma");
  if (v.weight_grouping != robust::WeightGrouping::kCoefficient && v.weight_grouping != robust::WeightGrouping::kMode)
    return InvalidArgument("validation.weight_grouping: unknown value " +
                           std::to_string(static_cast<int>(v.weight_grouping)));
  return Status::Ok();
}

Status CheckAlphaTable(const UncertaintySpec& u) {
  const auto& t = u.alpha_table;
  if (t.size() > kMaxAlphaNodes)
    return InvalidArgument("uncertainty.alpha_table: " + std::to_string(t.size()) + " nodes, more than " +
                           std::to_string(kMaxAlphaNodes));
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string at = "uncertainty.alpha_table[" + std::to_string(i) + "]";
    if (!(std::isfinite(t[i].first) && t[i].first >= 0.0)) return InvalidValue(at + ".k", t[i].first, "must be finite and >= 0");
    if (i > 0 && !(t[i].first > t[i - 1].first))
      return InvalidValue(at + ".k", t[i].first, "must be above the previous node's k = " + FormatNumber(t[i - 1].first));
    if (!(std::isfinite(t[i].second) && t[i].second > 0.0))
      return InvalidValue(at + ".alpha", t[i].second, "must be finite and > 0");
  }
  return Status::Ok();
}

}  // namespace aeromu::jobs
