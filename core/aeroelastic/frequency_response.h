// Flap-to-sensor frequency responses g_j(i omega, u) = y_j / delta (Eqs. (3)-(4)).
#pragma once

#include <complex>
#include <vector>

#include "core/aeroelastic/aeroelastic_system.h"

namespace aeromu::aeroelastic {

struct FrfResult {
  double speed_m_s = 0.0;
  std::vector<double> frequency_hz;
  /// g(s, i) = y_s / delta_cmd at frequency_hz[i] [m/rad], one row per sensor
  /// (= y_s / delta without servo and latency).
  Eigen::MatrixXcd g;
  std::vector<std::string> sensor_names;
};

/// y / delta = C Q(i omega, u)^{-1} q(i omega, u) for every frequency and the
/// sensors `sensor_rows` (indices into system.C; empty = all); with a flap servo
/// and sensor latencies (AeroelasticSystem) the measured y_s / delta_cmd =
/// exp(-i omega tau_s) sinc(omega D_s / 2) [C Q^{-1} q]_s H_a(i omega), D_s the
/// latency's spread.
StatusOr<FrfResult> ComputeFrf(const AeroelasticSystem& system,
                               double speed_m_s,
                               const std::vector<double>& frequency_hz,
                               const std::vector<int>& sensor_rows = {});

}  // namespace aeromu::aeroelastic
