// One blind case of the virtual tunnel: which effects the truth has (the sealed part)
// and everything needed to regenerate its data from its seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "tools/tunnel/chain/actuator_sim.h"
#include "core/structure/wing_structure.h"
#include "tools/tunnel/chain/camera.h"
#include "tools/tunnel/truth/effects.h"

namespace aeromu::tunnel {

/// Effect classes of the diagnosis contract; "sensor_calibration" is outside the
/// diagnoser's library and counts as "unexplained".
inline const std::vector<std::string>& LibraryEffects() {
  static const std::vector<std::string> kEffects = {
      "end_plates",  "flap_effectiveness", "actuator",         "sensor_delay",
      "structural_damping", "added_mass",  "root_flexibility", "wall_blockage",
      "mounted_store"};
  return kEffects;
}
inline const std::vector<std::string>& OutOfLibraryEffects() {
  static const std::vector<std::string> kEffects = {"sensor_calibration"};
  return kEffects;
}
/// The label a perfect diagnosis gives an effect ("sensor_calibration" -> "unexplained").
std::string ExpectedLabel(const std::string& effect);

struct CaseSpec {
  std::string id;               ///< e.g. "c017"; says nothing about the effect
  std::uint64_t seed = 0;       ///< draws everything of this case
  std::vector<std::string> effects;  ///< empty = "none"
  std::string tier;             ///< "low" | "high" | "" (none)
  nlohmann::json parameters = nlohmann::json::object();  ///< drawn values per effect, readable
  // What the values above mean for the generator:
  WingEffects wing;
  ActuatorSimOptions actuator;  ///< ideal unless the actuator effect is on
  CameraOptions timing;         ///< only latency, drift, exposure offset are used from here
  /// The optical system's calibration of the marker deflections (sensor_calibration):
  /// reading = K z over the sensors, K = gains on the diagonal plus cross-talk; empty = I.
  Eigen::MatrixXd sensor_calibration;
  std::vector<std::string> Labels() const;  ///< expected diagnosis labels, ["none"] if none
};

struct DrawSettings {
  double jitter = 0.01;          ///< GVT tolerance: uniform +-jitter on EI, GJ, mass, inertia
  double command_rms_rad = 0.02; ///< flap command level (sets rate limit and backlash)
  double record_s = 307.2;       ///< Welch record (sets the clock drift)
  int truth_elements = 64;       ///< the root compliance covers whole truth elements
};

/// Draws the jitter and the effects of `spec` (id, seed, effects and tier set) from
/// its seed, sized for the wing `nominal` (span, chord, root EI).
Status DrawCase(CaseSpec* spec, const structure::WingStructure& nominal, const DrawSettings& settings);

}  // namespace aeromu::tunnel
