// Sensor matrix C of Eq. (2), y = C eta.
#pragma once

#include <Eigen/Dense>

#include "core/structure/modal_model.h"
#include "core/structure/wing_structure.h"

namespace aeromu::structure {

/// Row j: z at sensor j, z = w(y_j) - (x_j - x_ea(y_j)) theta(y_j), for every
/// mode of `model` (rigid chordwise section; the flap rotation is not added,
/// model-format.md). Needs model.node_y and model.Phi.
Eigen::MatrixXd SensorMatrix(const WingStructure& wing, const ModalModel& model);

}  // namespace aeromu::structure
