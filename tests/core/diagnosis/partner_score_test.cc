// The score test of a second effect (partner_score.h) on data made by the
// diagnoser's own model (lifting line, exact FRFs plus seeded Bendat-Piersol
// noise): it finds the effect a single masks, its prediction matches the pair's
// actual fit for a small partner (the score and likelihood-ratio statistics agree
// for local alternatives, Buse 1982), and without a partner it finds only noise.
#include <cmath>

#include <gtest/gtest.h>

#include "core/diagnosis/diagnose.h"
#include "core/diagnosis/partner_score.h"
#include "tests/common/kth_model.h"
#include "tests/common/synthetic_frf.h"

namespace aeromu::diagnosis {
namespace {

// FRFs of `truth` at 6/9/12/14 m/s, 1-14 Hz every 0.25 Hz, noise of coherence 0.95, 29 averages.
std::vector<io::MeasuredFrfRow> Rows(const aeroelastic::WingModel& truth, unsigned seed) {
  std::vector<double> f;
  for (double x = 1.0; x <= 14.0 + 1e-9; x += 0.25) f.push_back(x);
  return testing::SyntheticFrfRows(truth, {6.0, 9.0, 12.0, 14.0}, f, 0.95, 29, seed);
}

DiagnosisOptions Options() {
  DiagnosisOptions o;
  o.data.averages = 29;
  o.data.holdout_speeds_m_s = {14.0};
  o.forward.hann_window = false;                  // exact FRFs, not H1 estimates
  o.forward.theory = aero::Theory::kLiftingLine;  // the theory that made them
  return o;
}

struct Fitted {
  DiagnosisSetup setup;
  FitOptions warm;
  FitResult single;
};

// The data's setup and the sensor latency's single fit, from the `none` fit's nuisance.
Fitted FitLatency(const aeroelastic::WingModel& truth, unsigned seed) {
  const DiagnosisOptions o = Options();
  auto setup = SetUpDiagnosis(testing::KthModel(), Rows(truth, seed), o);
  EXPECT_TRUE(setup.ok()) << setup.status();
  auto none = FitNone(*setup, o);
  EXPECT_TRUE(none.ok()) << none.status();
  FitOptions warm = o.fit;
  warm.start_omega_factors = none->omega_factors;
  warm.start_correction = none->aero_correction;
  auto single = FitHypothesis(*setup->forward, Hypothesis{{Effect::kSensorDelay}}, warm);
  EXPECT_TRUE(single.ok()) << single.status();
  return {*setup, warm, *single};
}

aeroelastic::WingModel WithLatency(double delay_s) {
  aeroelastic::WingModel m = testing::KthModel();
  for (auto& s : m.structure.sensors) s.delay_s = delay_s;
  return m;
}

TEST(PartnerScore, FindsTheDampingALatencyMasks) {
  aeroelastic::WingModel truth = WithLatency(0.008);
  truth.structure.modal_damping = std::vector<double>(truth.structure.modes, 0.012);  // 3x the nominal 0.004
  const Fitted f = FitLatency(truth, 3);
  double best = 0.0, second = 0.0;
  Effect winner = Effect::kSensorDelay;
  for (Effect e : AllEffects()) {
    if (e == Effect::kSensorDelay || FrfTwins(e, Effect::kSensorDelay)) continue;
    auto s = ScorePartner(*f.setup.forward, f.single, e, f.warm);
    ASSERT_TRUE(s.ok()) << EffectName(e) << ": " << s.status();
    EXPECT_GE(s->chi2_decrease, 0.0);
    if (s->chi2_decrease > best) {
      second = best;
      best = s->chi2_decrease;
      winner = e;
    } else {
      second = std::max(second, s->chi2_decrease);
    }
  }
  EXPECT_EQ(winner, Effect::kStructuralDamping);
  // What the damping leaves in the latency's fit: most of its chi^2 above the noise's.
  const double excess = f.single.chi2_train - f.single.n_train;
  EXPECT_GT(best, 0.5 * excess);
  // Measured (seed 3): damping 706 (linearised 781); every other 0 on the model (the
  // root springs linearised 283, the end plates 109).
  EXPECT_GT(best, 2.0 * second);
}

TEST(PartnerScore, PredictsThePairsFallForASmallPartner) {
  aeroelastic::WingModel truth = WithLatency(0.008);
  truth.structure.modal_damping = std::vector<double>(truth.structure.modes, 0.006);  // 50 % up
  const Fitted f = FitLatency(truth, 5);
  auto s = ScorePartner(*f.setup.forward, f.single, Effect::kStructuralDamping, f.warm);
  ASSERT_TRUE(s.ok()) << s.status();
  FitOptions from = f.warm;
  from.start_omega_factors = f.single.omega_factors;
  from.start_correction = f.single.aero_correction;
  const EffectSpec spec = SpecFor(Effect::kStructuralDamping, testing::KthModel());
  std::vector<double> null;
  for (const ParamSpec& p : spec.params) null.push_back(p.null_value);
  from.start = {f.single.values[0], null};
  auto pair = FitHypothesis(*f.setup.forward, Hypothesis{{Effect::kSensorDelay, Effect::kStructuralDamping}}, from);
  ASSERT_TRUE(pair.ok()) << pair.status();
  const double actual = (f.single.chi2_train + f.single.prior_cost) - (pair->chi2_train + pair->prior_cost);
  ASSERT_GT(actual, 20.0) << "the partner must be visible above the noise for the comparison";
  // Score and likelihood-ratio statistics agree to first order in the partner's size
  // (measured: 56.5 against 56.7 here, 14.5 against 14.7 at 25 %); the secant's step
  // and the log-damping's curvature are second order.
  EXPECT_NEAR(s->linear_prediction, actual, 0.15 * actual);
  // The step tried on the model is a point of the pair's path: no more than its
  // optimum, and one Gauss-Newton step from the single gets most of the way (47.6).
  EXPECT_LE(s->chi2_decrease, actual * (1.0 + 1e-6));
  EXPECT_GT(s->chi2_decrease, 0.6 * actual);
}

TEST(PartnerScore, WithoutAPartnerFindsTheNoisesSize) {
  const Fitted f = FitLatency(WithLatency(0.008), 7);
  for (Effect e : AllEffects()) {
    if (e == Effect::kSensorDelay) continue;
    auto s = ScorePartner(*f.setup.forward, f.single, e, f.warm);
    ASSERT_TRUE(s.ok()) << EffectName(e) << ": " << s.status();
    // Under the null the fall is half a chi^2 with p <= 5 degrees of freedom (a
    // residual component has unit variance and the cost is half their squares):
    // its 0.9999 quantile is 25.7 / 2. Measured: at most 1.8 (the damping).
    EXPECT_LT(s->chi2_decrease, 12.9) << EffectName(e);
  }
}

TEST(PartnerScore, RefusesAPairOrItsOwnEffectAsTheBase) {
  const Fitted f = FitLatency(WithLatency(0.008), 9);
  auto same = ScorePartner(*f.setup.forward, f.single, Effect::kSensorDelay, f.warm);
  EXPECT_FALSE(same.ok());
  EXPECT_NE(same.status().message().find("sensor_delay"), std::string::npos) << same.status().message();
  FitResult pair = f.single;
  pair.hypothesis.effects.push_back(Effect::kWallBlockage);
  auto bad = ScorePartner(*f.setup.forward, pair, Effect::kStructuralDamping, f.warm);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("sensor_delay+wall_blockage"), std::string::npos) << bad.status().message();
}

}  // namespace
}  // namespace aeromu::diagnosis
