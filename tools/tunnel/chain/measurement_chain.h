// One tunnel run at one airspeed, in the time domain: flap command -> servo
// (actuator_sim.h) -> flap angle delta(t) -> wing -> deflection y(t) at every sensor,
// plus the free-stream turbulence through the wing's gust response, then the camera
// (camera.h) and Welch's H1 of command -> camera frames (welch.h). The wing is linear:
// y is filtered exactly on the periodic record, Y(f) = H_flap(f) Delta(f) +
// H_gust(f) A_g(f) for every line of the record up to response_cap_hz (cosine taper
// over its top 15 %), zero above; the camera reads K Y (its calibration) with its noise.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "core/common/status.h"
#include "tools/tunnel/chain/actuator_sim.h"
#include "tools/tunnel/chain/camera.h"
#include "tools/tunnel/chain/excitation.h"
#include "tools/tunnel/chain/turbulence.h"
#include "tools/tunnel/chain/welch.h"

namespace aeromu::tunnel {

/// y/delta [m/rad] and y/alpha_g [m per unit w_g/u] of every sensor at f_hz (e^{+i omega t}).
struct PlantResponse {
  Eigen::VectorXcd flap;
  Eigen::VectorXcd gust;
};
using PlantFunction = std::function<StatusOr<PlantResponse>(double f_hz)>;

struct ChainOptions {
  int oversampling = 4;          ///< simulation grid = oversampling x camera frame rate
  double lead_in_s = 20.0;       ///< discarded start of every record (at least)
  double response_cap_hz = 60.0; ///< the wing responds up to here (taper from 0.85 x)
  ExcitationOptions excitation;
  ActuatorSimOptions actuator;
  TurbulenceOptions turbulence;
  CameraOptions camera;          ///< one camera for all sensors, independent noise per sensor
  /// The camera's calibration of the marker deflections: what it reads of sensor s is
  /// sum_t K(s, t) z_t (gains and cross-talk), before its noise; empty = exact (K = I).
  Eigen::MatrixXd sensor_calibration;
  WelchOptions welch;
  Status Validate() const;
};

struct ChainResult {
  WelchResult welch;
  double command_rms_rad = 0.0;
  double delta_rms_rad = 0.0;
  std::vector<double> deflection_rms_m;  ///< per sensor, before the camera
  int frames = 0;                        ///< camera frames simulated (with the lead-in)
};

StatusOr<ChainResult> RunChain(const PlantFunction& plant, int sensors, double speed_m_s,
                               const ChainOptions& options, std::uint64_t seed);

}  // namespace aeromu::tunnel
