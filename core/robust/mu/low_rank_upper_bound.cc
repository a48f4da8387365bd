#include "core/robust/mu/low_rank_upper_bound.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

namespace aeromu::mu {
namespace {

using cd = std::complex<double>;

struct Eval {
  double lambda = 0.0;
  Eigen::VectorXd grad;
};

// lambda_max(G H) and its gradient in x over the active indices.
Eval Evaluate(const Eigen::MatrixXcd& U, const Eigen::MatrixXcd& V, const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  const int r = static_cast<int>(U.cols());
  Eigen::MatrixXcd G = Eigen::MatrixXcd::Zero(r, r), H = Eigen::MatrixXcd::Zero(r, r);
  Eigen::VectorXd d2(n);
  for (int i = 0; i < n; ++i) {
    d2(i) = std::exp(2.0 * x(i));
    G.noalias() += d2(i) * U.row(i).adjoint() * U.row(i);
    H.noalias() += (1.0 / d2(i)) * V.col(i) * V.col(i).adjoint();
  }
  // G is positive definite when U has full column rank (the caller ensures it).
  const Eigen::LLT<Eigen::MatrixXcd> llt(G);
  const Eigen::MatrixXcd L = llt.matrixL();
  const Eigen::MatrixXcd S = L.adjoint() * H * L;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(S);
  Eval e;
  e.lambda = es.eigenvalues()(r - 1);
  const Eigen::VectorXcd p = L * es.eigenvectors().col(r - 1);
  const Eigen::VectorXcd Hp = H * p;
  e.grad.resize(n);
  for (int i = 0; i < n; ++i) {
    const double a = std::norm(U.row(i).dot(Hp.conjugate()) );  // |u_i H p|^2 (row times column)
    const double b = std::norm(V.col(i).dot(p));                 // |v_i^H p|^2
    e.grad(i) = e.lambda > 0.0 ? 2.0 * (d2(i) * a - e.lambda * b / d2(i)) / e.lambda : 0.0;
  }
  return e;
}

}  // namespace

StatusOr<LowRankUpperBoundResult> ComputeLowRankScalarUpperBound(const Eigen::MatrixXcd& U_in,
                                                                 const Eigen::MatrixXcd& V_in,
                                                                 const LowRankUpperBoundOptions& options) {
  const int n = static_cast<int>(U_in.rows());
  if (V_in.cols() != n || V_in.rows() != U_in.cols())
    return InvalidArgument("low-rank mu: U is n x r and V must be r x n");
  if (!U_in.allFinite() || !V_in.allFinite()) return InvalidArgument("low-rank mu: U, V must be finite");
  LowRankUpperBoundResult out;
  // Rows of M that vanish (u_i = 0) do not constrain Delta_i: d_i -> infinity
  // removes column i as well. The active set keeps the rest.
  std::vector<int> active;
  for (int i = 0; i < n; ++i)
    if (U_in.row(i).squaredNorm() > 0.0) active.push_back(i);
  constexpr double kInactiveLogD = 40.0;  // d = e^40: column i scaled by 4e-18
  out.log_d = Eigen::VectorXd::Constant(n, kInactiveLogD);
  if (active.empty()) {
    out.bound = 0.0;
    return out;
  }
  const int na = static_cast<int>(active.size());
  // Compress U's columns to an orthonormal basis of its range (full column rank).
  Eigen::MatrixXcd Ua(na, U_in.cols()), Va(V_in.rows(), na);
  for (int a = 0; a < na; ++a) {
    Ua.row(a) = U_in.row(active[a]);
    Va.col(a) = V_in.col(active[a]);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXcd> qr(Ua.adjoint());  // range of U^H
  const int r = static_cast<int>(qr.rank());
  // U_a = (U_a W) W^H with W the first r columns of Q: M_a = (U_a W)(W^H V_a).
  const Eigen::MatrixXcd W = Eigen::MatrixXcd(qr.householderQ()).leftCols(r);
  const Eigen::MatrixXcd U = Ua * W;
  const Eigen::MatrixXcd V = W.adjoint() * Va;

  Eigen::VectorXd x = Eigen::VectorXd::Zero(na);
  if (options.initial_log_d && options.initial_log_d->size() == n)
    for (int a = 0; a < na; ++a) x(a) = std::clamp((*options.initial_log_d)(active[a]), -30.0, 30.0);
  out.unscaled = std::sqrt(std::max(0.0, Evaluate(U, V, Eigen::VectorXd::Zero(na)).lambda));
  Eval e = Evaluate(U, V, x);
  ++out.evaluations;
  // BFGS with Armijo backtracking (n is small: the dense inverse Hessian is cheap).
  Eigen::MatrixXd Hinv = Eigen::MatrixXd::Identity(na, na);
  for (int it = 0; it < options.max_iterations; ++it) {
    out.iterations = it + 1;
    Eigen::VectorXd dir = -Hinv * e.grad;
    if (dir.dot(e.grad) >= 0.0) {
      Hinv.setIdentity();
      dir = -e.grad;
    }
    double t = 1.0;
    Eval trial;
    Eigen::VectorXd x_new;
    bool accepted = false;
    for (int ls = 0; ls < 40; ++ls) {
      x_new = x + t * dir;
      trial = Evaluate(U, V, x_new);
      ++out.evaluations;
      if (trial.lambda <= e.lambda + 1e-4 * t * dir.dot(e.grad)) {
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    if (!accepted) break;
    const Eigen::VectorXd s = x_new - x, yv = trial.grad - e.grad;
    const double improvement = (e.lambda - trial.lambda) / e.lambda;
    x = x_new;
    e = trial;
    const double sy = s.dot(yv);
    if (sy > 1e-16) {
      const Eigen::VectorXd Hy = Hinv * yv;
      Hinv += ((sy + yv.dot(Hy)) / (sy * sy)) * (s * s.transpose()) - (Hy * s.transpose() + s * Hy.transpose()) / sy;
    }
    if (improvement < options.relative_tolerance || e.grad.norm() < 1e-12) break;
  }
  // Certificate: sigma_max(D M D^{-1}) at the returned d, through the exact r x r
  // identity (recomputed, not the optimiser's value).
  for (int a = 0; a < na; ++a) out.log_d(active[a]) = x(a);
  out.bound = std::sqrt(std::max(0.0, Evaluate(U, V, x).lambda));
  return out;
}

}  // namespace aeromu::mu
