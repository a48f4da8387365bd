// The low-rank scalar upper bound against the general D-scaling engine and
// against sigma_max(D M D^-1) computed on the full matrix.
#include "core/robust/mu/low_rank_upper_bound.h"

#include <random>

#include <gtest/gtest.h>

#include "core/robust/mu/mu.h"

namespace aeromu::mu {
namespace {

Eigen::MatrixXcd Random(int r, int c, std::mt19937& rng) {
  std::normal_distribution<double> N;
  Eigen::MatrixXcd m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = {N(rng), N(rng)};
  return m;
}

TEST(LowRankUpperBound, MatchesTheGeneralEngineAndIsCertified) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 12 + 6 * trial, r = 1 + trial % 4;
    Eigen::MatrixXcd U = Random(n, r, rng), V = Random(r, n, rng);
    U.row(n - 1).setZero();  // a vanishing row (the flap rows of P11)
    const Eigen::MatrixXcd M = U * V;
    const auto lr = ComputeLowRankUpperBound(U, V);
    ASSERT_TRUE(lr.ok()) << lr.status();
    // Certificate on the full matrix (1e-9 relative).
    Eigen::VectorXd d = Eigen::VectorXd::Constant(n, 1e20);  // vanished row: D_j -> infinity
    for (int i = 0; i < n; ++i)
      if (lr->L[i].size()) d(i) = lr->L[i](0, 0).real();
    const double full = Eigen::JacobiSVD<Eigen::MatrixXcd>(d.asDiagonal() * M * d.cwiseInverse().asDiagonal())
                            .singularValues()(0);
    EXPECT_NEAR(lr->bound, full, 1e-9 * full);
    // The same optimum as the general engine (scalar blocks: both are inf_D sigma_max),
    // within the engine's tolerance, and never below the lower bound.
    std::vector<std::array<int, 2>> blocks(n, {1, 0});
    const auto s = BlockStructure::FromMussv(blocks);
    ASSERT_TRUE(s.ok());
    const auto ref = ComputeMu(M, *s);
    ASSERT_TRUE(ref.ok());
    EXPECT_LE(lr->bound, ref->upper * (1.0 + 1e-4)) << "n " << n << " r " << r;
    EXPECT_GE(lr->bound, ref->lower * (1.0 - 1e-9));
  }
}

TEST(LowRankUpperBound, RankOneIsExact) {
  // Rank one, scalar complex blocks: mu = sum |u_i||v_i| (Packard & Doyle 1993, Sec. 9).
  Eigen::MatrixXcd U(3, 1), V(1, 3);
  U << 1.0, std::complex<double>(0, 2), -0.5;
  V << 3.0, -1.0, std::complex<double>(0.5, 0.5);
  const auto lr = ComputeLowRankUpperBound(U, V);
  ASSERT_TRUE(lr.ok());
  EXPECT_NEAR(lr->bound, 3.0 + 2.0 + 0.5 * std::sqrt(0.5), 1e-6);
}

TEST(LowRankUpperBound, RepeatedBlocksWithFullDMatchTheEngine) {
  // Repeated scalar blocks delta_j I_s with full Hermitian D_j: the same infimum as the
  // general engine (docs/mu.md), certified on the full matrix with D = blkdiag(L_j^H).
  std::mt19937 rng(7);
  const int r = 3, s = 3, nb = 4, n = s * nb;
  const Eigen::MatrixXcd U = Random(n, r, rng), V = Random(r, n, rng), M = U * V;
  const auto lr = ComputeLowRankUpperBound(U, V, std::vector<int>(nb, s));
  ASSERT_TRUE(lr.ok()) << lr.status();
  Eigen::MatrixXcd D = Eigen::MatrixXcd::Zero(n, n);
  for (int j = 0; j < nb; ++j) D.block(j * s, j * s, s, s) = lr->L[j].adjoint();
  const double full = Eigen::JacobiSVD<Eigen::MatrixXcd>(D * M * D.inverse()).singularValues()(0);
  EXPECT_NEAR(lr->bound, full, 1e-8 * full);
  const auto st = BlockStructure::FromMussv(std::vector<std::array<int, 2>>(nb, {s, 0}));
  ASSERT_TRUE(st.ok());
  const auto ref = ComputeMu(M, *st);
  ASSERT_TRUE(ref.ok());
  EXPECT_LE(lr->bound, ref->upper * (1.0 + 1e-4));
  EXPECT_GE(lr->bound, ref->lower * (1.0 - 1e-9));
}

}  // namespace
}  // namespace aeromu::mu
