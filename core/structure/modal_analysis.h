// In-vacuum modal analysis of the beam model: K phi = omega^2 M phi, solved by
// shift-invert Lanczos on the sparse FE matrices (CHOLMOD factorisation), and the
// modal model of Eqs. (1)-(2) (mass-normalised modes, f, C).
#pragma once

#include "core/common/status.h"
#include "core/structure/modal_model.h"
#include "core/structure/wing_structure.h"

namespace aeromu::structure {

/// Which eigensolver ComputeModalModel uses.
enum class EigenSolverKind {
  kAuto,    ///< Sparse shift-invert Lanczos unless the model is too small for it.
  kSparse,  ///< Always the CHOLMOD + Spectra shift-invert Lanczos.
  kDense,   ///< Dense generalised eigensolver, O(n^3): small models, reference.
};

struct ModalOptions {
  int num_modes = 0;         ///< Modes to keep; 0 takes WingStructure::KeptModes(): the wing's modes plus each store's own (KeepStoresOwnModes), > 0 the lowest this many.
  double tolerance = 1e-10;  ///< Relative eigen-residual of the Lanczos solve.
  EigenSolverKind solver = EigenSolverKind::kAuto;
  Status Validate() const;
};

/// Assembles the beam FE model of `wing`, solves for the lowest modes and builds
/// the modal model. Mode signs are fixed deterministically: of the tip deflection
/// w_tip and the tip twist as a length, (c_tip / 2) theta_tip, the larger in
/// magnitude is positive (bending modes tip up, torsion modes tip nose up). Fails with kInvalidArgument (wing.Validate()), kNumericalIssue
/// (K or M not positive definite), kNotConverged.
StatusOr<ModalModel> ComputeModalModel(const WingStructure& wing, const ModalOptions& options = {});

}  // namespace aeromu::structure
