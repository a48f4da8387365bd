// One gap diagnosis of a 4-speed x 4-sensor x 391-frequency data set of the KTH
// lab wing (0.5-15 Hz, 14 m/s held out; data: the model with a 5 ms sensor
// latency and Bendat-Piersol noise for gamma^2 = 0.9, N = 29), serial and with
// the candidate fits on 2 threads; then the same diagnosis as a `diagnose` job,
// on the embedded executor (2 workers) and split over 2 aeromu-server processes
// (1 worker each, loopback, started and stopped by PID), with the CPU time of
// this process and of the servers. Figures: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "core/aeroelastic/frequency_response.h"
#include "core/aeroelastic/wing_system.h"
#include "core/diagnosis/diagnose.h"
#include "core/io/model_file.h"
#include "tests/bench/server_binary.h"  // before server_process.h
#include "tests/common/synthetic_frf_rows.h"
#include "client/client.h"
#include "jobs/job.h"
#include "tests/integration/server_process.h"

namespace {

using namespace aeromu;

aeroelastic::WingModel Kth() {
  auto r = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
  if (!r.ok()) std::abort();
  return *r;
}

const std::vector<io::MeasuredFrfRow>& Data() {
  static const std::vector<io::MeasuredFrfRow> rows = [] {
    aeroelastic::WingModel truth = Kth();
    for (auto& s : truth.structure.sensors) s.delay_s = 0.005;
    std::vector<double> f;
    for (int i = 0; i < 391; ++i) f.push_back(0.5 + i * 14.5 / 390.0);
    auto out = testing::MakeSyntheticFrfRows(truth, {6.0, 9.0, 12.0, 14.0}, f, 0.9, 29, 3);
    if (!out.ok()) std::abort();
    return std::move(out).value();
  }();
  return rows;
}

// The fits on `threads` threads, as a server's workers run them.
aero::ParallelFor ThreadPool(int threads) {
  return [threads](int n, const std::function<void(int)>& body) {
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        for (int i; (i = next++) < n;) body(i);
      });
    for (auto& th : pool) th.join();
  };
}

void BM_Diagnose(benchmark::State& state) {
  const aeroelastic::WingModel m = Kth();
  diagnosis::DiagnosisOptions o;
  o.data.averages = 29;
  o.data.holdout_speeds_m_s = {14.0};
  o.forward.hann_window = false;
  const int threads = static_cast<int>(state.range(0));
  if (threads > 1) {
    o.parallel_for = ThreadPool(threads);
    o.forward.table_parallel_for = ThreadPool(threads);  // fresh threads per call: it nests
  }
  for (auto _ : state) {
    auto r = diagnosis::Diagnose(m, Data(), o);
    if (!r.ok() || r->effects.empty() || r->effects[0] != "sensor_delay") state.SkipWithError("wrong diagnosis");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Diagnose)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();


// ---- what each stage costs: the setup with `none`, then each candidate alone ----

diagnosis::DiagnosisOptions StageOptions() {
  diagnosis::DiagnosisOptions o;
  o.data.averages = 29;
  o.data.holdout_speeds_m_s = {14.0};
  o.forward.hann_window = false;
  return o;
}

void BM_DiagnoseSetUpAndNone(benchmark::State& state) {
  for (auto _ : state) {
    auto s = diagnosis::SetUpDiagnosis(Kth(), Data(), StageOptions());
    if (!s.ok()) return state.SkipWithError(s.status().message().c_str());
    auto none = diagnosis::FitNone(*s, StageOptions());
    if (!none.ok()) return state.SkipWithError(none.status().message().c_str());
    benchmark::DoNotOptimize(none);
  }
}
BENCHMARK(BM_DiagnoseSetUpAndNone)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

// Arg: the candidate's index in diagnosis::AllEffects() (the label names it).
void BM_DiagnoseCandidate(benchmark::State& state) {
  const diagnosis::DiagnosisOptions o = StageOptions();
  static const auto setup = diagnosis::SetUpDiagnosis(Kth(), Data(), o);
  if (!setup.ok()) return state.SkipWithError(setup.status().message().c_str());
  static const auto none = diagnosis::FitNone(*setup, o);
  if (!none.ok()) return state.SkipWithError(none.status().message().c_str());
  const auto i = static_cast<std::size_t>(state.range(0));
  state.SetLabel(diagnosis::EffectName(o.candidates[i]));
  for (auto _ : state) {
    const diagnosis::SingleFits f = diagnosis::FitSingles(*setup, *none, o, i, i + 1);
    if (f.fits.size() != 1) return state.SkipWithError("the fit failed");
    state.counters["evaluations"] = f.fits[0].evaluations;
  }
}
BENCHMARK(BM_DiagnoseCandidate)->DenseRange(0, static_cast<int>(diagnosis::AllEffects().size()) - 1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

// The conclusion alone (the client's part of a split job): the pairs, the score tests,
// the before/after flutter points, alpha_required and mu_val per group. Args: threads,
// DiagnosisOptions::unexplained_pairs.
void BM_DiagnoseConclusion(benchmark::State& state) {
  diagnosis::DiagnosisOptions o = StageOptions();
  static const auto setup = diagnosis::SetUpDiagnosis(Kth(), Data(), o);
  if (!setup.ok()) return state.SkipWithError(setup.status().message().c_str());
  static const auto fits = [&o] {
    std::vector<diagnosis::FitResult> f;
    auto none = diagnosis::FitNone(*setup, o);
    if (!none.ok()) return f;
    diagnosis::SingleFits singles = diagnosis::FitSingles(*setup, *none, o, 0, o.candidates.size());
    f.push_back(*none);
    f.insert(f.end(), singles.fits.begin(), singles.fits.end());
    return f;
  }();
  if (fits.size() != o.candidates.size() + 1) return state.SkipWithError("a fit failed");
  const int threads = static_cast<int>(state.range(0));
  // On threads, the models' own tables too, as a job's conclusion builds them
  // (jobs/diagnose_jobs.cc); its setup then spreads them (not timed).
  std::optional<StatusOr<diagnosis::DiagnosisSetup>> spread;
  if (threads > 1) {
    o.parallel_for = ThreadPool(threads);
    diagnosis::DiagnosisOptions so = StageOptions();
    so.forward.table_parallel_for = ThreadPool(threads);
    spread = diagnosis::SetUpDiagnosis(Kth(), Data(), so);
    if (!spread->ok()) return state.SkipWithError(spread->status().message().c_str());
  }
  const diagnosis::DiagnosisSetup& on = spread ? **spread : *setup;
  o.unexplained_pairs = static_cast<int>(state.range(1));
  for (auto _ : state) {
    auto r = diagnosis::ConcludeDiagnosis(on, fits, o);
    if (!r.ok() || r->effects.empty() || r->effects[0] != "sensor_delay") return state.SkipWithError("wrong diagnosis");
    state.counters["hypotheses"] = static_cast<double>(r->hypotheses.size());
  }
}
BENCHMARK(BM_DiagnoseConclusion)->Args({1, 0})->Args({1, 1})->Args({1, 2})->Args({2, 2})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

// ---- the diagnose job: embedded, and split over 2 servers ----------------------

jobs::JobRequest DiagnoseRequest() {
  jobs::JobRequest r;
  r.kind = jobs::JobKind::kDiagnose;
  r.model_toml = io::ReadTextFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml").value();
  r.measured = Data();
  r.diagnosis.averages = 29;
  r.diagnosis.holdout_speeds_m_s = {14.0};
  r.diagnosis.hann_window = false;
  return r;
}

// CPU time [s] of process `pid` so far (user + system, /proc/PID/stat).
double ProcessCpuSeconds(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream rest(text.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && rest >> field; ++i)
    if (i == 14 || i == 15) ticks += std::atof(field.c_str());
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double SelfCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void RunDiagnoseJob(benchmark::State& state, client::Client& c, const std::vector<pid_t>& servers) {
  for (auto _ : state) {
    const double self_before = SelfCpuSeconds();
    double before = 0.0;
    for (pid_t p : servers) before += ProcessCpuSeconds(p);
    client::SubmitOptions so;
    so.timeout = std::chrono::minutes(30);
    auto h = c.Submit(DiagnoseRequest(), so);
    if (!h.ok()) return state.SkipWithError(h.status().message().c_str());
    auto doc = h->WaitDocument(std::chrono::steady_clock::time_point::max());
    if (!doc.ok()) return state.SkipWithError(doc.status().message().c_str());
    if ((*doc)["diagnosis"]["effects"][0] != "sensor_delay") state.SkipWithError("wrong diagnosis");
    const double self_s = SelfCpuSeconds() - self_before;
    double after = 0.0;
    for (pid_t p : servers) after += ProcessCpuSeconds(p);
    // This process (embedded: everything; with servers: the conclusion) and the servers.
    state.counters["cpu_this_process_s"] = self_s;
    state.counters["cpu_servers_s"] = after - before;
    state.counters["cpu_total_s"] = self_s + after - before;
    state.counters["chunks"] = static_cast<double>(h->chunks().size());
  }
}

void BM_DiagnoseJob_Embedded(benchmark::State& state) {
  client::ClientOptions o;
  o.embedded = true;
  o.embedded_threads = static_cast<int>(state.range(0));
  auto c = client::Client::Create(o);
  if (!c.ok()) return state.SkipWithError(c.status().message().c_str());
  RunDiagnoseJob(state, *c, {});
}
BENCHMARK(BM_DiagnoseJob_Embedded)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

void BM_DiagnoseJob_TwoServers(benchmark::State& state) {
  constexpr int kDomain = 227;  // service_benchmark: 211-226
  std::vector<std::unique_ptr<testing::ServerProcess>> servers;
  std::vector<pid_t> pids;
  for (int i = 0; i < 2; ++i) {
    testing::ServerOptions so;
    so.domain = kDomain;
    so.server_id = testing::UniqueId("diag-bench" + std::to_string(i));
    so.threads = static_cast<int>(state.range(0));
    auto s = testing::ServerProcess::Start(so);
    if (!s.ok()) return state.SkipWithError(s.status().message().c_str());
    pids.push_back((*s)->pid());
    servers.push_back(std::move(s).value());
  }
  client::ClientOptions o;
  o.dds_config = testing::LoopbackConfigPath();
  o.domain = kDomain;
  auto c = client::Client::Create(o);
  if (!c.ok()) return state.SkipWithError(c.status().message().c_str());
  if (!c->WaitForServers(2, std::chrono::seconds(20)).ok()) return state.SkipWithError("servers not live");
  RunDiagnoseJob(state, *c, pids);
}
BENCHMARK(BM_DiagnoseJob_TwoServers)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
