// Global assembly: sizes, clamping, and exact placement of point masses.
#include "core/structure/assembly.h"

#include <gtest/gtest.h>

#include "tests/core/structure/test_wings.h"

namespace aeromu::structure {
namespace {

using testing::UniformWing;

// Nodal vector of the fields w = a y^2 (w' = 2 a y) and theta = b y, which the
// Hermite / linear shape functions reproduce exactly at every y.
Eigen::VectorXd QuadraticField(const Eigen::VectorXd& node_y, double a, double b) {
  const int n = static_cast<int>(node_y.size()) - 1;
  Eigen::VectorXd v(3 * n);
  for (int i = 1; i <= n; ++i) {
    const double y = node_y(i);
    v.segment<3>(3 * (i - 1)) << a * y * y, 2 * a * y, b * y;
  }
  return v;
}

TEST(AssemblyTest, SizesAndSymmetry) {
  const WingStructure wing = testing::GolandWing(12, 3);
  const BeamModel beam = AssembleBeamModel(wing);
  EXPECT_EQ(beam.num_dofs(), 36);
  EXPECT_EQ(beam.node_y.size(), 13);
  const Eigen::MatrixXd k(beam.K), m(beam.M);
  EXPECT_LT((k - k.transpose()).cwiseAbs().maxCoeff(), 1e-9 * k.cwiseAbs().maxCoeff());
  EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-12 * m.cwiseAbs().maxCoeff());
  // Banded: element coupling reaches at most the next node (5 DOFs away).
  for (int j = 0; j < beam.K.outerSize(); ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(beam.K, j); it; ++it) EXPECT_LE(std::abs(it.row() - j), 5);
  }
}

// A point mass m (pitch inertia I) at (y_p, x_p) between nodes adds exactly its
// kinetic energy m (w - d theta)^2 + I theta^2 at y_p, d = x_p - x_ea, for any
// field the shape functions represent exactly (here w = a y^2, theta = b y).
// Reference: the analytic field values; tolerance 1e-12 relative.
TEST(AssemblyTest, PointMassIsPlacedAtItsExactPosition) {
  const double L = 2.0, c = 0.4, ea = 0.25;
  WingStructure bare = UniformWing(L, Station{0, c, ea, 0.3, 1.0, 0.1, 10, 10}, 5, 3);
  WingStructure loaded = bare;
  const PointMass pm{0.73, 0.3, 0.5, 0.02};  // y = 0.73: inside element 1 (0.4..0.8), not at a node
  loaded.point_masses = {pm};
  const BeamModel b0 = AssembleBeamModel(bare), b1 = AssembleBeamModel(loaded);
  const double a = 0.7, bt = -1.3;
  const Eigen::VectorXd v = QuadraticField(b0.node_y, a, bt);
  const double added = v.dot((b1.M - b0.M) * v);
  const double w = a * pm.y * pm.y, theta = bt * pm.y, d = pm.x - ea * c;
  const double expected = pm.mass * (w - d * theta) * (w - d * theta) + pm.inertia * theta * theta;
  EXPECT_NEAR(added, expected, 1e-12 * expected);
  // Stiffness is untouched.
  EXPECT_EQ((Eigen::MatrixXd(b1.K) - Eigen::MatrixXd(b0.K)).cwiseAbs().maxCoeff(), 0.0);
}

// The same mass at the clamped root adds nothing.
TEST(AssemblyTest, PointMassAtRootIsClamped) {
  WingStructure bare = UniformWing(1.0, Station{0, 0.4, 0.25, 0.3, 1.0, 0.1, 10, 10}, 4, 3);
  WingStructure loaded = bare;
  loaded.point_masses = {{0.0, 0.3, 5.0, 1.0}};
  EXPECT_EQ((Eigen::MatrixXd(AssembleBeamModel(loaded).M) - Eigen::MatrixXd(AssembleBeamModel(bare).M))
                .cwiseAbs()
                .maxCoeff(),
            0.0);
}

}  // namespace
}  // namespace aeromu::structure
