#include "tools/tunnel/cases/case_spec.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tools/tunnel/chain/random.h"

namespace aeromu::tunnel {

std::string ExpectedLabel(const std::string& effect) {
  for (const std::string& e : OutOfLibraryEffects())
    if (e == effect) return "unexplained";
  return effect;
}

std::vector<std::string> CaseSpec::Labels() const {
  if (effects.empty()) return {"none"};
  std::vector<std::string> out;
  for (const std::string& e : effects) out.push_back(ExpectedLabel(e));
  return out;
}

namespace {

// Magnitude on a log scale between `weak` (barely detectable) and `strong`
// (dominant): the low tier draws from the weaker half, the high tier the stronger.
double Magnitude(Random& r, const std::string& tier, double weak, double strong) {
  const double t = tier == "low" ? r.Uniform(0.0, 0.5) : r.Uniform(0.5, 1.0);
  return weak * std::pow(strong / weak, t);
}

// FNV-1a: a platform-independent salt per effect name.
std::uint64_t NameSalt(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ULL;
  return h;
}

Status DrawEffect(const std::string& name, const std::string& tier, Random& r,
                  const structure::WingStructure& w, const DrawSettings& ds, CaseSpec* c) {
  const double L = w.semispan, command_rms = ds.command_rms_rad, record_s = ds.record_s;
  const structure::Station root = w.SectionAt(0.0), tip = w.SectionAt(L);
  nlohmann::json& p = c->parameters[name];
  if (name == "end_plates") {
    EndPlate e{Magnitude(r, tier, 0.09, 1.0) * tip.chord, 0.4};
    c->wing.end_plate = e;
    p = {{"height_m", e.height_m}, {"areal_density_kg_m2", e.areal_density_kg_m2}};
  } else if (name == "flap_effectiveness") {
    FlapLoss f{Magnitude(r, tier, 0.06, 0.5), r.Uniform(0.2, 0.6), r.Uniform(0.3, 1.0), r.Uniform(0.0, 0.6)};
    c->wing.flap_loss = f;
    p = {{"loss", f.loss}, {"recovery", f.recovery}, {"k_c", f.k_c}, {"lag", f.lag},
         {"eta_at_k0", 1.0 - f.loss}};
  } else if (name == "actuator") {
    ActuatorSimOptions& a = c->actuator;
    a.natural_frequency_hz = Magnitude(r, tier, 150.0, 7.0);
    a.damping_ratio = r.Uniform(0.5, 0.8);
    // Rate of a flat 0.5-15 Hz command: rms(delta') = rms(delta) 2 pi sqrt(mean f^2) ~ 55 rms.
    a.rate_limit_rad_s = r.Uniform(2.5, 6.0) * 55.0 * command_rms;
    a.backlash_rad = r.Uniform() < 0.5 ? r.Uniform(0.02, 0.08) * command_rms : 0.0;
    if (r.Uniform() < 0.5) {
      // Command hold at the servo's frame: 50 Hz PWM for a slow (analogue) servo, 333 Hz digital.
      a.frame_period_s = a.natural_frequency_hz < 25.0 ? 0.02 : 0.003;
      a.frame_phase = r.Uniform();
    }
    // Electronics delay, in proportion to the servo's own time scale.
    a.delay_s = r.Uniform(0.0, 0.5) / (2.0 * std::numbers::pi * a.natural_frequency_hz);
    p = {{"natural_frequency_hz", a.natural_frequency_hz}, {"damping_ratio", a.damping_ratio},
         {"rate_limit_rad_s", a.rate_limit_rad_s}, {"backlash_rad", a.backlash_rad},
         {"frame_period_s", a.frame_period_s}, {"delay_s", a.delay_s}};
  } else if (name == "sensor_delay") {
    CameraOptions& t = c->timing;
    t.latency_s = Magnitude(r, tier, 0.0003, 0.040);
    // Clock drift: up to +-30 % of the latency accumulated over the record.
    t.drift_ppm = r.Uniform(-0.3, 0.3) * t.latency_s / record_s * 1e6;
    // The nominal 2 ms exposure, in half the cases stamped at its end (read-out) but
    // taken as mid-exposure: 1 ms more lag, when that does not exceed the latency.
    t.exposure_s = 0.002;
    const bool end_stamped = r.Uniform() < 0.5 && t.latency_s >= t.exposure_s;
    t.exposure_offset_s = end_stamped ? 0.5 * t.exposure_s : 0.0;
    p = {{"latency_s", t.latency_s}, {"drift_ppm", t.drift_ppm}, {"exposure_s", t.exposure_s},
         {"exposure_offset_s", t.exposure_offset_s}};
  } else if (name == "structural_damping") {
    const bool lower = r.Uniform() < 0.3;
    const double F = lower ? 1.0 / Magnitude(r, tier, 1.25, 3.0) : Magnitude(r, tier, 1.4, 10.0);
    DampingChange d;
    for (int j = 0; j < 12; ++j) d.factor.push_back(F * std::exp(0.25 * r.Normal()));
    d.hysteretic = r.Uniform(0.3, 0.8);
    c->wing.damping = d;
    p = {{"common_factor", F}, {"factor", d.factor}, {"hysteretic_fraction", d.hysteretic}};
  } else if (name == "added_mass") {
    AddedMass m;
    m.mass = Magnitude(r, tier, 0.008, 0.15);
    m.y = r.Uniform(0.56, 0.94) * L;
    m.x = r.Uniform(0.1, 0.9) * w.SectionAt(m.y).chord;
    m.inertia = m.mass * std::pow(r.Uniform(0.01, 0.03), 2);
    m.spread_m = r.Uniform(0.0, 0.04) * L;
    c->wing.added_masses.push_back(m);
    p = {{"mass_kg", m.mass}, {"y_m", m.y}, {"x_m", m.x}, {"inertia_kg_m2", m.inertia}, {"spread_m", m.spread_m}};
  } else if (name == "root_flexibility") {
    // Equivalent root bending spring of the softened region: 1/k = l (1/s - 1) / EI.
    const double k_eq = Magnitude(r, tier, 10000.0, 80.0);
    const double l = (2 + r.Index(3)) * L / ds.truth_elements;  // 2-4 truth elements
    const double EI = root.EI;
    RootCompliance rc{l, 1.0 / (1.0 + EI / (k_eq * l))};
    c->wing.root = rc;
    p = {{"length_m", rc.length_m}, {"softening", rc.softening}, {"equivalent_bending_spring_N_m_rad", k_eq}};
  } else if (name == "wall_blockage") {
    WallInterference w;
    w.blockage = Magnitude(r, tier, 0.015, 0.25);
    w.lift_interference = r.Uniform(0.3, 1.0) * w.blockage;
    w.k_w = r.Uniform(0.2, 0.6);
    c->wing.wall = w;
    p = {{"blockage", w.blockage}, {"lift_interference", w.lift_interference}, {"k_w", w.k_w}};
  } else if (name == "mounted_store") {
    TipStore s;
    s.mass = Magnitude(r, tier, 0.02, 0.15);
    s.frequency_hz = r.Uniform(2.5, 11.0);
    s.damping_ratio = r.Uniform(0.02, 0.06);
    s.y = r.Uniform(0.9, 1.0) * L;
    s.x = r.Uniform(0.15, 0.85) * tip.chord;
    c->wing.store = s;
    p = {{"mass_kg", s.mass}, {"frequency_hz", s.frequency_hz}, {"damping_ratio", s.damping_ratio},
         {"y_m", s.y}, {"x_m", s.x}};
  } else if (name == "sensor_calibration") {
    // Out of the library: the markers' depth calibration off per marker (a scale error of
    // each sensor, of both signs, the largest `g`) and cross-talk of up to a quarter of that
    // from one other marker (blob overlap). No candidate scales sensors apart.
    const int S = static_cast<int>(w.sensors.size());
    if (S < 2) return InvalidArgument("effect sensor_calibration: needs at least 2 sensors");
    const double g = Magnitude(r, tier, 0.04, 0.3);
    std::vector<double> u(static_cast<std::size_t>(S));
    double top = 0.0;
    for (double& v : u) top = std::max(top, std::abs(v = r.Uniform(-1.0, 1.0)));
    Eigen::MatrixXd K = Eigen::MatrixXd::Identity(S, S);
    std::vector<double> gains, crosstalk;
    for (int s = 0; s < S; ++s) {
      K(s, s) += g * u[static_cast<std::size_t>(s)] / top;
      const int t = (s + 1 + r.Index(S - 1)) % S;
      K(s, t) += 0.25 * g * r.Uniform(-1.0, 1.0);
      gains.push_back(K(s, s));
      crosstalk.push_back(K(s, t));
    }
    c->sensor_calibration = K;
    p = {{"largest_gain_error", g}, {"gain", gains}, {"crosstalk", crosstalk}};
  } else {
    return InvalidArgument("effect \"" + name + "\": not an effect of the virtual tunnel");
  }
  return Status::Ok();
}

}  // namespace

Status DrawCase(CaseSpec* c, const structure::WingStructure& nominal, const DrawSettings& ds) {
  const double jitter = ds.jitter;
  if (!(jitter >= 0.0 && jitter < 0.2)) return InvalidArgument("jitter must be in [0, 0.2)");
  if (!c->effects.empty() && c->tier != "low" && c->tier != "high")
    return InvalidArgument("case " + c->id + ": tier \"" + c->tier + "\" must be low or high");
  Random r(c->seed);
  c->parameters = nlohmann::json::object();
  c->wing = WingEffects{};
  c->actuator = ActuatorSimOptions{};
  c->timing = CameraOptions{};
  c->sensor_calibration.resize(0, 0);
  StructuralJitter& j = c->wing.jitter;
  j.EI = 1.0 + jitter * r.Uniform(-1.0, 1.0);
  j.GJ = 1.0 + jitter * r.Uniform(-1.0, 1.0);
  j.mass = 1.0 + jitter * r.Uniform(-1.0, 1.0);
  j.inertia = 1.0 + jitter * r.Uniform(-1.0, 1.0);
  c->parameters["jitter"] = {{"EI", j.EI}, {"GJ", j.GJ}, {"mass", j.mass}, {"inertia", j.inertia}};
  for (const std::string& e : c->effects) {
    Random re(MixSeed(c->seed, NameSalt(e)));
    AEROMU_RETURN_IF_ERROR(DrawEffect(e, c->tier, re, nominal, ds, c));
  }
  return Status::Ok();
}

}  // namespace aeromu::tunnel
