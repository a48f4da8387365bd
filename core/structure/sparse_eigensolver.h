// Lowest eigenpairs of the symmetric-definite pencil K phi = lambda M phi
// (lambda = omega^2): shift-invert Lanczos (Spectra) over a CHOLMOD
// factorisation of K - sigma M, and a dense reference for small models.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "core/common/status.h"

namespace aeromu::structure {

struct EigenPairs {
  Eigen::VectorXd lambda;   ///< Ascending eigenvalues.
  Eigen::MatrixXd vectors;  ///< Columns M-normalised: v^T M v = 1.
};

struct EigenSolveOptions {
  int num_pairs = 6;        ///< Lowest pairs wanted.
  double tolerance = 1e-10; ///< Relative Ritz residual (Spectra).
  double shift = 0.0;       ///< sigma; 0 is valid for a clamped (K > 0) model.
  int max_restarts = 1000;
};

/// Shift-invert Lanczos with CHOLMOD. kNumericalIssue if K - sigma M or M is
/// not positive definite, kNotConverged if the Lanczos restarts run out,
/// kInvalidArgument for a pair count outside [1, n - 1].
StatusOr<EigenPairs> SolveLowestSparse(const Eigen::SparseMatrix<double>& K,
                                       const Eigen::SparseMatrix<double>& M, const EigenSolveOptions& options);

/// Dense generalised self-adjoint solver (Eigen, Cholesky of M); O(n^3), for
/// small models and as the reference of the sparse one. Pair count in [1, n].
StatusOr<EigenPairs> SolveLowestDense(const Eigen::SparseMatrix<double>& K,
                                      const Eigen::SparseMatrix<double>& M, const EigenSolveOptions& options);

}  // namespace aeromu::structure
