#include "core/structure/mounted_store.h"

#include <algorithm>
#include <numbers>

#include <Eigen/Eigenvalues>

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

Eigen::RowVectorXd MountModalDeflection(const WingStructure& wing, const Eigen::VectorXd& node_y, const DofMap& dofs,
                                        int s, const Eigen::MatrixXd& Phi) {
  Eigen::RowVectorXd rel = Eigen::RowVectorXd::Zero(Phi.cols());
  for (const auto& [i, v] : MountRelativeDeflection(wing, node_y, dofs, s)) rel += v * Phi.row(i);
  return rel;
}

Eigen::VectorXd MountDamping(const WingStructure& wing, const Eigen::VectorXd& node_y, const DofMap& dofs,
                             const Eigen::MatrixXd& Phi, const Eigen::VectorXd& omega) {
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(Phi.cols());
  for (int s = 0; s < static_cast<int>(wing.mounted_stores.size()); ++s) {
    const double c = MountDampingCoefficient(wing.mounted_stores[static_cast<std::size_t>(s)]);
    if (c == 0.0) continue;
    const Eigen::RowVectorXd rel = MountModalDeflection(wing, node_y, dofs, s, Phi);
    zeta += (c * rel.array().square().transpose() / (2.0 * omega.array())).matrix();
  }
  return zeta;
}

void KeepStoresOwnModes(const WingStructure& wing, const Eigen::VectorXd& node_y, const DofMap& dofs,
                        const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                        EigenPairs* pairs) {
  const int stores = static_cast<int>(wing.mounted_stores.size());
  const int p = static_cast<int>(pairs->lambda.size());
  if (stores == 0 || p != wing.KeptModes()) return;
  std::vector<bool> claimed(static_cast<std::size_t>(p), false);
  std::vector<int> missing;  // the stores without their own mode among the pairs
  for (int s = 0; s < stores; ++s) {
    const double k = MountStiffness(wing.mounted_stores[static_cast<std::size_t>(s)]);
    const Eigen::RowVectorXd rel = MountModalDeflection(wing, node_y, dofs, s, pairs->vectors);
    int best = -1;
    double best_share = 0.25;
    for (int j = 0; j < p; ++j) {
      const double share = k * rel(j) * rel(j) / pairs->lambda(j);
      if (!claimed[static_cast<std::size_t>(j)] && share > best_share) {
        best = j;
        best_share = share;
      }
    }
    if (best >= 0)
      claimed[static_cast<std::size_t>(best)] = true;
    else
      missing.push_back(s);
  }
  if (missing.empty()) return;
  // Keep every store's own mode and the lowest wing.modes others.
  std::vector<int> kept;
  int wing_modes = 0;
  for (int j = 0; j < p; ++j)
    if (claimed[static_cast<std::size_t>(j)] || wing_modes++ < wing.modes) kept.push_back(j);
  const int n = static_cast<int>(K.rows());
  const int q = static_cast<int>(missing.size());
  Eigen::MatrixXd Phi(n, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t c = 0; c < kept.size(); ++c) Phi.col(static_cast<Eigen::Index>(c)) = pairs->vectors.col(kept[c]);
  // The missing stores' own DOFs z_s, the wing held: M-orthogonal to the modes kept.
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, q);
  for (int c = 0; c < q; ++c) E(dofs.StoreIndex(missing[static_cast<std::size_t>(c)]), c) = 1.0;
  E -= Phi * (Phi.transpose() * (M * E));
  const Eigen::MatrixXd Kr = E.transpose() * (K * E), Mr = E.transpose() * (M * E);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(Kr, Mr);  // ascending, V^T Mr V = I
  // A z_s inside the kept span leaves nothing to solve: the exact lowest modes stay.
  if (ritz.info() != Eigen::Success || !ritz.eigenvalues().allFinite() || !(ritz.eigenvalues().array() > 0.0).all())
    return;
  EigenPairs out;
  out.lambda.resize(p);
  out.vectors.resize(n, p);
  std::vector<std::pair<double, Eigen::VectorXd>> modes;
  for (std::size_t c = 0; c < kept.size(); ++c) modes.push_back({pairs->lambda(kept[c]), Phi.col(static_cast<Eigen::Index>(c))});
  for (int c = 0; c < q; ++c) modes.push_back({ritz.eigenvalues()(c), E * ritz.eigenvectors().col(c)});
  std::stable_sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int j = 0; j < p; ++j) {
    out.lambda(j) = modes[static_cast<std::size_t>(j)].first;
    out.vectors.col(j) = modes[static_cast<std::size_t>(j)].second;
  }
  *pairs = std::move(out);
}

}  // namespace aeromu::structure
