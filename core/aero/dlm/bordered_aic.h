// The influence matrix of a lattice whose first n boxes are another lattice (the
// bare wing) and whose last m boxes border it (the end plate):
//   D = [ D_ww  D_wp ]     solved by the Schur complement S = D_pp - D_pw D_ww^-1 D_wp:
//       [ D_pw  D_pp ]     x_p = S^-1 (w_p - D_pw D_ww^-1 w_w),  x_w = D_ww^-1 w_w - Y x_p,
// with Y = D_ww^-1 D_wp. D_ww and its LU factors are the bare wing's, shared through
// the lattice cache, so a fit of the plate's height computes only the plate's rows
// and columns (2 n m + m^2 kernel pairs instead of (n + m)^2) and factorises an
// m x m matrix after n^2 m of triangular solves, instead of an (n + m)^3 LU. The
// result is the full solve's up to rounding (bordered_aic_test: 1e-10).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/dlm/influence.h"
#include "core/aero/dlm/lattice.h"

namespace aeromu::dlm {

using AicFactor = Eigen::PartialPivLU<Eigen::MatrixXcd>;
using SteadyAicFactor = Eigen::PartialPivLU<Eigen::MatrixXd>;

struct BorderedInfluence {
  std::vector<double> base_key;                // the base lattice's LatticeCache key
  std::shared_ptr<const InfluenceModel> base;  // D_ww: n x n
  InfluenceModel border_cols;                  // [D_wp; D_pp]: (n + m) x m
  InfluenceModel border_rows;                  // D_pw: m x n
  int n() const { return base->rows(); }
  int m() const { return border_cols.cols(); }
  /// The whole steady matrix D0, (n + m) x (n + m).
  Eigen::MatrixXd SteadyAic() const;
};

/// The lattice of the first n boxes of `lattice` (with its images).
Lattice BaseLattice(const Lattice& lattice, int n);

class BorderedFactor {
 public:
  /// `base` must be the LU factors of inf.base->Aic(nu).
  BorderedFactor(std::shared_ptr<const AicFactor> base, const BorderedInfluence& inf, double nu);
  /// D(nu)^-1 w for w of n + m rows.
  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& w) const;
  std::size_t bytes() const;

 private:
  std::shared_ptr<const AicFactor> base_;
  Eigen::MatrixXcd Y_;    // D_ww^-1 D_wp: n x m
  Eigen::MatrixXcd Dpw_;  // m x n
  AicFactor S_;           // m x m
};

}  // namespace aeromu::dlm
