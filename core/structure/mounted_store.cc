#include "core/structure/mounted_store.h"

#include <numbers>

namespace aeromu::structure {

double MountStiffness(const MountedStore& store) {
  const double w = 2.0 * std::numbers::pi * store.mount_frequency_hz;
  return store.mass * w * w;
}

double MountDampingCoefficient(const MountedStore& store) {
  return 2.0 * store.mount_damping_ratio * store.mass * 2.0 * std::numbers::pi * store.mount_frequency_hz;
}

std::vector<std::pair<int, double>> MountRelativeDeflection(const WingStructure& wing, const Eigen::VectorXd& node_y,
                                                            const DofMap& dofs, int s) {
  const MountedStore& st = wing.mounted_stores[static_cast<std::size_t>(s)];
  const ElementPoint p = LocateOnMesh(node_y, st.y);
  const ElementInterpolation n = InterpolationAt(p.xi, p.length);
  const Station sec = wing.SectionAt(st.y);
  // z_a = w - (x - x_ea) theta at the mount, as a point mass sits (assembly.cc).
  const Eigen::Matrix<double, 1, 6> za = n.w - (st.x - sec.elastic_axis * sec.chord) * n.theta;
  std::vector<std::pair<int, double>> d;
  for (int k = 0; k < 6; ++k) {
    const int i = dofs.Index(p.element, k);
    if (i >= 0 && za(k) != 0.0) d.push_back({i, -za(k)});
  }
  d.push_back({dofs.StoreIndex(s), 1.0});
  return d;
}

Eigen::VectorXd MountDamping(const WingStructure& wing, const Eigen::VectorXd& node_y, const DofMap& dofs,
                             const Eigen::MatrixXd& Phi, const Eigen::VectorXd& omega) {
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(Phi.cols());
  for (int s = 0; s < static_cast<int>(wing.mounted_stores.size()); ++s) {
    const double c = MountDampingCoefficient(wing.mounted_stores[static_cast<std::size_t>(s)]);
    if (c == 0.0) continue;
    Eigen::RowVectorXd rel = Eigen::RowVectorXd::Zero(Phi.cols());
    for (const auto& [i, v] : MountRelativeDeflection(wing, node_y, dofs, s)) rel += v * Phi.row(i);
    zeta += (c * rel.array().square().transpose() / (2.0 * omega.array())).matrix();
  }
  return zeta;
}

}  // namespace aeromu::structure
