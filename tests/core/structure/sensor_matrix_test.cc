// Sensor matrix C of Eq. (2).
#include "core/structure/modal_analysis.h"

#include <gtest/gtest.h>

#include "tests/core/structure/test_wings.h"

namespace aeromu::structure {
namespace {

using testing::GolandWing;

// z = w - (x - x_ea) theta (model-format.md, rigid chordwise section).
// Tolerances: round-off (1e-12 relative to the mode amplitude).
TEST(SensorMatrixTest, ElasticAxisSensorReadsDeflectionAndTwistSign) {
  WingStructure wing = GolandWing(20, 4);
  const double c = 1.8288, x_ea = 0.33 * c;
  wing.sensors = {{"ea", 4.3, x_ea}, {"le", 6.096, 0.0}, {"te", 6.096, c}, {"root", 0.0, 0.1}};
  auto model = ComputeModalModel(wing);
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_EQ(model->C.rows(), 4);
  ASSERT_EQ(model->C.cols(), 4);
  EXPECT_EQ(model->sensor_names, (std::vector<std::string>{"ea", "le", "te", "root"}));
  const double scale = model->Phi.cwiseAbs().maxCoeff();
  const ModeShapeValues at_ea = model->ShapeAt(4.3);
  EXPECT_LT((model->C.row(0).transpose() - at_ea.w).cwiseAbs().maxCoeff(), 1e-12 * scale);
  // Leading edge (ahead of the elastic axis): nose-up twist raises it.
  const ModeShapeValues tip = model->ShapeAt(6.096);
  EXPECT_LT((model->C.row(1).transpose() - (tip.w + x_ea * tip.theta)).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LT((model->C.row(2).transpose() - (tip.w - (c - x_ea) * tip.theta)).cwiseAbs().maxCoeff(),
            1e-12 * scale);
  // Mode 2 of Goland is the first torsion mode, tip nose-up by the sign
  // convention: the LE sensor moves up more than the TE sensor.
  EXPECT_GT(tip.theta(1), 0.0);
  EXPECT_GT(model->C(1, 1), model->C(2, 1));
  // The clamped root does not move.
  EXPECT_EQ(model->C.row(3).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace aeromu::structure
