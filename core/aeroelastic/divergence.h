// Static (zero-frequency) divergence: the lowest dynamic pressure at which the
// steady aeroelastic stiffness Omega^2 - q A(0) of Eq. (1) becomes singular.
// The p-k tracker follows oscillatory roots; a divergence root is real and can
// appear apart from them, so it is found here directly.
#pragma once

#include <optional>

#include "core/aeroelastic/aeroelastic_system.h"

namespace aeromu::aeroelastic {

struct DivergenceResult {
  std::optional<double> speed_m_s;  ///< Lowest divergence speed; empty if none.
  std::optional<double> q_Pa;       ///< Its dynamic pressure [Pa].
};

/// Solves Omega^2 eta = q Re A(0) eta for the smallest real q > 0 (A(0) is real).
StatusOr<DivergenceResult> SolveDivergence(const AeroelasticSystem& system);

}  // namespace aeromu::aeroelastic
