#include "core/structure/sensor_matrix.h"

namespace aeromu::structure {

Eigen::MatrixXd SensorMatrix(const WingStructure& wing, const ModalModel& model) {
  Eigen::MatrixXd c(wing.sensors.size(), model.Phi.cols());
  for (int j = 0; j < static_cast<int>(wing.sensors.size()); ++j) {
    const Sensor& s = wing.sensors[j];
    const Station sec = wing.SectionAt(s.y);
    const ModeShapeValues shape = model.ShapeAt(s.y);
    // Nose-up theta lowers points aft of the elastic axis.
    c.row(j) = (shape.w - (s.x - sec.elastic_axis * sec.chord) * shape.theta).transpose();
  }
  return c;
}

}  // namespace aeromu::structure
