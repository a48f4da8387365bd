#include "core/aeroelastic/divergence.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace aeromu::aeroelastic {

StatusOr<DivergenceResult> SolveDivergence(const AeroelasticSystem& system) {
  AEROMU_ASSIGN_OR_RETURN(const aero::GeneralizedForces G, system.aero(0.0));
  // Omega^-2 A(0) eta = (1/q) eta: the largest real positive eigenvalue gives the smallest q.
  const Eigen::MatrixXd A0 = G.A.real();
  const Eigen::VectorXd inv_w2 = system.Omega.array().square().inverse();
  const Eigen::MatrixXd S = inv_w2.asDiagonal() * A0;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(S);
  if (eig.info() != Eigen::Success) return NumericalIssue("SolveDivergence: eigen solve failed");
  double lambda = 0.0;
  for (int i = 0; i < eig.eigenvalues().size(); ++i) {
    const auto l = eig.eigenvalues()(i);
    if (std::abs(l.imag()) <= 1e-10 * std::abs(l) && l.real() > lambda) lambda = l.real();
  }
  DivergenceResult r;
  if (lambda > 0.0) {
    r.q_Pa = 1.0 / lambda;
    r.speed_m_s = std::sqrt(2.0 * *r.q_Pa / system.density);
  }
  return r;
}

}  // namespace aeromu::aeroelastic
