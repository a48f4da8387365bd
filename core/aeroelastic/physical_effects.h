// Which physical effects beyond the paper's model a wing model switches on
// (model-format.md, "Physical effects beyond the paper's model"), as model-file
// keys with their values, for the provenance of every result.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/aeroelastic/wing_model.h"

namespace aeromu::aeroelastic {

/// (key, values) of every effect that differs from the paper's model, in file
/// order: "structure.modal_damping" (only when it varies per mode),
/// "structure.root_bending_stiffness", "structure.root_torsion_stiffness",
/// "structure.mounted_stores[i]" (y, x, mass, mount_frequency_hz, mount_damping_ratio),
/// "actuator.natural_frequency_hz", "actuator.damping_ratio", "actuator.delay_s",
/// "flap.effectiveness", "flap.effectiveness_lag", "sensors.<name>.delay_s",
/// "aero.end_plate_height", "aero.blockage". Empty = the paper's model.
std::vector<std::pair<std::string, std::vector<double>>> ActiveEffects(const WingModel& model);

}  // namespace aeromu::aeroelastic
