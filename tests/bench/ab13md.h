// SLICOT AB13MD (Debian libslicot-dev) on a matrix with m full square blocks of
// equal size -- the comparison point of the mu benchmarks (docs/mu.md).
#pragma once

#include <algorithm>
#include <complex>
#include <vector>

#include <Eigen/Dense>

extern "C" void ab13md_(const char* fact, const int* n, std::complex<double>* z, const int* ldz,
                        const int* m, const int* nblock, const int* itype, double* x, double* bound,
                        double* d, double* g, int* iwork, double* dwork, const int* ldwork,
                        std::complex<double>* zwork, const int* lzwork, int* info, size_t fact_len);

namespace aeromu::bench {

/// AB13MD's upper bound of z with `m` full complex blocks of size n/m; `info` out.
inline double Ab13mdFullBlocks(const Eigen::MatrixXcd& z0, int m, int* info) {
  const int n = static_cast<int>(z0.rows());
  std::vector<int> nblock(m, n / m), itype(m, 2), iwork(std::max(4 * m - 2, n) + 8);
  std::vector<double> x(m), d(n), g(n);
  const int ldwork = 2 * n * n * m - n * n + 9 * m * m + n * m + 11 * n + 33 * m + 100;
  const int lzwork = 6 * n * n * m + 12 * n * n + 6 * m + 6 * n + 100;
  std::vector<double> dwork(ldwork);
  std::vector<std::complex<double>> zwork(lzwork);
  double bound = 0;
  Eigen::MatrixXcd z = z0;
  ab13md_("N", &n, z.data(), &n, &m, nblock.data(), itype.data(), x.data(), &bound, d.data(), g.data(),
          iwork.data(), dwork.data(), &ldwork, zwork.data(), &lzwork, info, 1);
  return bound;
}

}  // namespace aeromu::bench
