// The modal aeroelastic system of Eqs. (1)-(4) in the form the solvers use:
//   [I p^2 + 2 zeta Omega p + Omega^2 - q A(p b/u)] eta = [f p^2 + q a(p b/u)] delta,
//   y = C eta,  q = rho u^2 / 2,
// zeta = diag(zeta_j) per mode. What a test measures adds two factors outside
// this loop: the flap servo delta = H_a(i omega) delta_cmd (the FRF input is the
// command) and each sensor's latency y_s -> y_s exp(-i omega tau_s). Both act on
// the frequency responses only: with delta prescribed, the poles of Eq. (1) (p-k,
// determinant, divergence, mu_RS) do not contain them.
// A(ik), a(ik) come from a function of the reduced frequency k = omega b / u, so
// the same p-k and FRF code serves a wing (tabulated strip or lifting-line
// aerodynamics) and a 2-D typical section.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/generalized_forces.h"
#include "core/aeroelastic/flap_actuator.h"
#include "core/common/status.h"

namespace aeromu::aeroelastic {

using AeroFunction = std::function<StatusOr<aero::GeneralizedForces>(double k)>;
using DecompositionFunction = std::function<StatusOr<aero::CirculationDecomposition>(double k)>;

struct AeroelasticSystem {
  Eigen::VectorXd Omega;    ///< In-vacuum circular frequencies omega_j [rad/s] (diagonal of Omega).
  Eigen::VectorXd zeta;     ///< Modal damping ratio zeta_j of each mode (size M; empty = undamped).
  Eigen::VectorXd f;        ///< Flap inertial term of Eq. (1), size M.
  Eigen::MatrixXd C;        ///< Sensor matrix of Eq. (2) [m per unit eta].
  std::vector<std::string> sensor_names;
  double density = 1.225;   ///< rho [kg/m^3]
  double b_ref = 1.0;       ///< Reference semichord b [m] in k = omega b / u.
  double k_max = 0.0;       ///< Largest k the aerodynamics can be asked for (0 = unbounded).
  AeroFunction aero;        ///< A(ik), a(ik) per dynamic pressure.
  /// Eqs. (6)-(7) at k, consistent with `aero` to round-off; empty unless the
  /// aerodynamics come from the lifting line (the gamma-uncertainty needs it).
  DecompositionFunction decomposition;

  /// Flap servo; absent = the FRF input is the flap rotation itself.
  std::optional<FlapActuator> actuator;
  /// Output latency tau_s [s] per row of C; empty = none.
  Eigen::VectorXd sensor_delay_s;
  /// Spread D_s [s] of that latency per row of C (sinc(omega D / 2)); empty = none.
  Eigen::VectorXd sensor_delay_spread_s;

  int num_modes() const { return static_cast<int>(Omega.size()); }
  double DynamicPressure(double u) const { return 0.5 * density * u * u; }
  /// delta / delta_cmd at omega (1 without an actuator).
  std::complex<double> InputFactor(double omega) const;
  /// exp(-i omega tau_s) of sensor row `row` (1 without a delay).
  std::complex<double> OutputFactor(int row, double omega) const;
  /// zeta_j (0 when zeta is empty).
  double Zeta(int j) const { return zeta.size() ? zeta(j) : 0.0; }
  /// zeta as a vector of size M (zeros when empty).
  Eigen::VectorXd ZetaVector() const { return zeta.size() ? zeta : Eigen::VectorXd::Zero(Omega.size()); }
  /// Sizes of zeta (M or empty), f, C, sensor_delay_s against Omega.
  Status Validate() const;
};

/// Q(i omega, u) and q(i omega, u) of Eq. (3) at one frequency and airspeed.
struct FrequencyResponseMatrices {
  Eigen::MatrixXcd Q;  ///< M x M
  Eigen::VectorXcd q;  ///< M
  aero::GeneralizedForces aero;  ///< A, a used, at k = omega b / u
};

/// Eq. (3): Q = -omega^2 I + 2 i zeta Omega omega + Omega^2 - q A(k), (zeta, Omega diagonal)
///          q = -omega^2 f + q a(k), with k = omega b_ref / u. omega >= 0, u > 0.
StatusOr<FrequencyResponseMatrices> EvaluateQ(const AeroelasticSystem& system, double omega, double u);

}  // namespace aeromu::aeroelastic
