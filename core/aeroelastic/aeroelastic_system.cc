#include "core/aeroelastic/aeroelastic_system.h"

#include <cmath>
#include <sstream>

namespace aeromu::aeroelastic {

StatusOr<FrequencyResponseMatrices> EvaluateQ(const AeroelasticSystem& system, double omega, double u) {
  if (!(std::isfinite(u) && u > 0.0)) {
    std::ostringstream os;
    os << "speed_m_s = " << u << ": must be > 0";
    return InvalidArgument(os.str());
  }
  if (!(std::isfinite(omega) && omega >= 0.0)) {
    std::ostringstream os;
    os << "omega = " << omega << " rad/s: must be >= 0";
    return InvalidArgument(os.str());
  }
  const double k = omega * system.b_ref / u;
  FrequencyResponseMatrices out;
  AEROMU_ASSIGN_OR_RETURN(out.aero, system.aero(k));
  const int M = system.num_modes();
  const double q = system.DynamicPressure(u);
  const std::complex<double> i(0.0, 1.0);
  // Eq. (3) at p = i omega.
  Eigen::VectorXcd diag(M);
  for (int j = 0; j < M; ++j) {
    const double w = system.Omega(j);
    diag(j) = -omega * omega + 2.0 * i * system.zeta * w * omega + w * w;
  }
  out.Q = -q * out.aero.A;
  out.Q.diagonal() += diag;
  out.q = -omega * omega * system.f.cast<std::complex<double>>() + q * out.aero.a;
  return out;
}

}  // namespace aeromu::aeroelastic
