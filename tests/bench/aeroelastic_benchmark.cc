// Benchmarks of the aeroelastic core on the bundled KTH lab wing: table build per
// theory, a 4000-point FRF sweep, a 200-speed p-k sweep. Figures: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "core/aeroelastic/frequency_response.h"
#include "core/aeroelastic/pk_method.h"
#include "core/aeroelastic/wing_system.h"
#include "core/io/model_file.h"

namespace {

using namespace aeromu;

const aeroelastic::WingModel& Kth() {
  static const aeroelastic::WingModel m = [] {
    auto r = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
    if (!r.ok()) std::abort();
    return *r;
  }();
  return m;
}

aeroelastic::WingSystem System(aero::Theory theory) {
  aeroelastic::WingSystemOptions o;
  o.theory = theory;
  o.min_speed_m_s = 5.0;
  auto ws = aeroelastic::BuildWingSystem(Kth(), "bench", nullptr, o);
  if (!ws.ok()) std::abort();
  return *ws;
}

aero::Theory TheoryArg(const benchmark::State& s) {
  return s.range(0) ? aero::Theory::kLiftingLine : aero::Theory::kStrip;
}

// Modes + aerodynamic table (what a cache miss costs).
void BM_BuildWingSystem(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(System(TheoryArg(state)));
  state.SetLabel(state.range(0) ? "lifting-line" : "strip");
}
BENCHMARK(BM_BuildWingSystem)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// FRF of all four sensors at 15 m/s, 4000 frequencies in 0.005..20 Hz.
void BM_FrfSweep4000(benchmark::State& state) {
  const aeroelastic::WingSystem ws = System(TheoryArg(state));
  std::vector<double> f;
  for (int i = 1; i <= 4000; ++i) f.push_back(0.005 * i);
  for (auto _ : state) benchmark::DoNotOptimize(aeroelastic::ComputeFrf(ws.system, 15.0, f));
  state.SetItemsProcessed(state.iterations() * 4000);
  state.SetLabel(state.range(0) ? "lifting-line" : "strip");
}
BENCHMARK(BM_FrfSweep4000)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// p-k sweep of all 5 branches over 200 speeds, 5..30 m/s, with crossing refinement.
void BM_PkSweep200(benchmark::State& state) {
  const aeroelastic::WingSystem ws = System(TheoryArg(state));
  std::vector<double> u;
  for (int i = 0; i < 200; ++i) u.push_back(5.0 + 25.0 * i / 199.0);
  for (auto _ : state) benchmark::DoNotOptimize(aeroelastic::SolvePk(ws.system, u));
  state.SetItemsProcessed(state.iterations() * 200);
  state.SetLabel(state.range(0) ? "lifting-line" : "strip");
}
BENCHMARK(BM_PkSweep200)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
