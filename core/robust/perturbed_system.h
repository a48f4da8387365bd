// The uncertain model of Eq. (11) for one concrete perturbation: gamma~_mn of
// Eq. (8) re-assembled into A~, a~ through Eqs. (6)-(7). Independent of the LFT,
// it is how synthetic "measured" data are made and how the LFT is checked.
#pragma once

#include <Eigen/Dense>

#include "core/aeroelastic/aeroelastic_system.h"
#include "core/robust/uncertainty_model.h"

namespace aeromu::robust {

/// `delta` holds one value per uncertainty parameter (UncertaintyModel::num_parameters()).
StatusOr<aeroelastic::AeroelasticSystem> PerturbedSystem(const aeroelastic::AeroelasticSystem& nominal,
                                                         const UncertaintyModel& uncertainty,
                                                         const Eigen::VectorXcd& delta);

}  // namespace aeromu::robust
