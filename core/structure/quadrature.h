// Gauss-Legendre quadrature over a span interval, split at the stations inside
// it: properties are linear between stations (model-format.md), so every
// integrand of the beam model is a polynomial on each piece and a 4-point rule
// (exact to degree 7) integrates it exactly.
#pragma once

#include <vector>

#include "core/structure/wing_structure.h"

namespace aeromu::structure {

struct QuadraturePoint {
  double y = 0.0;       ///< [m]
  double weight = 0.0;  ///< [m]
};

/// Points and weights on [a, b] (a < b), 4 per piece between the station
/// positions that fall strictly inside (a, b).
std::vector<QuadraturePoint> SpanQuadrature(const std::vector<Station>& stations, double a, double b);

}  // namespace aeromu::structure
