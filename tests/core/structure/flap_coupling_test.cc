// Flap inertial coupling M_{s,delta} and f = -Phi^T M_{s,delta} of Eq. (1).
#include "core/structure/flap_coupling.h"

#include <gtest/gtest.h>

#include "core/structure/assembly.h"
#include "core/structure/modal_analysis.h"
#include "tests/core/structure/test_wings.h"

namespace aeromu::structure {
namespace {

using testing::GolandWing;
using testing::UniformWing;

// A flap whose centre of mass sits on the hinge and has no pitch inertia
// (d_f = 0, I_f = 0) exerts no inertial load when it rotates: f = 0 exactly.
TEST(FlapCouplingTest, MassOnHingeWithoutInertiaGivesZero) {
  WingStructure wing = GolandWing(20, 4);
  wing.flap = Flap{1.0, 5.0, 0.8, 3.0, 0.8, 0.0};
  auto model = ComputeModalModel(wing);
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_EQ(model->f.size(), 4);
  EXPECT_EQ(model->f.cwiseAbs().maxCoeff(), 0.0);
  wing.flap.reset();  // no flap: zero vector of the right size
  model = ComputeModalModel(wing);
  ASSERT_TRUE(model.ok());
  ASSERT_EQ(model->f.size(), 4);
  EXPECT_EQ(model->f.cwiseAbs().maxCoeff(), 0.0);
}

// One element [0, L], flap on [L/4, 3L/4], uniform chord. Hand integration of
// the shape functions over xi in [1/4, 3/4]: int N_3 = L/4, int N_4 = -11 L^2/192,
// int xi = L/4 (theta at the tip node). Entries: w: -m_f d_f, theta:
// m_f (x_cf - x_ea) d_f + I_f. Tolerance 1e-12 (round-off).
TEST(FlapCouplingTest, SingleElementMatchesHandIntegration) {
  const double L = 2.0, c = 0.5, ea = 0.4, hinge = 0.7, m_f = 1.5;
  WingStructure wing = UniformWing(L, Station{0, c, ea, 0.45, 10, 1, 1e3, 1e3}, 1, 3);
  wing.flap = Flap{L / 4, 3 * L / 4, hinge, m_f, std::nullopt, std::nullopt};
  const Eigen::VectorXd col = FlapInertiaColumn(wing, UniformMesh(L, 1));
  const double x_h = hinge * c, cf = c - x_h, x_cf = x_h + cf / 2;  // defaults: mid flap chord,
  const double i_f = m_f * cf * cf / 12.0;                          // uniform plate inertia
  const double d_f = x_cf - x_h;
  const double mw = -m_f * d_f, mt = m_f * (x_cf - ea * c) * d_f + i_f;
  ASSERT_EQ(col.size(), 3);
  EXPECT_NEAR(col(0), mw * L / 4, 1e-12);
  EXPECT_NEAR(col(1), mw * (-11.0 * L * L / 192.0), 1e-12);
  EXPECT_NEAR(col(2), mt * L / 4, 1e-12);

  auto model = ComputeModalModel(wing);  // f is the modal projection, sign included
  ASSERT_TRUE(model.ok()) << model.status();
  EXPECT_LT((model->f + model->Phi.transpose() * col).cwiseAbs().maxCoeff(), 1e-12);
}

// Thought experiment: hinge on the elastic axis and all the section's mass on
// the "flap" (hinge = elastic_axis = 0, full chord). Then the flap rotation
// delta moves every point exactly as a uniform twist theta = delta does
// (z = w - (x - x_ea) theta - (x - x_h) delta), so M_{s,delta} = M e_theta with
// e_theta a uniform unit twist. The clamped root cannot twist, so the flap
// starts at node 1 and only the rows of nodes 2..n (whose elements all lie
// under the flap and see theta = 1 on both ends) are compared.
// Tolerance 1e-12 relative.
TEST(FlapCouplingTest, FlapAboutElasticAxisActsAsTwist) {
  const double L = 3.0, c = 0.8, m = 4.0, x_cf = 0.55, i_f = 0.02;
  const double inertia = m * (x_cf * c) * (x_cf * c) + i_f;  // about the elastic axis at x = 0
  const int n = 7;
  WingStructure wing = UniformWing(L, Station{0, c, 0.0, x_cf, m, inertia, 1e3, 1e3}, n, 4);
  // flap.mass is one value per span, so mass and chord stay uniform; a
  // stiffness kink at y = 1.1 (inside element 2) still splits the quadrature.
  Station mid = wing.stations[0];
  mid.y = 1.1;
  mid.EI = 2e3;
  wing.stations.insert(wing.stations.begin() + 1, mid);
  wing.flap = Flap{L / n, L, 0.0, m, x_cf, i_f};
  const BeamModel beam = AssembleBeamModel(wing);
  Eigen::VectorXd e_theta = Eigen::VectorXd::Zero(beam.num_dofs());
  for (int i = 0; i < n; ++i) e_theta(3 * i + 2) = 1.0;
  const Eigen::VectorXd expected = (beam.M * e_theta).tail(3 * n - 3);
  const Eigen::VectorXd col = FlapInertiaColumn(wing, beam.node_y).tail(3 * n - 3);
  EXPECT_LT((col - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace aeromu::structure
