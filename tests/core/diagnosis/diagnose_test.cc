// The diagnosis on data made by the diagnoser's own model with a known effect
// (an identity check, not the blind check: that is the virtual tunnel's,
// docs/diagnosis.md): the fit recovers the parameter within its interval, a
// zero-effect case says `none`, and the held-out chi^2 of the right model is
// about 1 (chi^2 with 2 n degrees of freedom over n complex points).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/aeroelastic/pk_method.h"
#include "core/aeroelastic/wing_system.h"
#include "core/diagnosis/candidate_fit.h"
#include "core/diagnosis/diagnose.h"
#include "core/io/model_file.h"
#include "tests/common/kth_model.h"
#include "tests/common/synthetic_frf.h"

namespace aeromu::diagnosis {
namespace {

aeroelastic::WingModel Kth() { return testing::KthModel(); }

// The candidate entry of `effect` in the result, or nullptr.
const CandidateResult* FindCandidate(const DiagnosisResult& r, const std::string& effect) {
  for (const auto& c : r.candidates)
    if (c.effect == effect) return &c;
  return nullptr;
}

// FRFs of `model` at 6/9/12/14 m/s, 0.5-15 Hz, with complex Gaussian noise of
// the Bendat-Piersol size for coherence g2 and N averages.
std::vector<io::MeasuredFrfRow> Synthetic(const aeroelastic::WingModel& model, double g2, int N, unsigned seed) {
  std::vector<double> f;
  for (double x = 0.5; x <= 15.0 + 1e-9; x += 0.1) f.push_back(x);
  return testing::SyntheticFrfRows(model, {6.0, 9.0, 12.0, 14.0}, f, g2, N, seed);
}

// Each truth value inside its candidate's 95 % interval, in parameter order.
void ExpectWithinIntervals(const CandidateResult& c, const std::vector<double>& truth) {
  ASSERT_EQ(c.intervals.size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_LE(c.intervals[k].first, truth[k]) << c.param_names[k];
    EXPECT_GE(c.intervals[k].second, truth[k]) << c.param_names[k];
  }
}

// The first flutter onset of `model` in the lifting-line theory, on `speeds`.
// `min_speed_m_s` as `aeromu flutter` sets it (its lowest speed): the table then covers
// 1.5 times the top mode's reduced frequency there, as the diagnosis's own build does.
double FlutterSpeed(const aeroelastic::WingModel& model, const std::vector<double>& speeds,
                    double min_speed_m_s = 0.0) {
  aeroelastic::WingSystemOptions o;
  o.min_speed_m_s = min_speed_m_s;
  auto ws = aeroelastic::BuildWingSystem(model, "", nullptr, o);
  EXPECT_TRUE(ws.ok());
  auto pk = aeroelastic::SolvePk(ws->system, speeds);
  EXPECT_TRUE(pk.ok());
  const aeroelastic::FlutterCrossing* c = aeroelastic::FirstFlutterOnset(*pk);
  return c ? c->speed_m_s : std::nan("");
}

// `none` and every single, in the order ConcludeDiagnosis takes them (as Diagnose does),
// so that one set of fits can be concluded under several options.
void NoneAndSingles(const DiagnosisSetup& setup, const DiagnosisOptions& o, std::vector<FitResult>* fits) {
  auto none = FitNone(setup, o);
  ASSERT_TRUE(none.ok()) << none.status();
  SingleFits singles = FitSingles(setup, *none, o, 0, o.candidates.size());
  *fits = {*none};
  fits->insert(fits->end(), singles.fits.begin(), singles.fits.end());
}

DiagnosisOptions Options() {
  DiagnosisOptions o;
  o.data.averages = 29;
  o.data.holdout_speeds_m_s = {14.0};
  o.forward.hann_window = false;  // the synthetic data are exact FRFs, not H1 estimates
  o.forward.theory = aero::Theory::kLiftingLine;  // the theory that made them: an identity check
  o.alpha_points = 0;
  o.flutter_speeds_m_s = {10.0, 15.0, 20.0};
  return o;
}

TEST(Diagnose, NoEffectSaysNoneAndHeldOutChi2IsAboutOne) {
  const aeroelastic::WingModel m = Kth();
  auto r = Diagnose(m, Synthetic(m, 0.95, 29, 7), Options());
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "none");
  // 145 lines x 4 sensors held out: E = 1, sd of the mean ~ 1/sqrt(580) = 0.04.
  EXPECT_NEAR(r->held_out_chi2.before, 1.0, 0.15);
  EXPECT_DOUBLE_EQ(r->held_out_chi2.after, r->held_out_chi2.before);
  // The noise alone needs no aerodynamic uncertainty: each cell's worst point lies within
  // its coherence's noise bound (95 % over all 2320 points together).
  ASSERT_EQ(r->mu_val_groups.groups.size(), static_cast<std::size_t>(m.structure.modes + 2));
  EXPECT_EQ(r->mu_val_groups.points, static_cast<int>(r->cells.size()));
  for (const auto& g : r->mu_val_groups.groups) {
    EXPECT_TRUE(g.error.empty()) << g.group << ": " << g.error;
    EXPECT_EQ(g.alpha_required, 0.0) << g.group;
  }
  double total = 0.0;
  for (const auto& c : r->candidates) total += c.probability;
  EXPECT_NEAR(total, 1.0, 1e-9);
}

// A measured flutter point scores each hypothesis's written model on its flutter speed:
// ln(V / V_measured)^2 / (2 sigma^2) / kappa on top of the FRF score, nothing else changed.
TEST(Diagnose, AMeasuredFlutterPointScoresEachWrittenModelsFlutterSpeed) {
  const aeroelastic::WingModel m = Kth();
  DiagnosisOptions o = Options();
  o.alpha_points = 0;
  o.mu_val_points_per_cell = 0;
  auto setup = SetUpDiagnosis(m, Synthetic(m, 0.95, 29, 7), o);
  ASSERT_TRUE(setup.ok()) << setup.status();
  std::vector<FitResult> fits;
  ASSERT_NO_FATAL_FAILURE(NoneAndSingles(*setup, o, &fits));
  auto without = ConcludeDiagnosis(*setup, fits, o);
  ASSERT_TRUE(without.ok()) << without.status();
  // Measured 10 % below the nominal's flutter speed: `none` pays (ln 0.9)^2 / (2 0.015^2) / 24 = 1.028.
  ASSERT_TRUE(without->flutter_before.found);
  const double v_m = 0.9 * without->flutter_before.speed_m_s;
  o.measured_flutter = MeasuredFlutter{v_m, without->flutter_before.frequency_hz, "onset"};
  auto with = ConcludeDiagnosis(*setup, fits, o);
  ASSERT_TRUE(with.ok()) << with.status();
  ASSERT_EQ(with->hypotheses.size(), without->hypotheses.size());
  for (const auto& h : with->hypotheses) {
    const auto it = std::find_if(without->hypotheses.begin(), without->hypotheses.end(),
                                 [&](const HypothesisSummary& x) { return x.name == h.name; });
    ASSERT_NE(it, without->hypotheses.end()) << h.name;
    EXPECT_EQ(it->flutter_evidence, 0.0);
    EXPECT_NEAR(h.score - it->score, h.flutter_evidence, 1e-12) << h.name;
    ASSERT_TRUE(std::isfinite(h.flutter_speed_m_s)) << h.name;
    const double l = std::log(h.flutter_speed_m_s / v_m);
    EXPECT_NEAR(h.flutter_evidence, l * l / (2.0 * 0.015 * 0.015) / 24.0, 1e-12) << h.name;
    if (h.name == "none") {
      EXPECT_NEAR(h.flutter_speed_m_s, without->flutter_before.speed_m_s, 1e-12);
      EXPECT_NEAR(h.flutter_evidence, std::log(0.9) * std::log(0.9) / (2.0 * 0.015 * 0.015) / 24.0, 1e-12);  // 1.028
    }
  }
}

// On the default flutter grid (from half the lowest tunnel speed) every hypothesis's written
// model has its flutter point, the stiff-mounted store's included: its model keeps one more
// wing mode, whose reduced frequency at 3 m/s lies past a table built for the data's 6 m/s,
// and the p-k refused it (the store's flutter point was "none in range" in 50 of the 76
// sealed s2027 cases).
TEST(Diagnose, EveryWrittenModelHasItsFlutterPointOnTheDefaultGrid) {
  const aeroelastic::WingModel m = Kth();
  DiagnosisOptions o = Options();
  o.flutter_speeds_m_s.clear();  // 157 speeds from 3 to 42 m/s
  o.mu_val_points_per_cell = 0;
  o.candidates = {Effect::kAddedMass, Effect::kMountedStore};
  o.measured_flutter = MeasuredFlutter{17.0, 3.0, "onset"};
  auto setup = SetUpDiagnosis(m, Synthetic(m, 0.95, 29, 7), o);
  ASSERT_TRUE(setup.ok()) << setup.status();
  std::vector<FitResult> fits;
  ASSERT_NO_FATAL_FAILURE(NoneAndSingles(*setup, o, &fits));
  // The store at its stiffest mount, as the fits leave it on data without one.
  fits[2].values[0][0] = SpecFor(Effect::kMountedStore, m).params[0].hi;
  auto r = ConcludeDiagnosis(*setup, fits, o);
  ASSERT_TRUE(r.ok()) << r.status();
  for (const auto& h : r->hypotheses) EXPECT_TRUE(std::isfinite(h.flutter_speed_m_s)) << h.name;
}

// A p-k that fails is reported, not taken for "no flutter in range" (before, the
// diagnosis mapped every p-k error to not found: 50 of 76 sealed store fits so).
TEST(Diagnose, AFlutterPointThatCannotBeSolvedSaysWhy) {
  const aeroelastic::WingModel m = Kth();
  DiagnosisOptions o = Options();
  o.flutter_speeds_m_s = {20.0, 10.0};  // not ascending: the p-k refuses them
  o.mu_val_points_per_cell = 0;
  o.candidates = {Effect::kSensorDelay};
  o.measured_flutter = MeasuredFlutter{17.0, 3.0, "onset"};
  auto setup = SetUpDiagnosis(m, Synthetic(m, 0.95, 29, 7), o);
  ASSERT_TRUE(setup.ok()) << setup.status();
  std::vector<FitResult> fits;
  ASSERT_NO_FATAL_FAILURE(NoneAndSingles(*setup, o, &fits));
  auto r = ConcludeDiagnosis(*setup, fits, o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE(r->flutter_before.found);
  EXPECT_NE(r->flutter_before.error.find("ascending"), std::string::npos) << r->flutter_before.error;
  EXPECT_NE(r->flutter_after.error.find("ascending"), std::string::npos) << r->flutter_after.error;
  const CandidateResult* c = FindCandidate(*r, "sensor_delay");
  ASSERT_NE(c, nullptr);
  bool said = false;
  for (const std::string& e : c->evidence) said = said || e.find("has no flutter point: the p-k failed") != std::string::npos;
  EXPECT_TRUE(said);
}

// A server's chunk sets up for candidate fits only (no nominal table, no WHERE): its
// `none` and single fits are bit for bit those of the full setup, which the client's
// conclusion uses; the fits-only setup itself refuses to conclude.
TEST(Diagnose, ASetupForFitsOnlyFitsTheFullSetupsBitsAndCannotConclude) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.004;
  const auto rows = Synthetic(truth, 0.95, 29, 5);
  DiagnosisOptions o = Options();
  o.candidates = {Effect::kSensorDelay, Effect::kAddedMass};
  auto full = SetUpDiagnosis(Kth(), rows, o);
  ASSERT_TRUE(full.ok()) << full.status();
  o.forward.nominal_table = false;
  auto lean = SetUpDiagnosis(Kth(), rows, o);
  ASSERT_TRUE(lean.ok()) << lean.status();
  EXPECT_FALSE(lean->forward->has_nominal_system());
  EXPECT_TRUE(lean->cells.empty());
  EXPECT_EQ(lean->b_ref, full->b_ref);
  std::vector<FitResult> a, b;
  NoneAndSingles(*full, o, &a);
  NoneAndSingles(*lean, o, &b);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values) << a[i].hypothesis.Name();
    EXPECT_EQ(a[i].chi2_train, b[i].chi2_train) << a[i].hypothesis.Name();
    EXPECT_EQ(a[i].prediction, b[i].prediction) << a[i].hypothesis.Name();
  }
  const auto concluded = ConcludeDiagnosis(*lean, b, o);
  EXPECT_EQ(concluded.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_TRUE(ConcludeDiagnosis(*full, b, o).ok());
}

TEST(Diagnose, RecoversASensorDelayWithinItsInterval) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.012;
  const aeroelastic::WingModel nominal = Kth();
  DiagnosisOptions o = Options();
  auto r = Diagnose(nominal, Synthetic(truth, 0.95, 29, 11), o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "sensor_delay");
  const CandidateResult* c = FindCandidate(*r, "sensor_delay");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->intervals.size(), 2u);  // delay_s, delay_spread_s
  EXPECT_LE(c->intervals[0].first, 0.012);
  EXPECT_GE(c->intervals[0].second, 0.012);
  EXPECT_NEAR(c->values[0], 0.012, 3e-4);
  // The written model is the truth to within the fit: held-out chi2 back to the noise.
  EXPECT_GT(r->held_out_chi2.before, 50.0);
  EXPECT_LT(r->held_out_chi2.after, 1.3);
  EXPECT_NEAR(r->updated_model.structure.sensors[0].delay_s, c->values[0], 1e-15);
  // Its runner-up is the servo, its FRF twin (a pure delay is a servo's delay); the
  // pairs are fitted with the next effects instead, since splitting one delay in two
  // cannot be identified (FrfTwins).
  std::vector<std::string> singles;
  int pairs = 0;
  for (const auto& h : r->hypotheses) {
    if (h.name.find('+') == std::string::npos) {
      if (h.name != "none") singles.push_back(h.name);
      continue;
    }
    ++pairs;
    EXPECT_EQ(h.name.rfind("sensor_delay+", 0), 0u) << h.name;
    EXPECT_EQ(h.name.find("actuator"), std::string::npos) << h.name;
  }
  // The runner-up's pair, and the score test's partner's when it differs.
  EXPECT_GE(pairs, 1);
  EXPECT_LE(pairs, 2);
  ASSERT_GE(singles.size(), 2u);
  EXPECT_EQ(singles[0], "sensor_delay");
  EXPECT_EQ(singles[1], "actuator");
}

// A store on a compliant mount between the wing's first two modes: named, its five
// parameters recovered (within their intervals, the mount frequency to 2 %), and the
// written model's flutter speed is the truth's (the store lowers or raises it by far
// more than the fit's error), as the other commands compute it from the file.
TEST(Diagnose, RecoversAMountedStoreAndItsFlutterSpeed) {
  aeroelastic::WingModel truth = Kth();
  const structure::MountedStore store{1.5, 0.12, 0.08, 3.0, 0.04};
  truth.structure.mounted_stores.push_back(store);
  DiagnosisOptions o = Options();
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 13), o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "mounted_store");
  const CandidateResult* c = FindCandidate(*r, "mounted_store");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->param_names, (std::vector<std::string>{"mount_frequency_hz", "mass_kg", "mount_damping_ratio", "y_m", "x_m"}));
  ExpectWithinIntervals(*c, {store.mount_frequency_hz, store.mass, store.mount_damping_ratio, store.y, store.x});
  EXPECT_NEAR(c->values[0] / store.mount_frequency_hz, 1.0, 0.02);
  EXPECT_LT(r->held_out_chi2.after, 1.5);
  ASSERT_EQ(r->updated_model.structure.mounted_stores.size(), 1u);
  // The truth's flutter speed from its own model file, against before and after.
  const double v_truth = FlutterSpeed(truth, o.flutter_speeds_m_s);
  ASSERT_TRUE(std::isfinite(v_truth));
  ASSERT_TRUE(r->flutter_before.found && r->flutter_after.found);
  EXPECT_GT(std::abs(r->flutter_before.speed_m_s / v_truth - 1.0), 0.02);
  EXPECT_NEAR(r->flutter_after.speed_m_s / v_truth, 1.0, 0.01);
}

// A latency spread over D within the record (clock drift, exposure) is a pure
// delay times sinc(omega D / 2): both are recovered within their intervals, and
// the written model carries both.
TEST(Diagnose, RecoversALatencyAndItsSpread) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) {
    s.delay_s = 0.012;
    s.delay_spread_s = 0.02;  // sinc = 0.86 at 15 Hz
  }
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 17), Options());
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "sensor_delay");
  const CandidateResult* c = FindCandidate(*r, "sensor_delay");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->intervals.size(), 2u);
  ExpectWithinIntervals(*c, {0.012, 0.02});
  EXPECT_LT(r->held_out_chi2.after, 1.3);
  EXPECT_EQ(r->updated_model.structure.sensors[2].delay_spread_s, c->values[1]);
}

// The setup, `none` and one single on the synthetic data of `truth`, the single started
// from `none`'s nuisance as FitSingles starts every single.
struct SingleFromNone {
  DiagnosisSetup setup;
  FitResult none, single;
};
void FitSingleFromNone(const aeroelastic::WingModel& truth, unsigned seed, Effect effect, SingleFromNone* out) {
  const DiagnosisOptions o = Options();
  auto setup = SetUpDiagnosis(Kth(), Synthetic(truth, 0.95, 29, seed), o);
  ASSERT_TRUE(setup.ok()) << setup.status().message();
  auto none = FitNone(*setup, o);
  ASSERT_TRUE(none.ok()) << none.status().message();
  FitOptions fo = o.fit;
  fo.start_omega_factors = none->omega_factors;
  fo.start_correction = none->aero_correction;
  auto single = FitHypothesis(*setup->forward, Hypothesis{{effect}}, fo);
  ASSERT_TRUE(single.ok()) << single.status().message();
  out->setup = *setup;
  out->none = *none;
  out->single = *single;
}

// A pair contains each of its singles (the other effect at its null): started from the
// singles' values, one of which has absorbed the other's effect (here root springs at
// their softest bound on latency data), it still ends no worse than the right single
// (s78/c038: the pair from both singles' values ended at chi2_eff 194 against the
// servo's 23).
TEST(Diagnose, APairEndsNoWorseThanItsBetterSingle) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.012;
  SingleFromNone c;
  ASSERT_NO_FATAL_FAILURE(FitSingleFromNone(truth, 11, Effect::kSensorDelay, &c));
  const FitResult& single = c.single;
  const EffectSpec root = SpecFor(Effect::kRootFlexibility, Kth());
  FitOptions fo = Options().fit;
  fo.start_omega_factors = single.omega_factors;  // as ConcludeDiagnosis starts a pair
  fo.start_correction = single.aero_correction;
  fo.start = {single.values[0], {root.params[0].lo, root.params[1].lo}};
  auto pair = FitHypothesis(*c.setup.forward, Hypothesis{{Effect::kSensorDelay, Effect::kRootFlexibility}}, fo);
  ASSERT_TRUE(pair.ok()) << pair.status().message();
  EXPECT_LE(pair->chi2_train, single.chi2_train * (1.0 + 1e-3));
}

// A mounted store's fit contains `none` (the store at its null, its mode the highest):
// started from the `none` fit's frequency factors and per-mode correction, which have one
// row fewer than its own, it ends no worse than `none` on data it cannot explain (a
// blockage, whose q change the correction has partly absorbed). Before the start carried
// over, the development suite s78s/c010 and c020 ended at 1.13 and 1.04 times none's chi^2.
TEST(Diagnose, AMountedStoreEndsNoWorseThanNone) {
  aeroelastic::WingModel truth = Kth();
  truth.aero.blockage = 0.1;
  SingleFromNone c;
  ASSERT_NO_FATAL_FAILURE(FitSingleFromNone(truth, 17, Effect::kMountedStore, &c));
  const FitResult &none = c.none, &store = c.single;
  ASSERT_EQ(store.omega_factors.size(), none.omega_factors.size() + 1);
  EXPECT_LE(0.5 * store.chi2_train + store.prior_cost, (0.5 * none.chi2_train + none.prior_cost) * (1.0 + 1e-9));
}

// A store well aft of the elastic axis with its mount between the second bending and the
// first torsion mode (s77/c026 of the virtual tunnel: 73 g at 0.76 c, 8.3 Hz): the start
// scan over the mount frequency and mass alone, with the store at mid-chord, led to a
// basin at the mount's stiff bound (chi2_eff 51.5 here against 0.66, and 38.6 on the
// tunnel case). The scan also runs over the chord (1/6, 1/2 and 5/6 c); a store forward of
// the axis at 10.5 Hz (s77/c016) was missed the same way on the lattice.
TEST(Diagnose, FindsAStoreAwayFromMidChord) {
  aeroelastic::WingModel truth = Kth();
  const structure::MountedStore store{1.50, 0.267, 0.0726, 8.27, 0.025};
  truth.structure.mounted_stores.push_back(store);
  SingleFromNone c;
  ASSERT_NO_FATAL_FAILURE(FitSingleFromNone(truth, 23, Effect::kMountedStore, &c));
  const FitResult& fit = c.single;
  // The right model ends at the noise (0.66 here, none 73).
  EXPECT_LT(fit.chi2_train / fit.n_train, 1.0);
  EXPECT_NEAR(fit.values[0][0] / store.mount_frequency_hz, 1.0, 0.02);
  EXPECT_NEAR(fit.values[0][4], store.x, 0.01);  // [m]
}

// The setup, `none` and the singles of a case, once for the several conclusions a test
// draws from them.
struct Fitted {
  DiagnosisSetup setup;
  std::vector<FitResult> fits;
};
void FitCase(const aeroelastic::WingModel& truth, const DiagnosisOptions& o, unsigned seed, Fitted* out) {
  auto setup = SetUpDiagnosis(Kth(), Synthetic(truth, 0.95, 29, seed), o);
  ASSERT_TRUE(setup.ok()) << setup.status();
  out->setup = *setup;
  ASSERT_NO_FATAL_FAILURE(NoneAndSingles(out->setup, o, &out->fits));
}

// The latency (or its servo, its FRF twin) paired with `partner`.
void ExpectTheLatencyWith(const DiagnosisResult& r, const std::string& partner) {
  ASSERT_EQ(r.effects.size(), 2u);
  EXPECT_TRUE(r.effects[0] == "sensor_delay" || r.effects[0] == "actuator") << r.effects[0];
  EXPECT_EQ(r.effects[1], partner);
}

// The pair's partner is the one the score test at the best single's optimum asks
// for (partner_score.h), not the singles' runner-up: with a latency and three times
// the modal damping, the servo (the latency's twin) and the root springs rank above
// the damping alone, which only the latency's residual shows (s78/c038).
TEST(Diagnose, PairsTheLatencyWithTheDampingItMasks) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.012;
  truth.structure.modal_damping = std::vector<double>(truth.structure.modes, 0.012);
  DiagnosisOptions o = Options();
  o.candidates = {Effect::kSensorDelay, Effect::kActuator, Effect::kStructuralDamping, Effect::kRootFlexibility,
                  Effect::kWallBlockage};
  Fitted c;
  ASSERT_NO_FATAL_FAILURE(FitCase(truth, o, 13, &c));
  auto r = ConcludeDiagnosis(c.setup, c.fits, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_NO_FATAL_FAILURE(ExpectTheLatencyWith(*r, "structural_damping"));
  EXPECT_LT(r->held_out_chi2.after, 1.3);
  // Its partner was picked by the score test among three (five candidates less the
  // best and its twin): a prior of 1/3 on it, ln(3)/kappa in its score. The latency
  // alone leaves these data unexplained, so the pairs for an unexplained best single
  // (the partners whose step fell by nothing) carry it too; every other fit none.
  const std::string pair = r->effects[0] + "+structural_damping";
  const double ln3 = std::log(3.0) / o.sharpness;
  auto pairs_carrying = [&](const DiagnosisResult& d) {
    int n = 0;
    bool found = false;
    for (const auto& h : d.hypotheses) {
      if (h.name == pair) {
        found = true;
        EXPECT_NEAR(h.look_elsewhere, ln3, 1e-12);
      } else if (h.look_elsewhere != 0.0) {
        EXPECT_NEAR(h.look_elsewhere, ln3, 1e-12) << h.name;
        EXPECT_NE(h.name.find('+'), std::string::npos) << h.name;
        ++n;
      }
    }
    EXPECT_TRUE(found) << pair;
    return n;
  };
  EXPECT_GE(pairs_carrying(*r), 1);
  o.unexplained_pairs = 0;
  auto score_only = ConcludeDiagnosis(c.setup, c.fits, o);
  ASSERT_TRUE(score_only.ok()) << score_only.status().message();
  EXPECT_EQ(score_only->effects, r->effects);
  EXPECT_EQ(pairs_carrying(*score_only), 0);
  o.pair_partner_by_score = false;
  auto old = ConcludeDiagnosis(c.setup, c.fits, o);
  ASSERT_TRUE(old.ok()) << old.status().message();
  // The previous rule, the singles' runner-up as the partner, misses the damping here.
  for (const std::string& e : old->effects) EXPECT_NE(e, "structural_damping");
}

// A single contains each of its pairs with the partner at its null: a single left in a
// wrong basin (here a 12 ms latency's fit stopped at its 8 ms start, as the store's single
// of the virtual tunnel's CI case sat beside the store's pair with a latency at its 10 us
// bound) is fitted again from its pair's point, and the single is named, not the pair.
TEST(Diagnose, ASingleIsFittedAgainFromItsPairsPoint) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.012;
  DiagnosisOptions o = Options();
  o.candidates = {Effect::kSensorDelay, Effect::kWallBlockage, Effect::kFlapEffectiveness};
  Fitted c;
  ASSERT_NO_FATAL_FAILURE(FitCase(truth, o, 19, &c));
  ASSERT_EQ(c.fits[1].hypothesis.effects[0], Effect::kSensorDelay);
  FitOptions stuck = o.fit;
  stuck.start_omega_factors = c.fits[0].omega_factors;
  stuck.start_correction = c.fits[0].aero_correction;
  stuck.start = {{0.008, 0.0}};
  stuck.max_iterations = 0;
  auto bad = FitHypothesis(*c.setup.forward, c.fits[1].hypothesis, stuck);
  ASSERT_TRUE(bad.ok()) << bad.status().message();
  ASSERT_GT(bad->chi2_train, 2.0 * c.fits[1].chi2_train);  // the wrong basin
  c.fits[1] = *bad;
  auto r = ConcludeDiagnosis(c.setup, c.fits, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->effects, std::vector<std::string>{"sensor_delay"});
  const CandidateResult* d = FindCandidate(*r, "sensor_delay");
  ASSERT_NE(d, nullptr);
  ASSERT_FALSE(d->values.empty());
  EXPECT_NEAR(d->values[0] / 0.012, 1.0, 0.02);
  o.singles_from_pairs = false;
  auto old = ConcludeDiagnosis(c.setup, c.fits, o);
  ASSERT_TRUE(old.ok()) << old.status().message();
  EXPECT_EQ(old->effects.size(), 2u);  // the pair, named for its single's basin
}

// A store hidden by a large latency: the store's single, fitted beside an unexplained
// 18 ms delay, ranks below the servo and the springs, and the score test's step from the
// store's null finds no fall on the model, so neither pair rule fits the pair; the best
// single leaves chi^2_eff / n above unexplained_chi2, so its pairs with the partners the
// test promised a fall for are fitted with the partner's own scan (the development case
// s78s/c010, where the store's single also ended far from it, at 15.8 Hz).
TEST(Diagnose, PairsALatencyWithTheStoreItHides) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.018;
  truth.structure.mounted_stores.push_back(structure::MountedStore{1.55, 0.11, 0.115, 3.2, 0.02});
  DiagnosisOptions o = Options();
  o.candidates = {Effect::kSensorDelay, Effect::kActuator, Effect::kMountedStore, Effect::kRootFlexibility,
                  Effect::kWallBlockage};
  Fitted c;
  ASSERT_NO_FATAL_FAILURE(FitCase(truth, o, 17, &c));
  auto r = ConcludeDiagnosis(c.setup, c.fits, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_NO_FATAL_FAILURE(ExpectTheLatencyWith(*r, "mounted_store"));
  const std::string pair = r->effects[0] + "+mounted_store";
  auto fitted = [&](const DiagnosisResult& d) {
    for (const auto& h : d.hypotheses)
      if (h.name == pair) return true;
    return false;
  };
  EXPECT_TRUE(fitted(*r));
  // The pair's own values, as the written model carries them: the mount to 5 %.
  ASSERT_EQ(r->written_parameters.size(), 2u);
  const WrittenEffect& w = r->written_parameters[1];
  ASSERT_EQ(w.effect, "mounted_store");
  ASSERT_EQ(w.param_names[0], "mount_frequency_hz");
  ASSERT_EQ(r->updated_model.structure.mounted_stores.size(), 1u);
  EXPECT_EQ(r->updated_model.structure.mounted_stores[0].mount_frequency_hz, w.values[0]);
  EXPECT_NEAR(w.values[0] / 3.2, 1.0, 0.05);
  EXPECT_LT(r->held_out_chi2.after, 1.5);
  const double v_truth = FlutterSpeed(truth, o.flutter_speeds_m_s);
  ASSERT_TRUE(std::isfinite(v_truth));
  ASSERT_TRUE(r->flutter_before.found && r->flutter_after.found);
  EXPECT_GT(std::abs(r->flutter_before.speed_m_s / v_truth - 1.0), 0.05);
  EXPECT_NEAR(r->flutter_after.speed_m_s / v_truth, 1.0, 0.015);
  o.unexplained_pairs = 0;
  auto old = ConcludeDiagnosis(c.setup, c.fits, o);
  ASSERT_TRUE(old.ok()) << old.status().message();
  // Without those pairs the pair is not fitted, and the store not named.
  EXPECT_FALSE(fitted(*old));
  for (const std::string& e : old->effects) EXPECT_NE(e, "mounted_store");
}

// An effect's own threshold delta_e acts on that effect alone: made prohibitive
// for sensor_delay, the latency data are explained by its servo look-alike instead
// (a pure delay is a servo's delay), and the hypothesis list still ranks
// sensor_delay by its own fit.
TEST(Diagnose, PerEffectThresholdActsOnItsEffectOnly) {
  aeroelastic::WingModel truth = Kth();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.012;
  DiagnosisOptions o = Options();
  o.effect_threshold_extra.assign(AllEffects().size(), 0.0);
  o.effect_threshold_extra[static_cast<std::size_t>(Effect::kSensorDelay)] = 50.0;
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 11), o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "actuator");
  bool listed = false;
  for (const auto& h : r->hypotheses) listed = listed || h.name == "sensor_delay";
  EXPECT_TRUE(listed);
}

// A q scaled alike on every generalised force (with k at the effective speed) is
// the blockage candidate's, not the aerodynamic correction's: the correction's
// rows have zero mean (FitOptions::aero_correction_zero_mean), so the blockage is
// named and recovered, and the `none` fit cannot hide it.
TEST(Diagnose, RecoversATunnelBlockageThatTheCorrectionCannotAbsorb) {
  aeroelastic::WingModel truth = Kth();
  truth.aero.blockage = 0.08;
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 19), Options());
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "wall_blockage");
  const CandidateResult* c = FindCandidate(*r, "wall_blockage");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->intervals.size(), 1u);
  EXPECT_LE(c->intervals[0].first, 0.08);
  EXPECT_GE(c->intervals[0].second, 0.08);
  EXPECT_LT(r->held_out_chi2.after, 1.3);
  EXPECT_DOUBLE_EQ(r->updated_model.aero.blockage, c->values[0]);
}

// `root_flexibility` selected, the truth's two springs inside their 95 % intervals,
// and the updated model within the noise on the held-out speed.
void ExpectRootRecovered(const DiagnosisResult& r, const aeroelastic::WingModel& truth) {
  ASSERT_FALSE(r.effects.empty());
  EXPECT_EQ(r.effects[0], "root_flexibility");
  const CandidateResult* c = FindCandidate(r, "root_flexibility");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->intervals.size(), 2u);
  ExpectWithinIntervals(*c, {*truth.structure.root_bending_stiffness, *truth.structure.root_torsion_stiffness});
  EXPECT_LT(r.held_out_chi2.after, 1.3);
}

// A compliant root on the lattice: the `none` fit's per-mode correction (made for the
// nominal modes) absorbs part of the compliance, and from that warm start the fit stayed
// in its basin (chi2_eff 300 on a tunnel case); effects that move the modes also start
// from the nominal nuisance, and the springs are recovered within their intervals.
TEST(Diagnose, RecoversACompliantRootOnTheLattice) {
  aeroelastic::WingModel truth = Kth();
  truth.aero.theory = aero::Theory::kDlm;
  truth.structure.root_bending_stiffness = 400.0;
  truth.structure.root_torsion_stiffness = 150.0;
  DiagnosisOptions o = Options();
  o.forward.theory = aero::Theory::kDlm;
  o.candidates = {Effect::kRootFlexibility, Effect::kStructuralDamping, Effect::kSensorDelay};
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 23), o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectRootRecovered(*r, truth);
}

// A root far softer than the beam (k L / EI = 5.6 and 3.3): the torsion mode falls
// below the second bending mode and the cost is multimodal in the torsion spring. The
// start's grid over both springs must find the basin (without it, from the diagonal
// scan: intervals [.., 143] and [.., 42] N m/rad, held-out chi2 2500; s77/c047 alike). The
// updated model's flutter point is then the truth model's (same p-k solver, speeds
// 0.25 m/s apart: to 1 %).
TEST(Diagnose, RecoversAVerySoftRootOnTheLattice) {
  aeroelastic::WingModel truth = Kth();
  truth.aero.theory = aero::Theory::kDlm;
  truth.structure.root_bending_stiffness = 170.0;
  truth.structure.root_torsion_stiffness = 70.0;
  DiagnosisOptions o = Options();
  o.forward.theory = aero::Theory::kDlm;
  o.candidates = {Effect::kRootFlexibility, Effect::kStructuralDamping, Effect::kSensorDelay};
  o.flutter_speeds_m_s.clear();
  for (double u = 8.0; u <= 22.0 + 1e-9; u += 0.25) o.flutter_speeds_m_s.push_back(u);
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 31), o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectRootRecovered(*r, truth);
  auto ws = aeroelastic::BuildWingSystem(truth, "", nullptr, {});
  ASSERT_TRUE(ws.ok());
  auto pk = aeroelastic::SolvePk(ws->system, o.flutter_speeds_m_s);
  ASSERT_TRUE(pk.ok());
  const aeroelastic::FlutterCrossing* onset = aeroelastic::FirstFlutterOnset(*pk);
  ASSERT_NE(onset, nullptr);
  const double v_truth = onset->speed_m_s;
  ASSERT_TRUE(r->flutter_after.found);
  EXPECT_NEAR(r->flutter_after.speed_m_s, v_truth, 0.01 * v_truth);
  EXPECT_LT(std::abs(r->flutter_after.speed_m_s - v_truth), std::abs(r->flutter_before.speed_m_s - v_truth));
}

// A tip end plate is lift at the tip and the plate's own mass: on data of a 0.2 m plate
// of 2 kg/m^2 (0.14 kg at the tip's mid-chord, pitch inertia m (c^2 + h^2)/12), the
// end-plate candidate recovers both within their intervals; a plate without its mass
// would leave the modes' shift to an added mass.
TEST(Diagnose, RecoversAnEndPlateAndItsMassOnTheLattice) {
  aeroelastic::WingModel truth = Kth();
  truth.aero.theory = aero::Theory::kDlm;
  const double h = 0.2, rho_a = 2.0, c = 0.35, m = rho_a * h * c;
  truth.aero.end_plate_height_m = h;
  truth.structure.point_masses.push_back({truth.structure.semispan, 0.5 * c, m, m * (c * c + h * h) / 12.0});
  DiagnosisOptions o = Options();
  o.forward.theory = aero::Theory::kDlm;
  o.candidates = {Effect::kEndPlates, Effect::kAddedMass, Effect::kStructuralDamping};
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 29), o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "end_plates");
  const CandidateResult* e = FindCandidate(*r, "end_plates");
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->intervals.size(), 2u);  // height_m, areal_density_kg_m2
  ExpectWithinIntervals(*e, {h, rho_a});
  EXPECT_LT(r->held_out_chi2.after, 1.3);
}

TEST(Diagnose, RecoversModalDampingPerMode) {
  aeroelastic::WingModel truth = Kth();
  truth.structure.modal_damping = {0.012, 0.004, 0.004, 0.02, 0.004};
  auto r = Diagnose(Kth(), Synthetic(truth, 0.95, 29, 13), Options());
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "structural_damping");
  for (const auto& c : r->candidates)
    if (c.effect == "structural_damping") {
      ASSERT_EQ(c.values.size(), 5u);
      // Modes 1 and 4 are well inside the band and excited: within their intervals.
      for (int j : {0, 3}) {
        EXPECT_LE(c.intervals[j].first, truth.structure.modal_damping[j]) << "mode " << j + 1;
        EXPECT_GE(c.intervals[j].second, truth.structure.modal_damping[j]) << "mode " << j + 1;
      }
    }
}



// Out of the library: an 80 g tip mass (a candidate) with a 30 % gain error on sensor y1
// (no candidate has one). No fix leaves less than a fifth of the nominal's chi^2, so the
// data are `unexplained`. With the measured flutter point (the truth's, solved by p-k: the
// gain does not move flutter) the best fix predicts the held-out 14 m/s better by more than
// a quarter of its excess and flutters closer to it than the nominal model, so the model is
// written with it as a partial fix; on the FRFs alone the same fits write the nominal model.
TEST(Diagnose, UnexplainedDataWriteTheBestFixWhenTheHeldOutSpeedAndTheFlutterPointAgree) {
  aeroelastic::WingModel truth = Kth();
  truth.structure.point_masses.push_back({truth.structure.semispan, 0.6 * 0.35, 0.08, 0.0});
  std::vector<io::MeasuredFrfRow> rows = Synthetic(truth, 0.95, 29, 41);
  for (auto& row : rows)
    if (row.sensor == "y1") {
      row.re *= 1.3;
      row.im *= 1.3;
    }
  DiagnosisOptions o = Options();
  o.mu_val_points_per_cell = 0;
  o.flutter_speeds_m_s.clear();
  for (double u = 12.0; u <= 24.0 + 1e-9; u += 0.25) o.flutter_speeds_m_s.push_back(u);
  auto setup = SetUpDiagnosis(Kth(), rows, o);
  ASSERT_TRUE(setup.ok()) << setup.status();
  std::vector<FitResult> fits;
  ASSERT_NO_FATAL_FAILURE(NoneAndSingles(*setup, o, &fits));
  const std::size_t masses = Kth().structure.point_masses.size();  // the model's own fittings

  auto frf_only = ConcludeDiagnosis(*setup, fits, o);
  ASSERT_TRUE(frf_only.ok()) << frf_only.status();
  EXPECT_EQ(frf_only->effects, std::vector<std::string>{"unexplained"});
  EXPECT_TRUE(frf_only->written_effects.empty());
  EXPECT_EQ(frf_only->updated_model.structure.point_masses.size(), masses);
  EXPECT_DOUBLE_EQ(frf_only->held_out_chi2.after, frf_only->held_out_chi2.before);

  const double v_truth = FlutterSpeed(truth, o.flutter_speeds_m_s);
  ASSERT_TRUE(std::isfinite(v_truth));
  o.measured_flutter = MeasuredFlutter{v_truth, 3.0, "onset"};
  auto r = ConcludeDiagnosis(*setup, fits, o);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->effects, std::vector<std::string>{"unexplained"});
  ASSERT_FALSE(r->written_effects.empty());
  // The tip mass, as an added mass or as its look-alike, a store on a mount stiffer than
  // the band's modes (15 Hz): either adds the mass to the written model.
  const bool mass = std::find(r->written_effects.begin(), r->written_effects.end(), "added_mass") !=
                    r->written_effects.end();
  const bool store = std::find(r->written_effects.begin(), r->written_effects.end(), "mounted_store") !=
                     r->written_effects.end();
  EXPECT_TRUE(mass || store);
  for (const structure::MountedStore& st : r->updated_model.structure.mounted_stores)
    EXPECT_GT(st.mount_frequency_hz, 15.0);
  // The rule on the reported figures: the best hypothesis's held-out chi^2 and flutter
  // evidence against none's.
  const HypothesisSummary& best = r->hypotheses[0];
  const auto it = std::find_if(r->hypotheses.begin(), r->hypotheses.end(),
                               [](const HypothesisSummary& h) { return h.name == "none"; });
  ASSERT_NE(it, r->hypotheses.end());
  EXPECT_GE(it->held_out_chi2 - best.held_out_chi2, o.partial_fix_share * (it->held_out_chi2 - 1.0));
  EXPECT_LE(best.flutter_evidence, it->flutter_evidence);
  EXPECT_GT(r->updated_model.structure.point_masses.size() + r->updated_model.structure.mounted_stores.size(), masses);
  EXPECT_LT(r->held_out_chi2.after, r->held_out_chi2.before);
  // `aeromu flutter` of the written model reproduces "after", and it is the closer one. From
  // the data's lowest speed (6 m/s), as the diagnosis builds it: a stiff store's own mode,
  // far above the band, sets the table's reduced-frequency range at that speed.
  ASSERT_TRUE(r->flutter_before.found && r->flutter_after.found);
  EXPECT_NEAR(FlutterSpeed(r->updated_model, o.flutter_speeds_m_s, 6.0), r->flutter_after.speed_m_s, 1e-9);
  EXPECT_LT(std::abs(r->flutter_after.speed_m_s - v_truth), std::abs(r->flutter_before.speed_m_s - v_truth))
      << "truth " << v_truth << ", before " << r->flutter_before.speed_m_s << ", after " << r->flutter_after.speed_m_s;
}

}  // namespace
}  // namespace aeromu::diagnosis
