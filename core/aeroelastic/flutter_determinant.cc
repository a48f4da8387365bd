#include "core/aeroelastic/flutter_determinant.h"

#include <cmath>
#include <numbers>

#include <Eigen/SVD>

namespace aeromu::aeroelastic {
namespace {

// det Q scaled by the diagonal so that the residual is O(1) near the solution.
StatusOr<std::complex<double>> ScaledDet(const AeroelasticSystem& s, double u, double omega) {
  AEROMU_ASSIGN_OR_RETURN(const FrequencyResponseMatrices m, EvaluateQ(s, omega, u));
  std::complex<double> scale = 1.0;
  for (int j = 0; j < s.num_modes(); ++j) scale *= s.Omega(j) * s.Omega(j);
  return m.Q.determinant() / scale;
}

}  // namespace

StatusOr<FlutterPoint> SolveFlutterDeterminant(const AeroelasticSystem& system, double u, double omega,
                                               int max_iterations) {
  FlutterPoint fp;
  for (int it = 1; it <= max_iterations; ++it) {
    fp.iterations = it;
    AEROMU_ASSIGN_OR_RETURN(const std::complex<double> F, ScaledDet(system, u, omega));
    // Jacobian by central differences in (u, omega).
    const double hu = 1e-6 * u, hw = 1e-6 * omega;
    AEROMU_ASSIGN_OR_RETURN(const std::complex<double> Fu1, ScaledDet(system, u + hu, omega));
    AEROMU_ASSIGN_OR_RETURN(const std::complex<double> Fu0, ScaledDet(system, u - hu, omega));
    AEROMU_ASSIGN_OR_RETURN(const std::complex<double> Fw1, ScaledDet(system, u, omega + hw));
    AEROMU_ASSIGN_OR_RETURN(const std::complex<double> Fw0, ScaledDet(system, u, omega - hw));
    const std::complex<double> dFu = (Fu1 - Fu0) / (2.0 * hu);
    const std::complex<double> dFw = (Fw1 - Fw0) / (2.0 * hw);
    Eigen::Matrix2d J;
    J << dFu.real(), dFw.real(), dFu.imag(), dFw.imag();
    const Eigen::Vector2d r(F.real(), F.imag());
    const Eigen::Vector2d d = J.fullPivLu().solve(-r);
    if (!d.allFinite()) return NumericalIssue("SolveFlutterDeterminant: singular Jacobian");
    // Limit the step to 20 % so Newton stays in the basin of the guess.
    double t = 1.0;
    t = std::min(t, 0.2 * u / std::max(std::abs(d(0)), 1e-300));
    t = std::min(t, 0.2 * omega / std::max(std::abs(d(1)), 1e-300));
    u += t * d(0);
    omega += t * d(1);
    if (std::abs(d(0)) < 1e-11 * u && std::abs(d(1)) < 1e-11 * omega) break;
  }
  AEROMU_ASSIGN_OR_RETURN(const FrequencyResponseMatrices m, EvaluateQ(system, omega, u));
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(m.Q);
  fp.speed_m_s = u;
  fp.omega = omega;
  fp.frequency_hz = omega / (2.0 * std::numbers::pi);
  fp.k = omega * system.b_ref / u;
  fp.min_singular_value = svd.singularValues().tail(1)(0) / svd.singularValues()(0);
  if (fp.iterations >= max_iterations) return NotConverged("SolveFlutterDeterminant: no convergence");
  return fp;
}

}  // namespace aeromu::aeroelastic
