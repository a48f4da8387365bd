#include "core/aeroelastic/aeroelastic_system.h"

#include <cmath>
#include <sstream>

namespace aeromu::aeroelastic {

std::complex<double> AeroelasticSystem::InputFactor(double omega) const {
  return actuator ? actuator->Response(omega) : std::complex<double>(1.0);
}

std::complex<double> AeroelasticSystem::OutputFactor(int row, double omega) const {
  std::complex<double> f = 1.0;
  if (row >= 0 && row < sensor_delay_s.size() && sensor_delay_s(row) != 0.0)
    f = std::polar(1.0, -omega * sensor_delay_s(row));
  if (row >= 0 && row < sensor_delay_spread_s.size() && sensor_delay_spread_s(row) != 0.0) {
    const double x = 0.5 * omega * sensor_delay_spread_s(row);
    if (x != 0.0) f *= std::sin(x) / x;
  }
  return f;
}

Status AeroelasticSystem::Validate() const {
  const int M = num_modes();
  if (zeta.size() != 0 && zeta.size() != M)
    return InvalidArgument("aeroelastic system: zeta has " + std::to_string(zeta.size()) + " values for " +
                           std::to_string(M) + " modes");
  if (f.size() != M) return InvalidArgument("aeroelastic system: f has " + std::to_string(f.size()) + " entries");
  if (C.cols() != M) return InvalidArgument("aeroelastic system: C has " + std::to_string(C.cols()) + " columns");
  if (sensor_delay_s.size() != 0 && sensor_delay_s.size() != C.rows())
    return InvalidArgument("aeroelastic system: " + std::to_string(sensor_delay_s.size()) +
                           " sensor delays for " + std::to_string(C.rows()) + " sensors");
  if (sensor_delay_spread_s.size() != 0 && sensor_delay_spread_s.size() != C.rows())
    return InvalidArgument("aeroelastic system: " + std::to_string(sensor_delay_spread_s.size()) +
                           " sensor delay spreads for " + std::to_string(C.rows()) + " sensors");
  return Status::Ok();
}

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
  if (system.zeta.size() != 0 && system.zeta.size() != M) AEROMU_RETURN_IF_ERROR(system.Validate());
  const double q = system.DynamicPressure(u);
  const std::complex<double> i(0.0, 1.0);
  // Eq. (3) at p = i omega.
  Eigen::VectorXcd diag(M);
  for (int j = 0; j < M; ++j) {
    const double w = system.Omega(j);
    diag(j) = -omega * omega + 2.0 * i * system.Zeta(j) * w * omega + w * w;
  }
  out.Q = -q * out.aero.A;
  out.Q.diagonal() += diag;
  out.q = -omega * omega * system.f.cast<std::complex<double>>() + q * out.aero.a;
  return out;
}

}  // namespace aeromu::aeroelastic
