#include "core/structure/assembly.h"

#include <vector>

#include "core/structure/beam_element.h"
#include "core/structure/mounted_store.h"
#include "core/structure/shape_functions.h"

namespace aeromu::structure {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

void Scatter(const DofMap& dofs, int element, const Matrix6d& a, Triplets& out) {
  for (int i = 0; i < 6; ++i) {
    const int gi = dofs.Index(element, i);
    if (gi < 0) continue;  // clamped root
    for (int j = 0; j < 6; ++j) {
      const int gj = dofs.Index(element, j);
      if (gj >= 0 && a(i, j) != 0.0) out.emplace_back(gi, gj, a(i, j));
    }
  }
}

// A mass m at (y, x), d = x - x_ea: z = w - d theta, so the kinetic energy
// (m z'^2 + I theta'^2)/2 gives m on w-w, -m d on w-theta, m d^2 + I on
// theta-theta, with w and theta interpolated at y by the element shape functions.
Matrix6d PointMassMatrix(const PointMass& pm, double x_ea, const ElementInterpolation& n) {
  const Eigen::Matrix<double, 1, 6> z = n.w - (pm.x - x_ea) * n.theta;
  return pm.mass * z.transpose() * z + pm.inertia * n.theta.transpose() * n.theta;
}

}  // namespace

DofMap DofMapFor(const WingStructure& wing, int elements) {
  DofMap d;
  d.elements = elements;
  d.root_slope = wing.root_bending_stiffness.has_value();
  d.root_twist = wing.root_torsion_stiffness.has_value();
  d.stores = static_cast<int>(wing.mounted_stores.size());
  return d;
}

Eigen::VectorXd UniformMesh(double semispan, int elements) {
  Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(elements + 1, 0.0, semispan);
  y(elements) = semispan;  // exact tip
  return y;
}

BeamModel AssembleBeamModel(const WingStructure& wing) {
  BeamModel model;
  const int n = wing.elements;
  model.node_y = UniformMesh(wing.semispan, n);
  model.dofs = DofMapFor(wing, n);
  const int ndof = model.dofs.size();
  Triplets k_triplets, m_triplets;
  k_triplets.reserve(36 * n + 2);
  m_triplets.reserve(36 * (n + wing.point_masses.size()));
  for (int e = 0; e < n; ++e) {
    const BeamElementMatrices em = ComputeBeamElement(wing, model.node_y(e), model.node_y(e + 1));
    Scatter(model.dofs, e, em.K, k_triplets);
    Scatter(model.dofs, e, em.M, m_triplets);
  }
  // Root springs: moment k_b w'(0) and torque k_t theta(0) resist the root rotations,
  // the strain energy (k_b w'(0)^2 + k_t theta(0)^2) / 2.
  if (model.dofs.root_slope) {
    const int i = model.dofs.RootSlopeIndex();
    k_triplets.emplace_back(i, i, *wing.root_bending_stiffness);
  }
  if (model.dofs.root_twist) {
    const int i = model.dofs.RootTwistIndex();
    k_triplets.emplace_back(i, i, *wing.root_torsion_stiffness);
  }
  for (const PointMass& pm : wing.point_masses) {
    const ElementPoint p = LocateOnMesh(model.node_y, pm.y);
    const Station s = wing.SectionAt(pm.y);
    Scatter(model.dofs, p.element, PointMassMatrix(pm, s.elastic_axis * s.chord, InterpolationAt(p.xi, p.length)),
            m_triplets);
  }
  // Mounted stores: the mass on its own DOF, the mount's strain energy k (d^T q)^2 / 2.
  for (int i = 0; i < model.dofs.stores; ++i) {
    const MountedStore& st = wing.mounted_stores[static_cast<std::size_t>(i)];
    const int zs = model.dofs.StoreIndex(i);
    m_triplets.emplace_back(zs, zs, st.mass);
    const double k = MountStiffness(st);
    const auto d = MountRelativeDeflection(wing, model.node_y, model.dofs, i);
    for (const auto& [a, da] : d)
      for (const auto& [b, db] : d) k_triplets.emplace_back(a, b, k * da * db);
  }
  model.K.resize(ndof, ndof);
  model.M.resize(ndof, ndof);
  model.K.setFromTriplets(k_triplets.begin(), k_triplets.end());  // sums duplicates
  model.M.setFromTriplets(m_triplets.begin(), m_triplets.end());
  return model;
}

}  // namespace aeromu::structure
