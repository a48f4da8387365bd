// Shape functions of the bending-torsion beam element (docs/references.md, Beam element and modal model):
// cubic Hermite for the deflection w, linear for the twist theta.
// Element DOFs [w1, w1', theta1, w2, w2', theta2]; xi = (y - y1) / l in [0, 1].
#pragma once

#include <Eigen/Dense>

namespace aeromu::structure {

/// N_w(xi) = [1-3xi^2+2xi^3, l(xi-2xi^2+xi^3), 3xi^2-2xi^3, l(-xi^2+xi^3)].
Eigen::Vector4d HermiteN(double xi, double l);
/// dN_w/dy (chain rule: d/dy = (1/l) d/dxi).
Eigen::Vector4d HermiteDN(double xi, double l);
/// d^2N_w/dy^2.
Eigen::Vector4d HermiteD2N(double xi, double l);
/// N_theta(xi) = [1-xi, xi].
Eigen::Vector2d LinearN(double xi);
/// dN_theta/dy = [-1/l, 1/l].
Eigen::Vector2d LinearDN(double l);

/// Element index e and local coordinate xi of span station y on the mesh
/// `node_y` (ascending, node_y(0) = 0). y outside [node_y(0), node_y(n)] is
/// clamped to the nearest end so that round-off at the tip stays inside.
struct ElementPoint {
  int element = 0;
  double xi = 0.0;
  double length = 0.0;
};
ElementPoint LocateOnMesh(const Eigen::VectorXd& node_y, double y);

/// Row vectors that map the 6 element DOFs to w(y) and theta(y) at xi: the
/// rows N_w and N_theta scattered into the element DOF order.
struct ElementInterpolation {
  Eigen::Matrix<double, 1, 6> w;
  Eigen::Matrix<double, 1, 6> theta;
};
ElementInterpolation InterpolationAt(double xi, double l);

/// Free-DOF index of element-local DOF k (0..5) of element e, or -1 for the
/// clamped root node. Free DOF order: node i = 1..n, [w_i, w'_i, theta_i] at 3(i-1)+{0,1,2}.
inline int FreeDofIndex(int element, int k) {
  const int node = element + k / 3;
  return node == 0 ? -1 : 3 * (node - 1) + k % 3;
}

/// Free-DOF numbering with an elastic root: nodes i = 1..n as in FreeDofIndex; the
/// root node's slope w'_0 and twist theta_0, when held by rotational springs
/// instead of clamped, follow at 3n (w'_0) and after it (theta_0). The root
/// deflection w_0 is always fixed. All false = the clamped wing of FreeDofIndex.
/// The mounted stores' own deflections z_s follow last, one each.
struct DofMap {
  int elements = 0;
  bool root_slope = false;  ///< w'(0) free (root bending spring)
  bool root_twist = false;  ///< theta(0) free (root torsion spring)
  int stores = 0;           ///< Mounted stores, one DOF each (WingStructure::mounted_stores).

  int size() const { return StoreIndex(stores); }
  int RootSlopeIndex() const { return root_slope ? 3 * elements : -1; }
  int RootTwistIndex() const { return root_twist ? 3 * elements + (root_slope ? 1 : 0) : -1; }
  /// Index of store s's deflection z_s.
  int StoreIndex(int s) const { return 3 * elements + (root_slope ? 1 : 0) + (root_twist ? 1 : 0) + s; }
  /// Index of element-local DOF k (0..5) of element e, or -1 if it is fixed.
  int Index(int element, int k) const {
    const int node = element + k / 3;
    if (node > 0) return 3 * (node - 1) + k % 3;
    if (k == 1) return RootSlopeIndex();
    if (k == 2) return RootTwistIndex();
    return -1;
  }
};

}  // namespace aeromu::structure
