#include "core/aero/generalized_forces.h"

namespace aeromu::aero {

Eigen::MatrixXcd CirculationDecomposition::A_mn(int m, int n) const {
  const int M = num_modes();
  if (m == M) return V.col(n);
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(M, M);
  out.col(m) = V.col(n);
  return out;
}

GeneralizedForces CirculationDecomposition::Assemble(const Eigen::MatrixXcd& gamma_used) const {
  const int M = num_modes();
  GeneralizedForces g;
  g.k = k;
  // Eq. (6): column m of A gets sum_n gamma_mn V_n; Eq. (7): a gets sum_n gamma_{M+1,n} V_n.
  g.A = A0 + V * gamma_used.topRows(M).transpose();
  g.a = a0 + V * gamma_used.row(M).transpose();
  return g;
}

}  // namespace aeromu::aero
