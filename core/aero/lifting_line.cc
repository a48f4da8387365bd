#include "core/aero/lifting_line.h"

#include <cmath>
#include <memory>

#include "core/aero/lifting_line_operator.h"
#include "core/aero/lifting_line_operator_cache.h"
#include "core/common/format.h"

namespace aeromu::aero {
namespace {

Status Bad(const std::string& key, double value, const char* why) { return InvalidValue(key, value, why); }

}  // namespace

Status LiftingLineOptions::Validate() const {
  if (terms < 1 || terms > 64) return Bad("LiftingLineOptions.terms", terms, "must be in [1, 64]");
  if (kernel != WakeKernel::kPseudoSteady && kernel != WakeKernel::kOscillatingTrailing)
    return Bad("LiftingLineOptions.kernel", static_cast<int>(kernel), "unknown wake kernel");
  if (quadrature_points < 4 || quadrature_points > 1024)
    return Bad("LiftingLineOptions.quadrature_points", quadrature_points, "must be in [4, 1024]");
  if (!(std::isfinite(end_plate_height) && end_plate_height >= 0.0))
    return Bad("aero.end_plate_height", end_plate_height, "must be >= 0");
  return Status::Ok();
}

StatusOr<CirculationDecomposition> ComputeLiftingLine(const structure::WingStructure& wing,
                                                      const structure::ModalModel& modal,
                                                      double b_ref, double k,
                                                      const LiftingLineOptions& options,
                                                      LiftingLineOperatorCache* operators) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (!(std::isfinite(b_ref) && b_ref > 0.0)) return Bad("b_ref", b_ref, "must be > 0");
  if (!(std::isfinite(k) && k >= 0.0)) return Bad("k", k, "must be >= 0");
  const double L = wing.semispan;
  if (!(std::isfinite(L) && L > 0.0)) return Bad("structure.semispan", L, "must be > 0");
  const int M = modal.num_modes();
  const int nodes = static_cast<int>(modal.node_y.size());
  if (M < 1) return Bad("modal.omega.size()", M, "must be >= 1");
  if (nodes < 2) return Bad("modal.node_y.size()", nodes, "must be >= 2");
  if (modal.Phi.rows() != modal.Dofs().size() || modal.Phi.cols() != M)
    return Bad("modal.Phi.rows()", modal.Phi.rows(),
               "must be 3 (nodes - 1) (plus spring-held root rotations) with one column per mode");
  if (std::abs(modal.node_y(0)) > 1e-9 * L || std::abs(modal.node_y(nodes - 1) - L) > 1e-9 * L)
    return Bad("modal.node_y.back()", modal.node_y(nodes - 1),
               "the nodes must run from the root y = 0 to the tip y = structure.semispan");
  for (int i = 1; i < nodes; ++i)
    if (!(modal.node_y(i) > modal.node_y(i - 1)))
      return Bad("modal.node_y[" + std::to_string(i) + "]", modal.node_y(i), "must be ascending");

  AEROMU_ASSIGN_OR_RETURN(const LiftingLineSampling sampling,
                          LiftingLineSampling::Of(wing, modal.node_y, b_ref, k, options));
  std::shared_ptr<const LiftingLineOperator> op;
  if (operators) {
    AEROMU_ASSIGN_OR_RETURN(op, operators->GetOrCreate(sampling));
  } else {
    AEROMU_ASSIGN_OR_RETURN(LiftingLineOperator made, LiftingLineOperator::Create(sampling));
    op = std::make_shared<const LiftingLineOperator>(std::move(made));
  }
  if (wing.flap) return op->Apply(modal, wing.flap->effectiveness, wing.flap->effectiveness_lag);
  return op->Apply(modal);
}

}  // namespace aeromu::aero
