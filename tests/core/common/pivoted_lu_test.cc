#include "core/common/pivoted_lu.h"

#include <complex>
#include <random>

#include <gtest/gtest.h>

namespace aeromu {
namespace {

// The FRF loops' matrix: -omega^2 I + Omega^2 + i 2 zeta Omega omega - q A, A full and
// complex; sizes from one mode to a store-carrying wing's 7 and a DLM-sized 40.
Eigen::MatrixXcd FrfLikeMatrix(int n, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXcd Q(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) Q(i, j) = {g(rng), g(rng)};
  for (int i = 0; i < n; ++i) Q(i, i) += std::complex<double>(10.0 * (i + 1) - 30.0, 0.5 * (i + 1));
  return Q;
}

// The same bits as PartialPivLU (its factorisation, its solve, its inverse): the norm
// left out is not used by either, so nothing the diagnosis computes may move.
TEST(PivotedLu, SolvesAndInvertsToPartialPivLusBits) {
  std::mt19937 rng(20261225);
  for (int n : {1, 2, 5, 7, 40}) {
    const Eigen::MatrixXcd Q = FrfLikeMatrix(n, rng);
    Eigen::VectorXcd b(n);
    for (int i = 0; i < n; ++i) b(i) = {1.0 + i, -0.5 * i};
    const Eigen::PartialPivLU<Eigen::MatrixXcd> ref(Q);
    PivotedLu lu(n);
    lu.Compute(Q);
    Eigen::VectorXcd x(n);
    lu.Solve(b, &x);
    const Eigen::VectorXcd x_ref = ref.solve(b);
    EXPECT_TRUE(x == x_ref) << "n = " << n;
    Eigen::MatrixXcd Qi(n, n);
    lu.Inverse(&Qi);
    const Eigen::MatrixXcd Qi_ref = ref.inverse();
    EXPECT_TRUE(Qi == Qi_ref) << "n = " << n;
    // And it is the inverse: Q Q^-1 = I to round-off.
    EXPECT_LT((Q * Qi - Eigen::MatrixXcd::Identity(n, n)).norm(), 1e-12 * n) << "n = " << n;
  }
}

// A zero leading pivot needs the row swap: the solve is still exact.
TEST(PivotedLu, PivotsPastAZeroLeadingEntry) {
  Eigen::MatrixXcd Q(3, 3);
  Q << 0.0, 2.0, 1.0, std::complex<double>(0.0, 3.0), 1.0, 0.0, 1.0, 0.0, 4.0;
  const Eigen::VectorXcd x_true = (Eigen::VectorXcd(3) << 1.0, std::complex<double>(0.0, -2.0), 0.5).finished();
  const Eigen::VectorXcd b = Q * x_true;
  PivotedLu lu(3);
  lu.Compute(Q);
  Eigen::VectorXcd x(3);
  lu.Solve(b, &x);
  EXPECT_LT((x - x_true).norm(), 1e-15);
}

}  // namespace
}  // namespace aeromu
