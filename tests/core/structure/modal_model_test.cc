// ModalModel::ShapeAt: interpolation with the element shape functions.
#include "core/structure/modal_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace aeromu::structure {
namespace {

// Two elements on [0, 2]; one "mode" that is a pure rigid-like field
// w = y^2 (w' = 2y), theta = 0.5 y. Cubic Hermite reproduces a quadratic
// exactly and linear theta reproduces a linear field (exact to round-off).
TEST(ModalModelTest, ShapeAtReproducesPolynomialFields) {
  ModalModel model;
  model.node_y = Eigen::Vector3d(0.0, 1.0, 2.0);
  model.omega = Eigen::VectorXd::Ones(1);
  model.Phi = Eigen::MatrixXd::Zero(6, 1);
  for (int i = 1; i <= 2; ++i) {
    const double y = model.node_y(i);
    model.Phi(3 * (i - 1) + 0, 0) = y * y;
    model.Phi(3 * (i - 1) + 1, 0) = 2.0 * y;
    model.Phi(3 * (i - 1) + 2, 0) = 0.5 * y;
  }
  for (double y : {0.0, 0.3, 1.0, 1.7, 2.0}) {
    const ModeShapeValues s = model.ShapeAt(y);
    ASSERT_EQ(s.w.size(), 1);
    EXPECT_NEAR(s.w(0), y * y, 1e-14) << y;
    EXPECT_NEAR(s.theta(0), 0.5 * y, 1e-14) << y;
  }
}

}  // namespace
}  // namespace aeromu::structure
