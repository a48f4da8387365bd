// Reissner-type unsteady lifting line for a slender cantilever wing (Eqs. (5)-(7)).
// The spanwise circulation of every aerodynamic mode m (vibration modes and the
// flap mode) is a truncated Fourier series, Eq. (5),
//   Gamma_m(y, k) = u sum_{n=1..N} gamma_mn(k) phi_n(y),
//   phi_n(y) = sin((2n-1) theta), y = L cos(theta), theta in [0, pi/2],
// so phi_n(L) = 0 and phi_1 = sqrt(1 - y^2/L^2) is the elliptic loading; the wing
// root is a reflection plane. The series is collocated at N stations for each k.
// A tip end plate (options.end_plate_height) adds a constant term gamma_{m,N+1}, the
// circulation the plate lets the tip keep (end_plate.h, docs/end-plates.md).
// See docs/lifting-line.md for the kernel and why.
#pragma once

#include "core/aero/aero_settings.h"
#include "core/aero/generalized_forces.h"
#include "core/common/status.h"
#include "core/structure/modal_model.h"
#include "core/structure/wing_structure.h"

namespace aeromu::aero {

struct LiftingLineOptions {
  int terms = 7;  ///< N in Eq. (5).
  WakeKernel kernel = WakeKernel::kOscillatingTrailing;
  bool induced_apparent_mass = false;  ///< See AeroSettings.
  int quadrature_points = 64;          ///< Gauss points per sub-interval of the downwash integral.
  /// Tip end plate height [m] (end_plate.h); > 0 adds the constant tip term N + 1.
  double end_plate_height = 0.0;
  Status Validate() const;
  /// Columns of gamma: N, plus one with an end plate.
  int CirculationTerms() const { return terms + (end_plate_height > 0.0 ? 1 : 0); }
};

class LiftingLineOperatorCache;  // lifting_line_operator_cache.h

/// gamma_mn(k), A0(k), a0(k) and V(k) (hence A_mn, a_n) at reference reduced
/// frequency k = omega b_ref / u >= 0, per dynamic pressure. The mode-independent
/// part (lifting_line_operator.h) is taken from `operators` when given (made and
/// added on a miss); the result is the same bit for bit.
StatusOr<CirculationDecomposition> ComputeLiftingLine(const structure::WingStructure& wing,
                                                      const structure::ModalModel& modal,
                                                      double b_ref,
                                                      double k,
                                                      const LiftingLineOptions& options,
                                                      LiftingLineOperatorCache* operators = nullptr);

}  // namespace aeromu::aero
