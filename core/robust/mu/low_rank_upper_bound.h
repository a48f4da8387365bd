// mu upper bound for a low-rank matrix M = U V (U: n x r, V: r x n, r << n) with
// n complex scalar 1 x 1 blocks -- the shape of the aeroelastic P11 in the
// minimal-rank LFT (P11 = Z Q^{-1} B has rank <= M, the number of modes).
// With D = diag(d_i) > 0:
//   sigma_max(D U V D^{-1})^2 = lambda_max(G H),  G = U^H D^2 U,  H = V D^{-2} V^H,
// both r x r (nonzero eigenvalues of A A^H equal those of (U^H D^2 U)(V D^{-2} V^H)),
// so every evaluation costs an r x r Hermitian eigenproblem instead of n x n.
// Gradient in x_i = log d_i, from the top eigenpair of S = L^H H L (G = L L^H),
// p = L x:  d lambda / d x_i = 2 [d_i^2 |u_i H p|^2 - lambda d_i^{-2} |v_i^H p|^2] / lambda.
// The bound is certified: it is recomputed from the returned d.
#pragma once

#include <optional>

#include <Eigen/Dense>

#include "core/common/status.h"

namespace aeromu::mu {

struct LowRankUpperBoundOptions {
  int max_iterations = 300;
  double relative_tolerance = 1e-9;  ///< Stop when an iteration improves lambda by less.
  std::optional<Eigen::VectorXd> initial_log_d;  ///< Warm start (size n).
};

struct LowRankUpperBoundResult {
  double bound = 0.0;      ///< sigma_max(D M D^{-1}) at the returned d (certified).
  Eigen::VectorXd log_d;   ///< x = log d; +inf-like (large) where row i of M vanishes.
  double unscaled = 0.0;   ///< sigma_max(M).
  int iterations = 0;
  int evaluations = 0;
};

/// kInvalidArgument for size mismatches or non-finite input.
StatusOr<LowRankUpperBoundResult> ComputeLowRankScalarUpperBound(const Eigen::MatrixXcd& U,
                                                                 const Eigen::MatrixXcd& V,
                                                                 const LowRankUpperBoundOptions& options = {});

}  // namespace aeromu::mu
