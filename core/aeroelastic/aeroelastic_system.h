// The modal aeroelastic system of Eqs. (1)-(4) in the form the solvers use:
//   [I p^2 + 2 zeta Omega p + Omega^2 - q A(p b/u)] eta = [f p^2 + q a(p b/u)] delta,
//   y = C eta,  q = rho u^2 / 2.
// A(ik), a(ik) come from a function of the reduced frequency k = omega b / u, so
// the same p-k and FRF code serves a wing (tabulated strip or lifting-line
// aerodynamics) and a 2-D typical section.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/generalized_forces.h"
#include "core/common/status.h"

namespace aeromu::aeroelastic {

using AeroFunction = std::function<StatusOr<aero::GeneralizedForces>(double k)>;
using DecompositionFunction = std::function<StatusOr<aero::CirculationDecomposition>(double k)>;

struct AeroelasticSystem {
  Eigen::VectorXd Omega;    ///< In-vacuum circular frequencies omega_j [rad/s] (diagonal of Omega).
  double zeta = 0.0;        ///< Uniform modal damping ratio.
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

  int num_modes() const { return static_cast<int>(Omega.size()); }
  double DynamicPressure(double u) const { return 0.5 * density * u * u; }
};

/// Q(i omega, u) and q(i omega, u) of Eq. (3) at one frequency and airspeed.
struct FrequencyResponseMatrices {
  Eigen::MatrixXcd Q;  ///< M x M
  Eigen::VectorXcd q;  ///< M
  aero::GeneralizedForces aero;  ///< A, a used, at k = omega b / u
};

/// Eq. (3): Q = -omega^2 I + 2 i zeta Omega omega + Omega^2 - q A(k),
///          q = -omega^2 f + q a(k), with k = omega b_ref / u. omega >= 0, u > 0.
StatusOr<FrequencyResponseMatrices> EvaluateQ(const AeroelasticSystem& system, double omega, double u);

}  // namespace aeromu::aeroelastic
