// SolveLowestSparse / SolveLowestDense on pencils with known spectra.
#include "core/structure/sparse_eigensolver.h"

#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace aeromu::structure {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

SpMat Diagonal(const Eigen::VectorXd& d) {
  SpMat a(d.size(), d.size());
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < d.size(); ++i) t.emplace_back(i, i, d(i));
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// Fixed-free spring-mass chain of n unit masses and unit springs, K = tridiag
// (-1, 2, -1) with K(n,n) = 1, M = I: lambda_j = 4 sin^2((2j-1) pi / (2(2n+1)))
// (closed form of the fixed-free chain, e.g. Strang, Linear Algebra and its
// Applications). Tolerance 1e-10 relative (solver tolerance).
TEST(SparseEigensolverTest, SpringChainMatchesClosedForm) {
  const int n = 400;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, i + 1 < n ? 2.0 : 1.0);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0);
      t.emplace_back(i + 1, i, -1.0);
    }
  }
  SpMat K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  // A non-identity M: scaling every mass by 2 halves every lambda.
  const SpMat M = Diagonal(Eigen::VectorXd::Constant(n, 2.0));
  EigenSolveOptions options;
  options.num_pairs = 5;
  for (bool sparse : {true, false}) {
    auto pairs = sparse ? SolveLowestSparse(K, M, options) : SolveLowestDense(K, M, options);
    ASSERT_TRUE(pairs.ok()) << pairs.status();
    for (int j = 1; j <= 5; ++j) {
      const double s = std::sin((2 * j - 1) * std::numbers::pi / (2.0 * (2 * n + 1)));
      const double exact = 0.5 * 4.0 * s * s;
      EXPECT_NEAR(pairs->lambda(j - 1), exact, 1e-10 * exact) << j << (sparse ? " sparse" : " dense");
      const Eigen::VectorXd v = pairs->vectors.col(j - 1);
      EXPECT_NEAR(v.dot(M * v), 1.0, 1e-12);
    }
  }
}

TEST(SparseEigensolverTest, FailuresMapToStatus) {
  const SpMat K = Diagonal(Eigen::VectorXd::LinSpaced(50, 1.0, 50.0));
  const SpMat M = Diagonal(Eigen::VectorXd::Ones(50));
  EigenSolveOptions options;
  options.num_pairs = 3;
  // Indefinite K: the CHOLMOD LL' factorisation of K - 0 M fails.
  const SpMat K_bad = Diagonal(Eigen::VectorXd::LinSpaced(50, -1.0, 48.0));
  EXPECT_EQ(SolveLowestSparse(K_bad, M, options).status().code(), StatusCode::kNumericalIssue);
  EXPECT_EQ(SolveLowestDense(K_bad, M, options).status().code(), StatusCode::kNumericalIssue);
  // Indefinite M.
  const SpMat M_bad = Diagonal(Eigen::VectorXd::LinSpaced(50, -1.0, 1.0));
  EXPECT_EQ(SolveLowestSparse(K, M_bad, options).status().code(), StatusCode::kNumericalIssue);
  EXPECT_EQ(SolveLowestDense(K, M_bad, options).status().code(), StatusCode::kNumericalIssue);
  // No restarts allowed and a wanted set that one Krylov space cannot resolve.
  EigenSolveOptions tight = options;
  tight.max_restarts = 0;
  tight.tolerance = 1e-300;
  EXPECT_EQ(SolveLowestSparse(K, M, tight).status().code(), StatusCode::kNotConverged);
  // Pair counts out of range.
  options.num_pairs = 50;
  EXPECT_EQ(SolveLowestSparse(K, M, options).status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(SolveLowestDense(K, M, options).ok());
  options.num_pairs = 0;
  EXPECT_EQ(SolveLowestDense(K, M, options).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace aeromu::structure
