#include "core/diagnosis/candidate_effects.h"

#include <algorithm>
#include <cmath>

namespace aeromu::diagnosis {

const char* EffectName(Effect e) {
  switch (e) {
    case Effect::kEndPlates: return "end_plates";
    case Effect::kFlapEffectiveness: return "flap_effectiveness";
    case Effect::kActuator: return "actuator";
    case Effect::kSensorDelay: return "sensor_delay";
    case Effect::kStructuralDamping: return "structural_damping";
    case Effect::kAddedMass: return "added_mass";
    case Effect::kRootFlexibility: return "root_flexibility";
    case Effect::kWallBlockage: return "wall_blockage";
    case Effect::kMountedStore: return "mounted_store";
  }
  return "?";
}

const std::vector<Effect>& AllEffects() {
  static const std::vector<Effect> kAll = {Effect::kEndPlates,         Effect::kFlapEffectiveness,
                                           Effect::kActuator,          Effect::kSensorDelay,
                                           Effect::kStructuralDamping, Effect::kAddedMass,
                                           Effect::kRootFlexibility,   Effect::kWallBlockage,
                                           Effect::kMountedStore};
  return kAll;
}

StatusOr<Effect> ParseEffect(const std::string& name) {
  for (Effect e : AllEffects())
    if (name == EffectName(e)) return e;
  return InvalidArgument("effect \"" + name + "\": unknown");
}

namespace {

double MeanChord(const aeroelastic::WingModel& m) {
  double c = 0.0;
  for (const auto& s : m.structure.stations) c += s.chord;
  return m.structure.stations.empty() ? 0.3 : c / static_cast<double>(m.structure.stations.size());
}

// The beam's own mass, the integral of the stations' mass per length (linear between
// them, as SectionAt) [kg]; 4.5 kg (the lab wing's) without stations.
double BeamMass(const aeroelastic::WingModel& m) {
  const auto& st = m.structure.stations;
  double M = 0.0;
  for (std::size_t i = 1; i < st.size(); ++i) M += 0.5 * (st[i - 1].mass + st[i].mass) * (st[i].y - st[i - 1].y);
  return M > 0.0 ? M : 4.5;
}

// EI/L or GJ/L of the root station (N m/rad); 30 N m/rad (the lab wing's EI/L) when
// the model has no stations, which validation rejects anyway.
double RootStiffnessScale(const aeroelastic::WingModel& m, double structure::Station::*stiffness) {
  const double L = m.structure.semispan;
  if (m.structure.stations.empty() || !(L > 0.0)) return 30.0;
  const double v = m.structure.stations.front().*stiffness / L;
  return v > 0.0 ? v : 30.0;
}

}  // namespace

EffectSpec SpecFor(Effect e, const aeroelastic::WingModel& model) {
  const double L = model.structure.semispan, c = MeanChord(model), M = BeamMass(model);
  EffectSpec s{e, {}, false, false, ""};
  switch (e) {
    case Effect::kEndPlates:
      // A real plate has mass: areal density x height x tip chord at the tip's mid-chord,
      // from massless (the null) to 3 mm of aluminium, 8 kg/m^2.
      s.params = {{"height_m", 0.01 * c, 2.0 * c, 0.3 * c, true, 0.01 * c},
                  {"areal_density_kg_m2", 0.0, 8.0, 0.5, false, 0.0}};
      s.rebuilds = true;
      s.signature =
          "a q-scaled change that collapses in reduced frequency, largest at the tip sensors, and the plate's "
          "mass at the tip";
      break;
    case Effect::kFlapEffectiveness:
      // eta <= 1: thin-airfoil theory is the flap's upper bound (viscous and gap losses only
      // lower it); an eta above 1 is the look-alike of a wall's lift interference.
      s.params = {{"effectiveness", 0.3, 1.0, 0.85, false, 1.0}, {"effectiveness_lag", 0.0, 3.0, 0.2, false, 0.0}};
      s.rebuilds = true;
      s.signature = "one common factor on every output that grows with q, poles unchanged";
      break;
    case Effect::kActuator:
      s.params = {{"natural_frequency_hz", 3.0, 400.0, 30.0, true, 400.0},
                  {"damping_ratio", 0.1, 1.5, 0.7, false, 0.7},
                  {"delay_s", 0.0, 0.02, 0.0005, false, 0.0}};
      s.signature = "one common complex factor on every output, a function of omega alike at every speed";
      break;
    case Effect::kSensorDelay:
      s.params = {{"delay_s", 1e-5, 0.1, 0.003, true, 1e-5}, {"delay_spread_s", 0.0, 0.05, 0.001, false, 0.0}};
      s.signature = "phase lag linear in f, magnitude unchanged (but for the spread's sinc), the same at every speed";
      break;
    case Effect::kStructuralDamping:
      for (int j = 0; j < model.structure.modes; ++j) {
        const double z = std::max(model.structure.ModalDamping(j), 1e-4);
        s.params.push_back({"zeta_" + std::to_string(j + 1), 0.1 * z, 30.0 * z, z, true, z});
      }
      s.signature = "peak heights and widths change per mode, peak frequencies stay";
      break;
    case Effect::kAddedMass: {
      // From a cable clip (2 g) to a ballast (0.4 kg), widened in proportion for a beam
      // heavier than 4.7 kg (to 8.5 % of its mass) or lighter than 4.4 kg (to 0.045 %).
      const double lo = std::min(0.002, 4.5e-4 * M), hi = std::max(0.4, 0.085 * M);
      s.params = {{"mass_kg", lo, hi, std::min(std::max(0.03, 6.5e-3 * M), hi), true, lo},
                  {"y_m", 0.3 * L, L, 0.8 * L, false, 0.8 * L},
                  {"x_m", 0.0, c, 0.5 * c, false, 0.5 * c}};
      s.rebuilds = true;
      s.moves_modes = true;
      s.signature = "in-vacuum frequencies lower at every speed (a function of omega)";
      break;
    }
    case Effect::kRootFlexibility: {
      // In units of the root section's own stiffness over the span (k L / EI = 1 is a
      // spring as compliant as the whole beam): from half that to a clamp (3e4), the
      // scan up to 1e3, where the spring adds 4 EI/(k L) = 0.4 % to the static tip
      // deflection and the lowest frequency is within 0.2 % of clamped.
      const double kb = RootStiffnessScale(model, &structure::Station::EI);
      const double kt = RootStiffnessScale(model, &structure::Station::GJ);
      s.params = {{"root_bending_stiffness", 0.5 * kb, 3e4 * kb, 100.0 * kb, true, 3e4 * kb, 1e3 * kb},
                  {"root_torsion_stiffness", 0.5 * kt, 3e4 * kt, 100.0 * kt, true, 3e4 * kt, 1e3 * kt}};
      s.rebuilds = true;
      s.moves_modes = true;
      s.signature = "frequencies lower at every speed, the bending/torsion modes most";
      break;
    }
    case Effect::kWallBlockage:
      // dq >= 0: the solid and wake blockage of a closed test section raise the effective q
      // (Maskell; Barlow, Rae & Pope, boundary corrections); below 0 it was the look-alike of a flap loss.
      s.params = {{"blockage", 0.0, 0.5, 0.05, false, 0.0}};
      s.signature = "the response of a higher airspeed: q up, k down, uniform on all outputs";
      break;
    case Effect::kMountedStore: {
      // A store on a compliant mount (structure.mounted_stores): the mass range of an added
      // mass, the mount from a soft suspension (0.3 Hz) to one stiffer than the wing's
      // modes (100 Hz, where it is the added mass), lightly to well damped. The mount
      // frequency comes first: the starting scan runs over it, where the cost has one
      // basin per wing mode the store's mode sits beside.
      const double lo = std::min(0.002, 4.5e-4 * M), hi = std::max(0.4, 0.085 * M);
      s.params = {{"mount_frequency_hz", 0.3, 100.0, 5.0, true, 100.0, 40.0},
                  {"mass_kg", lo, hi, std::min(std::max(0.03, 6.5e-3 * M), hi), true, lo},
                  {"mount_damping_ratio", 0.005, 0.3, 0.03, true, 0.03},
                  {"y_m", 0.3 * L, L, 0.95 * L, false, 0.95 * L},
                  {"x_m", 0.0, c, 0.5 * c, false, 0.5 * c}};
      s.rebuilds = true;
      s.moves_modes = true;
      s.signature = "an extra resonance at the same frequency at every speed, the wing's modes pushed apart around it";
      break;
    }
  }
  return s;
}

double RelativeFitCost(Effect e) {
  switch (e) {
    case Effect::kEndPlates: return 2.26;
    case Effect::kAddedMass: return 0.86;
    case Effect::kRootFlexibility: return 1.0;
    case Effect::kFlapEffectiveness: return 0.26;
    case Effect::kStructuralDamping: return 0.51;
    case Effect::kWallBlockage: return 0.35;
    case Effect::kActuator: return 0.27;
    case Effect::kSensorDelay: return 0.14;
    case Effect::kMountedStore: return 2.9;
  }
  return 1.0;
}

std::vector<std::size_t> CostliestFirst(const std::vector<Effect>& effects) {
  std::vector<std::size_t> order(effects.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return RelativeFitCost(effects[a]) > RelativeFitCost(effects[b]);
  });
  return order;
}

bool FrfTwins(Effect a, Effect b) {
  auto delay = [](Effect e) { return e == Effect::kActuator || e == Effect::kSensorDelay; };
  return a != b && delay(a) && delay(b);
}

Status ApplyEffect(Effect e, const std::vector<double>& v, aeroelastic::WingModel* m) {
  const EffectSpec spec = SpecFor(e, *m);
  if (v.size() != spec.params.size())
    return InvalidArgument(std::string("effect ") + EffectName(e) + ": " + std::to_string(v.size()) +
                           " values for " + std::to_string(spec.params.size()) + " parameters");
  switch (e) {
    case Effect::kEndPlates: {
      m->aero.end_plate_height_m = v[0];
      if (v[1] > 0.0) {
        // The plate stands in the tip's x-z plane: its pitch inertia is m (c^2 + h^2) / 12.
        const double L = m->structure.semispan, c_tip = m->structure.SectionAt(L).chord;
        const double mass = v[1] * v[0] * c_tip;
        m->structure.point_masses.push_back({L, 0.5 * c_tip, mass, mass * (c_tip * c_tip + v[0] * v[0]) / 12.0});
      }
      break;
    }
    case Effect::kFlapEffectiveness:
      if (!m->structure.flap) return InvalidArgument("effect flap_effectiveness: the model has no [flap]");
      m->structure.flap->effectiveness = v[0];
      m->structure.flap->effectiveness_lag = v[1];
      break;
    case Effect::kActuator: {
      aeroelastic::FlapActuator a;
      a.natural_frequency_hz = v[0];
      a.damping_ratio = v[1];
      a.delay_s = v[2];
      m->actuator = a;
      break;
    }
    case Effect::kSensorDelay:
      for (auto& s : m->structure.sensors) {
        s.delay_s = v[0];
        s.delay_spread_s = v[1];
      }
      break;
    case Effect::kStructuralDamping: m->structure.modal_damping = v; break;
    case Effect::kAddedMass: m->structure.point_masses.push_back({v[1], v[2], v[0], 0.0}); break;
    case Effect::kRootFlexibility:
      m->structure.root_bending_stiffness = v[0];
      m->structure.root_torsion_stiffness = v[1];
      break;
    case Effect::kWallBlockage: m->aero.blockage = v[0]; break;
    case Effect::kMountedStore: m->structure.mounted_stores.push_back({v[3], v[4], v[1], v[0], v[2]}); break;
  }
  return Status::Ok();
}

}  // namespace aeromu::diagnosis
