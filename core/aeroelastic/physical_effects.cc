#include "core/aeroelastic/physical_effects.h"

#include <algorithm>

namespace aeromu::aeroelastic {

std::vector<std::pair<std::string, std::vector<double>>> ActiveEffects(const WingModel& m) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  const structure::WingStructure& w = m.structure;
  const auto& z = w.modal_damping;
  if (z.size() > 1 && std::any_of(z.begin(), z.end(), [&](double v) { return v != z.front(); }))
    out.push_back({"structure.modal_damping", z});
  if (w.root_bending_stiffness) out.push_back({"structure.root_bending_stiffness", {*w.root_bending_stiffness}});
  if (w.root_torsion_stiffness) out.push_back({"structure.root_torsion_stiffness", {*w.root_torsion_stiffness}});
  for (std::size_t i = 0; i < w.mounted_stores.size(); ++i) {
    const structure::MountedStore& s = w.mounted_stores[i];
    out.push_back({"structure.mounted_stores[" + std::to_string(i) + "]",
                   {s.y, s.x, s.mass, s.mount_frequency_hz, s.mount_damping_ratio}});
  }
  if (m.actuator) {
    if (m.actuator->natural_frequency_hz) {
      out.push_back({"actuator.natural_frequency_hz", {*m.actuator->natural_frequency_hz}});
      out.push_back({"actuator.damping_ratio", {m.actuator->damping_ratio}});
    }
    if (m.actuator->delay_s != 0.0) out.push_back({"actuator.delay_s", {m.actuator->delay_s}});
  }
  if (w.flap && w.flap->effectiveness != 1.0) {
    out.push_back({"flap.effectiveness", {w.flap->effectiveness}});
    if (w.flap->effectiveness_lag != 0.0) out.push_back({"flap.effectiveness_lag", {w.flap->effectiveness_lag}});
  }
  for (const structure::Sensor& s : w.sensors)
    if (s.delay_s != 0.0) out.push_back({"sensors." + s.name + ".delay_s", {s.delay_s}});
  for (const structure::Sensor& s : w.sensors)
    if (s.delay_spread_s != 0.0) out.push_back({"sensors." + s.name + ".delay_spread_s", {s.delay_spread_s}});
  if (m.aero.end_plate_height_m != 0.0) out.push_back({"aero.end_plate_height", {m.aero.end_plate_height_m}});
  if (m.aero.blockage != 0.0) out.push_back({"aero.blockage", {m.aero.blockage}});
  return out;
}

}  // namespace aeromu::aeroelastic
