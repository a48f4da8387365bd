// Modal analysis of the beam model and assembly of the modal model of
// Eqs. (1)-(2) (Borglund; docs/references.md, Beam element and modal model).
#include "core/structure/modal_analysis.h"

#include <cmath>
#include <string>

#include "core/common/format.h"
#include "core/structure/assembly.h"
#include "core/structure/flap_coupling.h"
#include "core/structure/mounted_store.h"
#include "core/structure/sensor_matrix.h"
#include "core/structure/sparse_eigensolver.h"

namespace aeromu::structure {
namespace {

// Deterministic sign of each mode: of the tip deflection w_n and the tip
// twist scaled to a length, (c_tip / 2) theta_n, the one larger in magnitude
// is made positive (bending modes tip-up, torsion modes tip nose-up). If the
// tip does not move at all, the largest |component| of the mode is made positive.
void FixSigns(const WingStructure& wing, Eigen::MatrixXd& phi) {
  const int n = 3 * wing.elements;  // tip node's [w, w', theta] end the nodal DOFs
  const double semichord = 0.5 * wing.SectionAt(wing.semispan).chord;
  for (Eigen::Index j = 0; j < phi.cols(); ++j) {
    const double w = phi(n - 3, j), t = semichord * phi(n - 1, j);
    double ref = std::abs(w) >= std::abs(t) ? w : t;
    if (std::abs(ref) <= 1e-12 * phi.col(j).cwiseAbs().maxCoeff()) {
      Eigen::Index i = 0;
      phi.col(j).cwiseAbs().maxCoeff(&i);
      ref = phi(i, j);
    }
    if (ref < 0.0) phi.col(j) = -phi.col(j);
  }
}

}  // namespace

Status ModalOptions::Validate() const {
  if (num_modes < 0) {
    return InvalidArgument("modal.num_modes = " + std::to_string(num_modes) + ": must be >= 0 (0: the wing's modes)");
  }
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    return InvalidValue("modal.tolerance", tolerance, "must be in (0, 1)");
  }
  return Status::Ok();
}

StatusOr<ModalModel> ComputeModalModel(const WingStructure& wing, const ModalOptions& options) {
  AEROMU_RETURN_IF_ERROR(wing.Validate());
  AEROMU_RETURN_IF_ERROR(options.Validate());
  const int num_modes = options.num_modes > 0 ? options.num_modes : wing.KeptModes();
  const BeamModel beam = AssembleBeamModel(wing);
  const int n = beam.num_dofs();
  if (num_modes > n) {
    return InvalidArgument("modal.num_modes = " + std::to_string(num_modes) + ": the model has only " +
                           std::to_string(n) + " free DOFs (3 * structure.elements, plus spring-held root rotations and mounted stores)");
  }

  EigenSolveOptions eig;
  eig.num_pairs = num_modes;
  eig.tolerance = options.tolerance;
  // Lanczos needs a Krylov space clearly larger than the pairs wanted.
  const bool dense = options.solver == EigenSolverKind::kDense ||
                     (options.solver == EigenSolverKind::kAuto && n <= 2 * num_modes + 20);
  AEROMU_ASSIGN_OR_RETURN(EigenPairs pairs, dense ? SolveLowestDense(beam.K, beam.M, eig)
                                                  : SolveLowestSparse(beam.K, beam.M, eig));
  // Each store's own mode, not the wing's next mode in its place (a stiff mount).
  if (options.num_modes == 0) KeepStoresOwnModes(wing, beam.node_y, beam.dofs, beam.K, beam.M, &pairs);
  if ((pairs.lambda.array() <= 0.0).any()) {
    return NumericalIssue("non-positive eigenvalue omega^2 = " + std::to_string(pairs.lambda.minCoeff()) +
                          ": K is not positive definite");
  }

  ModalModel model;
  model.node_y = beam.node_y;
  model.omega = pairs.lambda.cwiseSqrt();
  model.zeta.resize(num_modes);
  for (int j = 0; j < num_modes; ++j) model.zeta(j) = wing.ModalDamping(j);
  model.root_slope_free = beam.dofs.root_slope;
  model.root_twist_free = beam.dofs.root_twist;
  model.store_dofs = beam.dofs.stores;
  model.Phi = std::move(pairs.vectors);
  FixSigns(wing, model.Phi);
  if (model.store_dofs > 0) model.zeta += MountDamping(wing, model.node_y, beam.dofs, model.Phi, model.omega);
  // Eq. (1): the flap's inertial load on the modes, f = -Phi^T M_{s,delta}.
  model.f = -(model.Phi.transpose() * FlapInertiaColumn(wing, model.node_y));
  model.C = SensorMatrix(wing, model);
  for (const Sensor& s : wing.sensors) model.sensor_names.push_back(s.name);
  return model;
}

}  // namespace aeromu::structure
