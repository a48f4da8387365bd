// mu upper/lower bound timings (reference/mu.md Sec. 6.3 cases) and SLICOT
// AB13MD on the same 60 x 60 matrix (12 x I_5 entered as 12 full 5x5 blocks,
// the only way into AB13MD). Figures: docs/mu.md.
#include <complex>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/robust/mu/mu.h"

extern "C" void ab13md_(const char* fact, const int* n, std::complex<double>* z, const int* ldz,
                        const int* m, const int* nblock, const int* itype, double* x, double* bound,
                        double* d, double* g, int* iwork, double* dwork, const int* ldwork,
                        std::complex<double>* zwork, const int* lzwork, int* info, size_t fact_len);

namespace {

using aeromu::mu::BlockStructure;

Eigen::MatrixXcd RandomMatrix(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd;
  Eigen::MatrixXcd m(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) m(i, j) = {nd(gen), nd(gen)};
  }
  return m;
}

BlockStructure Repeated(int blocks, int r) {
  return *BlockStructure::FromMussv(std::vector<std::array<int, 2>>(blocks, {r, 0}));
}

void BM_MuUpper(benchmark::State& state) {
  const int blocks = static_cast<int>(state.range(0));
  const int r = static_cast<int>(state.range(1));
  const BlockStructure s = Repeated(blocks, r);
  const Eigen::MatrixXcd m = RandomMatrix(blocks * r, 2024);
  aeromu::mu::UpperBoundOptions o;
  o.relative_tolerance = state.range(2) ? 1e-5 : 1e-3;
  double ub = 0;
  int evals = 0;
  for (auto _ : state) {
    auto res = aeromu::mu::ComputeMuUpperBound(m, s, o);
    ub = res->bound;
    evals = res->evaluations;
    benchmark::DoNotOptimize(ub);
  }
  state.counters["ub"] = ub;
  state.counters["evals"] = evals;
}
BENCHMARK(BM_MuUpper)->Args({12, 1, 1})->Args({12, 5, 1})->Args({12, 5, 0})->Args({42, 5, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_MuFull(benchmark::State& state) {
  const int blocks = static_cast<int>(state.range(0));
  const int r = static_cast<int>(state.range(1));
  const BlockStructure s = Repeated(blocks, r);
  const Eigen::MatrixXcd m = RandomMatrix(blocks * r, 2024);
  double gap = 0;
  for (auto _ : state) {
    auto res = aeromu::mu::ComputeMu(m, s);
    gap = res->relative_gap;
    state.counters["ub"] = res->upper;
    state.counters["lb"] = res->lower;
  }
  state.counters["gap"] = gap;
}
BENCHMARK(BM_MuFull)->Args({12, 1})->Args({12, 5})->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Ab13md(benchmark::State& state) {
  const int m = 12;
  const int n = 60;
  const Eigen::MatrixXcd z0 = RandomMatrix(n, 2024);
  std::vector<int> nblock(m, 5), itype(m, 2), iwork(std::max(4 * m - 2, n) + 8);
  std::vector<double> x(m), d(n), g(n);
  const int ldwork = 2 * n * n * m - n * n + 9 * m * m + n * m + 11 * n + 33 * m + 100;
  const int lzwork = 6 * n * n * m + 12 * n * n + 6 * m + 6 * n + 100;
  std::vector<double> dwork(ldwork);
  std::vector<std::complex<double>> zwork(lzwork);
  double bound = 0;
  int info = 0;
  for (auto _ : state) {
    Eigen::MatrixXcd z = z0;
    ab13md_("N", &n, z.data(), &n, &m, nblock.data(), itype.data(), x.data(), &bound, d.data(),
            g.data(), iwork.data(), dwork.data(), &ldwork, zwork.data(), &lzwork, &info, 1);
  }
  state.counters["ub"] = bound;
  state.counters["info"] = info;
}
BENCHMARK(BM_Ab13md)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
