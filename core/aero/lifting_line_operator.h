// The mode-independent part of the lifting line at one reduced frequency k
// (docs/lifting-line.md §4). In Eqs. (5)-(7) the modes enter only through the
// upwash right-hand sides Q_m/u at the collocation stations and through the
// projections [w_i theta_i] of the section loads; the collocation matrix
// phi_n + G D_n (with its trailing-wake kernel J and its LU), the upwash rows
// s(k_loc), and Abar_nc, r C/(2 pi b g) and D_n at the load quadrature points
// depend on the planform, b_ref, k and the options only. They are computed once
// here and reused for any modal model on the same structural mesh (node_y):
//   ComputeLiftingLine(wing, modal, ...) == LiftingLineOperator::Create(...)->Apply(modal, ...)
// bit for bit (the same floating-point operations in the same order).
// Immutable after Create, so one instance may be shared between threads.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/generalized_forces.h"
#include "core/aero/lifting_line.h"
#include "core/aero/lifting_line_solver.h"
#include "core/aero/theodorsen.h"
#include "core/common/status.h"
#include "core/structure/modal_model.h"
#include "core/structure/wing_structure.h"

namespace aeromu::aero {

/// What the operator is a function of, sampled from the wing: the section
/// geometry b [m], a, c at the collocation stations and at the load quadrature
/// points (FE elements of node_y split at the flap ends, 8 Gauss points each, in theta).
struct LiftingLineSampling {
  double semispan = 0.0;  ///< L [m]
  double b_ref = 0.0;     ///< [m]
  double k = 0.0;         ///< reference reduced frequency
  LiftingLineOptions options;
  Eigen::VectorXd node_y;  ///< FE nodes [m] (their elements, split at the flap ends, carry the load quadrature)
  std::vector<double> station_theta;  ///< collocation theta_j (midpoint rule)
  std::vector<SectionGeometry> station_section;
  std::vector<double> load_theta;   ///< quadrature theta_q
  std::vector<double> load_weight;  ///< Gauss weight times dy/dtheta = L sin theta [m]
  std::vector<SectionGeometry> load_section;

  /// The sampling of ComputeLiftingLine; node_y ascending from 0 to L (checked by the caller).
  static StatusOr<LiftingLineSampling> Of(const structure::WingStructure& wing, const Eigen::VectorXd& node_y,
                                          double b_ref, double k, const LiftingLineOptions& options);
  /// Every input as raw bytes: equal keys give bit-identical operators (the cache key).
  std::string Key() const;
  /// Key() without the end plate's height (only whether there is a plate): the
  /// inputs of the plate-independent part, which a fit of the height can share.
  std::string WingKey() const;
};

class LiftingLineOperator {
 public:
  /// `same_wing` (optional): an operator whose sampling differs at most in the end
  /// plate's height (same WingKey); its plate-independent part (the sines' wake
  /// kernel, the section loads) is shared instead of recomputed.
  static StatusOr<LiftingLineOperator> Create(const LiftingLineSampling& sampling,
                                              const LiftingLineOperator* same_wing = nullptr);

  /// gamma, A0, a0, V for the modes `modal` with flap effectiveness eta and its
  /// convective lag [flap chords] (theodorsen.h: FlapEffectiveness; eta = 1:
  /// Theodorsen's flap). InvalidArgument unless modal.node_y is the sampling's mesh.
  StatusOr<CirculationDecomposition> Apply(const structure::ModalModel& modal, double flap_effectiveness = 1.0,
                                           double flap_effectiveness_lag = 0.0) const;

  const LiftingLineSampling& sampling() const { return sampling_; }
  std::size_t MemoryBytes() const;  ///< Approximate heap use, for the cache bound.

 private:
  struct WingPart;  // what does not depend on the end plate's height

  LiftingLineSampling sampling_;
  std::shared_ptr<const WingPart> wing_;
  lifting_line::SpanwiseSolver solver_;  // collocation LU, with the plate's wake
  Eigen::MatrixXcd Dq_;  // Q x N induced downwash at the load points (induced apparent mass only)
};

}  // namespace aeromu::aero
