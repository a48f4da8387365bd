#include "core/structure/shape_functions.h"

#include <algorithm>

namespace aeromu::structure {

Eigen::Vector4d HermiteN(double xi, double l) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return {1.0 - 3.0 * x2 + 2.0 * x3, l * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, l * (-x2 + x3)};
}

Eigen::Vector4d HermiteDN(double xi, double l) {
  const double x2 = xi * xi;
  return Eigen::Vector4d(-6.0 * xi + 6.0 * x2, l * (1.0 - 4.0 * xi + 3.0 * x2), 6.0 * xi - 6.0 * x2,
                         l * (-2.0 * xi + 3.0 * x2)) /
         l;
}

Eigen::Vector4d HermiteD2N(double xi, double l) {
  return Eigen::Vector4d(-6.0 + 12.0 * xi, l * (-4.0 + 6.0 * xi), 6.0 - 12.0 * xi, l * (-2.0 + 6.0 * xi)) /
         (l * l);
}

Eigen::Vector2d LinearN(double xi) { return {1.0 - xi, xi}; }

Eigen::Vector2d LinearDN(double l) { return {-1.0 / l, 1.0 / l}; }

ElementPoint LocateOnMesh(const Eigen::VectorXd& node_y, double y) {
  const int n = static_cast<int>(node_y.size()) - 1;  // number of elements
  y = std::clamp(y, node_y(0), node_y(n));
  // First node strictly above y; the element to its left holds y.
  const double* begin = node_y.data();
  const int upper = static_cast<int>(std::upper_bound(begin, begin + n + 1, y) - begin);
  const int e = std::clamp(upper - 1, 0, n - 1);
  const double l = node_y(e + 1) - node_y(e);
  return {e, std::clamp((y - node_y(e)) / l, 0.0, 1.0), l};
}

ElementInterpolation InterpolationAt(double xi, double l) {
  const Eigen::Vector4d nw = HermiteN(xi, l);
  const Eigen::Vector2d nt = LinearN(xi);
  ElementInterpolation r;
  r.w << nw(0), nw(1), 0.0, nw(2), nw(3), 0.0;
  r.theta << 0.0, 0.0, nt(0), 0.0, 0.0, nt(1);
  return r;
}

}  // namespace aeromu::structure
