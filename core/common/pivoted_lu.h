// LU with partial pivoting of a small complex matrix, solved at many frequencies.
//
// Eigen's PartialPivLU::compute also takes the matrix's L1 norm for rcond(): one
// complex |.| (a hypot) per entry, a third of the cost of a 5 x 5 factorisation, which
// the FRF loops never read. This runs the same factorisation (Eigen's own
// partial_lu_inplace, which compute() calls) and the same solves as
// PartialPivLU::solve and ::inverse, so the results are the same bits; only the norm
// is left out. Eigen 3.4's internal function, checked against PartialPivLU in
// tests/core/common/pivoted_lu_test.cc.
#pragma once

#include <Eigen/Dense>

namespace aeromu {

class PivotedLu {
 public:
  explicit PivotedLu(Eigen::Index n = 0) : lu_(n, n), p_(n) {}

  /// Factorises the square `a` (P a = L U).
  void Compute(const Eigen::MatrixXcd& a) {
    lu_ = a;
    p_.resize(a.rows());
    Eigen::Transpositions<Eigen::Dynamic>::StorageIndex swaps = 0;
    Eigen::internal::partial_lu_inplace(lu_, p_, swaps);
  }

  /// x = a^-1 b, as PartialPivLU::solve: x = P b, then L and U in place.
  template <typename Rhs, typename Dst>
  void Solve(const Rhs& b, Dst* x) const {
    *x = p_ * b;
    lu_.triangularView<Eigen::UnitLower>().solveInPlace(*x);
    lu_.triangularView<Eigen::Upper>().solveInPlace(*x);
  }

  /// a^-1, as PartialPivLU::inverse (the solve of the identity).
  void Inverse(Eigen::MatrixXcd* x) const {
    Solve(Eigen::MatrixXcd::Identity(lu_.rows(), lu_.cols()), x);
  }

 private:
  Eigen::MatrixXcd lu_;
  Eigen::Transpositions<Eigen::Dynamic> p_;
};

}  // namespace aeromu
