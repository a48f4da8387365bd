#include "tools/tunnel/cases/case_generator.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "tools/tunnel/chain/random.h"

namespace aeromu::tunnel {

using cd = std::complex<double>;

Status TunnelSettings::Validate() const {
  if (speeds_m_s.empty()) return InvalidArgument("tunnel: no speeds");
  for (double u : speeds_m_s)
    if (!(u >= truth.min_speed_m_s)) {
      std::ostringstream os;
      os << "tunnel speed " << u << " m/s: must be >= the truth's table speed " << truth.min_speed_m_s;
      return InvalidArgument(os.str());
    }
  if (!(band_lo_hz > 0.0 && band_hi_hz > band_lo_hz && band_hi_hz < 0.5 * chain.camera.frame_rate_hz))
    return InvalidArgument("tunnel: band must satisfy 0 < lo < hi < frame_rate / 2");
  if (band_hi_hz > truth.max_frequency_hz) return InvalidArgument("tunnel: band beyond the truth's table");
  AEROMU_RETURN_IF_ERROR(chain.Validate());
  return truth.Validate();
}

TunnelSettings KthLabSettings() {
  TunnelSettings s;
  ChainOptions& c = s.chain;
  c.camera.frame_rate_hz = 100.0;
  c.camera.exposure_s = 0.002;
  c.camera.noise_std_m = 30e-6;
  c.camera.quantum_m = 10e-6;
  c.excitation.kind = ExcitationKind::kRandom;
  c.excitation.f_lo_hz = 0.5;
  c.excitation.f_hi_hz = 15.0;
  c.excitation.rms_rad = 0.02;
  c.turbulence.intensity = 0.004;
  c.turbulence.length_scale_m = 0.3;
  c.welch.segment = 2048;
  c.welch.averages = 29;
  c.welch.overlap = 0.5;
  c.response_cap_hz = s.truth.max_frequency_hz;
  s.draw.command_rms_rad = c.excitation.rms_rad;
  s.draw.record_s = c.welch.RecordLength() / c.camera.frame_rate_hz;
  s.draw.truth_elements = s.truth.elements;
  return s;
}

namespace {

bool HasWingEffect(const WingEffects& w) {
  return w.root || !w.added_masses.empty() || w.end_plate || w.damping || w.flap_loss || w.wall || w.store;
}

// Linear part of the chain around the wing: servo (second order, delay, PWM hold)
// before it, camera timing and exposure after it.
cd ChainLinearPart(const ActuatorSimOptions& a, const CameraOptions& c, double f) {
  const double w = 2.0 * std::numbers::pi * f;
  cd A = std::polar(1.0, -w * a.delay_s);
  if (a.natural_frequency_hz > 0.0) {
    const double wn = 2.0 * std::numbers::pi * a.natural_frequency_hz;
    A *= wn * wn / cd(wn * wn - w * w, 2.0 * a.damping_ratio * wn * w);
  }
  if (a.frame_period_s > 0.0) {
    const double x = 0.5 * w * a.frame_period_s;
    A *= std::polar(x == 0.0 ? 1.0 : std::sin(x) / x, -x);
  }
  const double x = 0.5 * w * c.exposure_s;
  return A * std::polar(x == 0.0 ? 1.0 : std::sin(x) / x, -w * (c.latency_s + c.exposure_offset_s));
}

}  // namespace

StatusOr<CaseResult> GenerateCase(const aeroelastic::WingModel& nominal, const CaseSpec& spec,
                                  const TunnelSettings& s) {
  AEROMU_RETURN_IF_ERROR(s.Validate());
  AEROMU_ASSIGN_OR_RETURN(const TruthSystem truth, BuildTruthSystem(nominal, spec.wing, s.truth));
  CaseResult out;
  out.truth_description = truth.aero_description;
  AEROMU_ASSIGN_OR_RETURN(out.flutter, SolvePkFlutter(TruthPkProblem(truth), s.pk));
  std::optional<TruthSystem> base;
  if (HasWingEffect(spec.wing)) {
    AEROMU_ASSIGN_OR_RETURN(TruthSystem b, TruthWithoutEffects(truth, nominal, s.truth));
    AEROMU_ASSIGN_OR_RETURN(out.flutter_baseline, SolvePkFlutter(TruthPkProblem(b), s.pk));
    base = std::move(b);
  } else {
    out.flutter_baseline = out.flutter;
  }
  ChainOptions chain = s.chain;
  chain.actuator = spec.actuator;
  const bool timing = std::find(spec.effects.begin(), spec.effects.end(), "sensor_delay") != spec.effects.end();
  if (timing) {
    chain.camera.latency_s = spec.timing.latency_s;
    chain.camera.drift_ppm = spec.timing.drift_ppm;
    chain.camera.exposure_s = spec.timing.exposure_s;
    chain.camera.exposure_offset_s = spec.timing.exposure_offset_s;
  }
  chain.sensor_calibration = spec.sensor_calibration;
  const int S = truth.sensors();
  if (chain.sensor_calibration.size() != 0 &&
      (chain.sensor_calibration.rows() != S || chain.sensor_calibration.cols() != S))
    return InvalidArgument("case " + spec.id + ": sensor_calibration is not sensors x sensors");
  std::vector<double> coh;
  double d2 = 0.0;
  int nd = 0;
  for (size_t iu = 0; iu < s.speeds_m_s.size(); ++iu) {
    const double u = s.speeds_m_s[iu];
    PlantFunction plant = [&truth, u](double f) -> StatusOr<PlantResponse> {
      AEROMU_ASSIGN_OR_RETURN(const TruthResponse r, EvaluateTruthResponse(truth, f, u));
      return PlantResponse{r.flap, r.gust};
    };
    AEROMU_ASSIGN_OR_RETURN(const ChainResult run, RunChain(plant, S, u, chain, MixSeed(spec.seed, 1000 + iu)));
    if (iu == 0) out.delta_rms_rad = run.delta_rms_rad;
    const WelchResult& w = run.welch;
    for (size_t k = 0; k < w.frequency_hz.size(); ++k) {
      const double f = w.frequency_hz[k];
      if (f < s.band_lo_hz - 1e-9 || f > s.band_hi_hz + 1e-9) continue;
      AEROMU_ASSIGN_OR_RETURN(TruthResponse with, EvaluateTruthResponse(truth, f, u));
      Eigen::VectorXcd without = with.flap;
      if (chain.sensor_calibration.size() != 0) with.flap = chain.sensor_calibration * with.flap;
      if (base) {
        AEROMU_ASSIGN_OR_RETURN(const TruthResponse b, EvaluateTruthResponse(*base, f, u));
        without = b.flap;
      }
      const cd lin = ChainLinearPart(chain.actuator, chain.camera, f);
      const cd lin0 = ChainLinearPart(ActuatorSimOptions{}, s.chain.camera, f);
      for (int j = 0; j < S; ++j) {
        FrfRow row{u, f, truth.modal.sensor_names[j], w.H(j, k), w.coherence(j, k)};
        out.rows.push_back(row);
        coh.push_back(row.coherence);
        const double g2 = std::clamp(row.coherence, 1e-6, 1.0 - 1e-12);
        const double var = std::norm(row.h) * (1.0 - g2) / (g2 * w.averages);
        d2 += std::norm(lin * with.flap(j) - lin0 * without(j)) / var;
        ++nd;
      }
    }
  }
  if (!coh.empty()) {
    std::nth_element(coh.begin(), coh.begin() + coh.size() / 2, coh.end());
    out.median_coherence = coh[coh.size() / 2];
  }
  out.detectability = nd ? std::sqrt(d2 / nd) : 0.0;
  return out;
}

std::string FormatFrfCsv(const std::vector<FrfRow>& rows) {
  std::ostringstream os;
  os << "speed_m_s,frequency_hz,sensor,re,im,coherence\n" << std::setprecision(17);
  for (const FrfRow& r : rows)
    os << r.speed_m_s << ',' << r.frequency_hz << ',' << r.sensor << ',' << r.h.real() << ',' << r.h.imag() << ','
       << r.coherence << '\n';
  return os.str();
}

nlohmann::json FlutterJson(const std::optional<TruthFlutterPoint>& p) {
  nlohmann::json j = {{"flutter", nlohmann::json::array()}};
  if (p) j["flutter"].push_back({{"speed_m_s", p->speed_m_s}, {"frequency_hz", p->frequency_hz}, {"kind", "onset"}});
  return j;
}

namespace {

nlohmann::json PointJson(const std::optional<TruthFlutterPoint>& p) {
  if (!p) return nullptr;
  return {{"speed_m_s", p->speed_m_s}, {"frequency_hz", p->frequency_hz}, {"branch", p->branch}};
}

}  // namespace

nlohmann::json SealedJson(const CaseSpec& spec, const CaseResult& r, const TunnelSettings& s) {
  nlohmann::json j;
  j["format"] = "aeromu-tunnel-sealed-1";
  j["case"] = spec.id;
  j["seed"] = spec.seed;
  j["effects"] = spec.effects;
  j["labels"] = spec.Labels();
  j["tier"] = spec.tier;
  j["parameters"] = spec.parameters;
  j["truth"] = {{"aero", r.truth_description}, {"elements", s.truth.elements}, {"modes", s.truth.modes}};
  j["flutter"] = PointJson(r.flutter);
  j["flutter_without_effects"] = PointJson(r.flutter_baseline);
  j["median_coherence"] = r.median_coherence;
  j["detectability"] = r.detectability;
  j["delta_rms_rad"] = r.delta_rms_rad;
  j["speeds_m_s"] = s.speeds_m_s;
  j["holdout_m_s"] = s.holdout_m_s;
  return j;
}

}  // namespace aeromu::tunnel
