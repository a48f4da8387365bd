// mu upper bound for a low-rank matrix M = U V (U: n x r, V: r x n, r << n) whose
// structure is repeated complex scalar blocks delta_j I_{s_j} -- the shape of the
// aeroelastic P11 in both LFT realisations (P11 = Z Q^{-1} B has rank <= M, the
// number of modes). For D = blkdiag(D_j) commuting with Delta, S_j = D_j^H D_j:
//   sigma_max(D U V D^{-1})^2 = lambda_max(G H),
//   G = sum_j U_j^H S_j U_j,  H = sum_j V_j S_j^{-1} V_j^H    (both r x r),
// (nonzero eigenvalues of A A^H equal those of (U^H D^H D U)(V D^{-1} D^{-H} V^H)),
// so every evaluation is an r x r Hermitian eigenproblem instead of n x n.
// With S_j = L_j L_j^H (L_j lower triangular, the full-D scaling of repeated
// scalars) and the top eigenpair of L_G^H H L_G (G = L_G L_G^H), p = L_G x:
//   d lambda = tr(Ghat_j dS_j),  Ghat_j = (a_j a_j^H - lambda b_j b_j^H) / lambda,
//   a_j = U_j H p,  b_j = S_j^{-1} V_j^H p,   d lambda / d L_j = 2 Ghat_j L_j.
// The bound is certified: recomputed at the returned D = blkdiag(L_j^H).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "core/common/status.h"

namespace aeromu::mu {

struct LowRankUpperBoundOptions {
  int max_iterations = 400;
  double relative_tolerance = 1e-9;  ///< Stop when an iteration improves lambda by less.
  /// Warm start: the previous result's parameters (same structure).
  std::optional<Eigen::VectorXd> initial_parameters;
};

struct LowRankUpperBoundResult {
  double bound = 0.0;          ///< sigma_max(D M D^{-1}) at the returned D (certified).
  std::vector<Eigen::MatrixXcd> L;  ///< L_j; D_j = L_j^H. Empty for blocks whose rows vanish.
  Eigen::VectorXd parameters;  ///< The optimiser's variables (for a warm start).
  double unscaled = 0.0;       ///< sigma_max(M).
  int iterations = 0;
  int evaluations = 0;
};

/// Blocks delta_j I_{s_j} in order, sizes summing to n (empty = n scalars).
/// kInvalidArgument for size mismatches or non-finite input.
StatusOr<LowRankUpperBoundResult> ComputeLowRankUpperBound(const Eigen::MatrixXcd& U,
                                                           const Eigen::MatrixXcd& V,
                                                           const std::vector<int>& block_sizes = {},
                                                           const LowRankUpperBoundOptions& options = {});

}  // namespace aeromu::mu
