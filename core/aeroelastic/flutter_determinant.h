// An independent flutter-point solver: the real (u, omega) at which the
// frequency-response matrix Q(i omega, u) of Eq. (3) is singular ("the lowest
// airspeed at which this condition can be satisfied ... is the flutter speed").
// Newton's method on det Q = 0 (two real equations in two real unknowns); it
// shares only EvaluateQ with the p-k solver, not its iteration or tracking.
#pragma once

#include "core/aeroelastic/aeroelastic_system.h"

namespace aeromu::aeroelastic {

struct FlutterPoint {
  double speed_m_s = 0.0;
  double omega = 0.0;          ///< [rad/s]
  double frequency_hz = 0.0;
  double k = 0.0;
  double min_singular_value = 0.0;  ///< sigma_min(Q) / sigma_max(Q) at the solution.
  int iterations = 0;
};

StatusOr<FlutterPoint> SolveFlutterDeterminant(const AeroelasticSystem& system,
                                               double speed_guess_m_s,
                                               double omega_guess,
                                               int max_iterations = 60);

}  // namespace aeromu::aeroelastic
