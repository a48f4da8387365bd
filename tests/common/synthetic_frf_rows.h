// Measured-FRF rows of a model, without GoogleTest (benchmarks use it too): its
// exact FRFs at the given speeds and frequencies plus seeded complex Gaussian
// noise of the Bendat-Piersol size for coherence g2 and N averages (sigma / sqrt 2
// per component, drawn real then imaginary at each point, speed by speed, sensor
// by sensor).
#pragma once

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "core/aeroelastic/frequency_response.h"
#include "core/aeroelastic/wing_system.h"
#include "core/common/status.h"
#include "core/diagnosis/measured_data.h"
#include "core/io/measured_frf.h"

namespace aeromu::testing {

/// The rows, or why the model has none.
inline StatusOr<std::vector<io::MeasuredFrfRow>> MakeSyntheticFrfRows(const aeroelastic::WingModel& model,
                                                                      const std::vector<double>& speeds_m_s,
                                                                      const std::vector<double>& f_hz, double g2,
                                                                      int N, unsigned seed) {
  const StatusOr<aeroelastic::WingSystem> ws = aeroelastic::BuildWingSystem(model, "", nullptr, {});
  if (!ws.ok()) return ws.status();
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01;
  std::vector<io::MeasuredFrfRow> rows;
  for (double u : speeds_m_s) {
    AEROMU_ASSIGN_OR_RETURN(const aeroelastic::FrfResult frf, aeroelastic::ComputeFrf(ws->system, u, f_hz));
    for (int s = 0; s < frf.g.rows(); ++s)
      for (std::size_t i = 0; i < f_hz.size(); ++i) {
        const std::complex<double> g = frf.g(s, static_cast<Eigen::Index>(i));
        const double e = diagnosis::BendatPiersolSigma(g, g2, N) / std::sqrt(2.0);
        rows.push_back({u, f_hz[i], frf.sensor_names[s], g.real() + e * n01(rng), g.imag() + e * n01(rng), g2});
      }
  }
  return rows;
}

}  // namespace aeromu::testing
