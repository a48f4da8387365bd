// Blind-case generation: reproducible draws, magnitudes in their tier's half of the
// log range, the suites' composition, and the truth copy without effects.
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/io/model_file.h"
#include "tools/tunnel/cases/case_spec.h"
#include "tools/tunnel/cases/suite.h"
#include "tools/tunnel/truth/truth_system.h"

namespace aeromu::tunnel {
namespace {

aeroelastic::WingModel Kth() {
  auto m = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
  EXPECT_TRUE(m.ok());
  return *m;
}

CaseSpec Drawn(const std::string& effect, const std::string& tier, std::uint64_t seed) {
  CaseSpec c;
  c.id = "t";
  c.seed = seed;
  c.effects = {effect};
  c.tier = tier;
  const Status st = DrawCase(&c, Kth().structure, DrawSettings{});
  EXPECT_TRUE(st.ok()) << st;
  return c;
}

TEST(DrawCase, SameSeedSameCase) {
  const CaseSpec a = Drawn("actuator", "high", 5), b = Drawn("actuator", "high", 5), c = Drawn("actuator", "high", 6);
  EXPECT_EQ(a.parameters.dump(), b.parameters.dump());
  EXPECT_NE(a.parameters.dump(), c.parameters.dump());
}

// The magnitude parameter of each effect: the low tier lies in the weak half of the
// log range, the high tier in the strong half.
TEST(DrawCase, TiersSplitTheLogRange) {
  const std::map<std::string, std::tuple<std::string, double, double>> param = {
      {"actuator", {"natural_frequency_hz", 150.0, 7.0}},
      {"sensor_delay", {"latency_s", 0.0003, 0.040}},
      {"added_mass", {"mass_kg", 0.008, 0.15}},
      {"root_flexibility", {"equivalent_bending_spring_N_m_rad", 10000.0, 80.0}},
      {"wall_blockage", {"blockage", 0.015, 0.25}},
      {"mounted_store", {"mass_kg", 0.02, 0.15}},
      {"sensor_calibration", {"largest_gain_error", 0.04, 0.3}},
      {"end_plates", {"height_m", 0.09 * 0.35, 1.0 * 0.35}},
      {"flap_effectiveness", {"loss", 0.06, 0.5}}};
  for (const auto& [effect, p] : param) {
    const auto& [key, weak, strong] = p;
    const double mid = std::sqrt(weak * strong);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const double lo = Drawn(effect, "low", seed).parameters[effect][key].get<double>();
      const double hi = Drawn(effect, "high", seed).parameters[effect][key].get<double>();
      EXPECT_LE(std::log(lo / weak) / std::log(mid / weak), 1.0 + 1e-12) << effect << " low " << lo;
      EXPECT_GE(std::log(lo / weak) / std::log(mid / weak), -1e-12) << effect << " low " << lo;
      EXPECT_GE(std::log(hi / weak) / std::log(mid / weak), 1.0 - 1e-12) << effect << " high " << hi;
      EXPECT_LE(std::log(hi / weak) / std::log(strong / weak), 1.0 + 1e-12) << effect << " high " << hi;
    }
  }
  // Damping changes either way: a factor away from 1 on the log scale.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const double F = Drawn("structural_damping", "high", seed).parameters["structural_damping"]["common_factor"];
    EXPECT_GT(std::abs(std::log(F)), std::log(1.25) * 0.99) << F;
  }
  // The calibration's largest gain error is one sensor's, and no two sensors share one
  // factor: it is not a common output factor (which a flap loss would be).
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const CaseSpec c = Drawn("sensor_calibration", "low", seed);
    const Eigen::MatrixXd& K = c.sensor_calibration;
    ASSERT_EQ(K.rows(), 4);
    const double g = c.parameters["sensor_calibration"]["largest_gain_error"];
    EXPECT_NEAR((K.diagonal().array() - 1.0).abs().maxCoeff(), g, 1e-12);
    EXPECT_GT(K.diagonal().maxCoeff() - K.diagonal().minCoeff(), 1e-3 * g);
  }
}

TEST(MakeSuite, FullSuiteComposition) {
  auto s = MakeSuite("full", 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->size(), 76u);
  std::map<std::string, int> singles;
  int pairs = 0;
  std::set<std::string> ids;
  for (const CaseSpec& c : *s) {
    ids.insert(c.id);
    if (c.effects.size() == 2) ++pairs;
    else singles[c.effects.empty() ? "none" : c.effects[0]] += 1;
  }
  EXPECT_EQ(ids.size(), 76u);
  EXPECT_EQ(pairs, 10);
  EXPECT_EQ(singles["none"], 6);
  EXPECT_EQ(singles["sensor_calibration"], 6);
  for (const std::string& e : LibraryEffects()) EXPECT_EQ(singles[e], 6) << e;
  auto again = MakeSuite("full", 3);
  for (size_t i = 0; i < s->size(); ++i) EXPECT_EQ((*s)[i].seed, (*again)[i].seed);
  EXPECT_FALSE(MakeSuite("nope", 3).ok());
}

// Without a structural effect the copy shares the table; it equals a fresh build.
TEST(TruthWithoutEffects, CopyEqualsRebuild) {
  const aeroelastic::WingModel kth = Kth();
  TruthOptions o;
  o.elements = 24;
  o.modes = 5;
  o.aero = TruthAeroKind::kLiftingLine;
  o.ll_induced_apparent_mass = false;
  o.k_points = 40;
  o.max_frequency_hz = 25.0;
  WingEffects e;
  e.jitter.EI = 1.01;
  e.damping = DampingChange{{3.0}, 0.5};
  e.flap_loss = FlapLoss{0.3, 0.4, 0.5, 0.2};
  e.store = TipStore{1.5, 0.1, 0.05, 7.0, 0.03};
  auto t = BuildTruthSystem(kth, e, o);
  ASSERT_TRUE(t.ok());
  auto copy = TruthWithoutEffects(*t, kth, o);
  WingEffects plain;
  plain.jitter = e.jitter;
  auto fresh = BuildTruthSystem(kth, plain, o);
  ASSERT_TRUE(copy.ok() && fresh.ok());
  EXPECT_EQ(copy->dofs(), fresh->dofs());
  for (double f : {1.0, 5.0, 9.0}) {
    auto a = EvaluateTruthResponse(*copy, f, 12.0), b = EvaluateTruthResponse(*fresh, f, 12.0);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_LT((a->flap - b->flap).norm() / b->flap.norm(), 1e-12) << f;
  }
}

}  // namespace
}  // namespace aeromu::tunnel
