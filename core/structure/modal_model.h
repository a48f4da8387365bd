// The in-vacuum modal model of Eqs. (1)-(2): mass-normalised modes, Omega, zeta,
// the flap inertial vector f and the sensor matrix C. It is what the
// aerodynamics and the aeroelastic equations see of the structure.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/structure/shape_functions.h"

namespace aeromu::structure {

/// Deflection w [m per unit eta] and nose-up twist theta [rad per unit eta]
/// of every retained mode at one spanwise station.
struct ModeShapeValues {
  Eigen::VectorXd w;      ///< size M
  Eigen::VectorXd theta;  ///< size M
};

struct ModalModel {
  /// Node positions y_i [m], root (i = 0) to tip; element e spans [y_e, y_{e+1}].
  Eigen::VectorXd node_y;
  /// In-vacuum circular frequencies omega_j [rad/s], ascending (diagonal of Omega).
  Eigen::VectorXd omega;
  /// Modal damping ratio zeta_j of each mode, Eq. (1) (size M): structure.modal_damping
  /// plus the mounted stores' mount dampers projected on the mode (MountDamping).
  Eigen::VectorXd zeta;
  /// Root rotations held by springs instead of clamped (see DofMap).
  bool root_slope_free = false;
  bool root_twist_free = false;
  /// Mounted stores, whose deflections z_s end the DOFs (DofMap::StoreIndex).
  int store_dofs = 0;
  /// Mode shapes in the free FE DOFs, mass-normalised: Phi^T M Phi = I.
  /// Free DOF order: node i = 1..n, [w_i, w'_i, theta_i] at 3(i-1)+{0,1,2}, then
  /// the spring-held root slope / twist, then the mounted stores' z_s (Dofs()).
  Eigen::MatrixXd Phi;
  /// Generalised inertial force of the flap rotation, f in Eq. (1):
  /// f = -Phi^T M_{s,delta}, so that [I p^2 + ...] eta = [f p^2 + q a] delta. Zero without a flap.
  Eigen::VectorXd f;
  /// Sensor matrix of Eq. (2): y = C eta, one row per sensor [m per unit eta].
  Eigen::MatrixXd C;
  std::vector<std::string> sensor_names;

  int num_modes() const { return static_cast<int>(omega.size()); }
  /// The DOF numbering of Phi's rows.
  DofMap Dofs() const {
    return {static_cast<int>(node_y.size()) - 1, root_slope_free, root_twist_free, store_dofs};
  }

  /// w and theta of every mode at span station y in [0, L], from the element's
  /// cubic Hermite (w) and linear (theta) shape functions.
  ModeShapeValues ShapeAt(double y) const;
};

}  // namespace aeromu::structure
