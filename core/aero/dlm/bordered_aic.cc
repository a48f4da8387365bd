#include "core/aero/dlm/bordered_aic.h"

namespace aeromu::dlm {

Eigen::MatrixXd BorderedInfluence::SteadyAic() const {
  const int N = n() + m();
  Eigen::MatrixXd D0(N, N);
  D0.topLeftCorner(n(), n()) = base->SteadyAic();
  D0.rightCols(m()) = border_cols.SteadyAic();
  D0.bottomLeftCorner(m(), n()) = border_rows.SteadyAic();
  return D0;
}

Lattice BaseLattice(const Lattice& lattice, int n) {
  Lattice base;
  base.boxes.assign(lattice.boxes.begin(), lattice.boxes.begin() + n);
  base.images = lattice.images;
  return base;
}

BorderedFactor::BorderedFactor(std::shared_ptr<const AicFactor> base, const BorderedInfluence& inf, double nu)
    : base_(std::move(base)) {
  const Eigen::MatrixXcd cols = inf.border_cols.Aic(nu);
  const int n = inf.n(), m = inf.m();
  Y_ = base_->solve(cols.topRows(n));
  Dpw_ = inf.border_rows.Aic(nu);
  S_.compute(cols.bottomRows(m) - Dpw_ * Y_);
}

Eigen::MatrixXcd BorderedFactor::solve(const Eigen::MatrixXcd& w) const {
  const Eigen::Index n = Y_.rows(), m = Y_.cols();
  const Eigen::MatrixXcd z = base_->solve(w.topRows(n));
  Eigen::MatrixXcd x(n + m, w.cols());
  x.bottomRows(m) = S_.solve(w.bottomRows(m) - Dpw_ * z);
  x.topRows(n) = z - Y_ * x.bottomRows(m);
  return x;
}

std::size_t BorderedFactor::bytes() const {
  return static_cast<std::size_t>(2 * Y_.size() + S_.matrixLU().size()) * sizeof(std::complex<double>);
}

}  // namespace aeromu::dlm
