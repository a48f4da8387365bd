// The blind-check harness: scoring arithmetic on hand-made records, the diagnose
// contract reader, and the whole harness on a tiny generated suite against a trivial
// stand-in for `aeromu diagnose` (fake_aeromu.cc), the real CLI doing frf / flutter.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/model_file.h"
#include "tools/tunnel/cases/suite.h"
#include "tools/tunnel/harness/harness.h"
#include "tools/tunnel/harness/scoring.h"

namespace aeromu::tunnel {
namespace {

CaseRecord Rec(std::string id, std::vector<std::string> truth, std::vector<std::string> ranking,
               std::map<std::string, double> p) {
  CaseRecord r;
  r.id = std::move(id);
  r.labels = std::move(truth);
  r.ranking = std::move(ranking);
  r.diagnosis = {r.ranking[0]};
  r.probability = std::move(p);
  r.ok = true;
  return r;
}

TEST(Scoring, ConfusionTopKBrierByHand) {
  std::vector<CaseRecord> v;
  v.push_back(Rec("a", {"actuator"}, {"actuator", "sensor_delay"}, {{"actuator", 0.7}, {"sensor_delay", 0.3}}));
  v.push_back(Rec("b", {"sensor_delay"}, {"actuator", "structural_damping", "sensor_delay"},
                  {{"actuator", 0.5}, {"structural_damping", 0.3}, {"sensor_delay", 0.2}}));
  v.push_back(Rec("c", {"none"}, {"added_mass"}, {{"added_mass", 1.0}}));
  v.push_back(Rec("d", {"actuator", "added_mass"}, {"added_mass", "none", "actuator"},
                  {{"added_mass", 0.6}, {"none", 0.2}, {"actuator", 0.2}}));
  const SuiteScore s = Score(v);
  EXPECT_EQ(s.single, 3);
  EXPECT_EQ(s.pairs, 1);
  EXPECT_NEAR(s.top1, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.top3, 2.0 / 3.0, 1e-12);
  // Brier: a (0.3^2 + 0.3^2) = 0.18; b 0.25 + 0.09 + 0.64 = 0.98; c 1 + 1 = 2.
  EXPECT_NEAR(s.brier, (0.18 + 0.98 + 2.0) / 3.0, 1e-12);
  EXPECT_EQ(s.confusion.at("sensor_delay").at("actuator"), 1);
  EXPECT_EQ(s.confusion.at("none").at("added_mass"), 1);
  EXPECT_NEAR(s.pair_any_top1, 1.0, 1e-12);
  EXPECT_NEAR(s.pair_both_top3, 1.0, 1e-12);
  EXPECT_NEAR(s.pair_jaccard, 0.5, 1e-12);
  // Reliability: p = 0.7 (hit) and 0.5 (miss) land in 0.6-0.8 and 0.4-0.6, 1.0 (miss) in 0.8-1.
  EXPECT_EQ(s.reliability[3].count, 1);
  EXPECT_NEAR(s.reliability[3].accuracy, 1.0, 1e-12);
  EXPECT_EQ(s.reliability[4].count, 1);
  EXPECT_NEAR(s.reliability[4].accuracy, 0.0, 1e-12);
}

TEST(Scoring, ShrinkageAndFlutter) {
  std::vector<CaseRecord> v;
  CaseRecord n1 = Rec("n1", {"none"}, {"none"}, {{"none", 1.0}}), n2 = n1;
  n1.g_before = 1.2, n1.g_after = 1.1;
  n2.g_before = 1.8, n2.g_after = 1.7;  // floor = median 1.5
  CaseRecord big = Rec("big", {"actuator"}, {"actuator"}, {{"actuator", 1.0}});
  big.g_before = 101.5, big.g_after = 11.5;  // S* = 90 / 100
  CaseRecord small = Rec("small", {"actuator"}, {"actuator"}, {{"actuator", 1.0}});
  small.g_before = 3.0, small.g_after = 1.0;  // 1.5 < 2 x 1.5: not a large gap
  CaseRecord fl = Rec("fl", {"added_mass"}, {"added_mass"}, {{"added_mass", 1.0}});
  fl.flutter_truth = 16.0, fl.flutter_truth_without_effects = 17.5, fl.flutter_before = 17.6, fl.flutter_after = 16.3;
  for (auto* r : {&n1, &n2, &big, &small, &fl}) v.push_back(*r);
  const SuiteScore s = Score(v);
  EXPECT_NEAR(s.g_floor, 1.5, 1e-12);
  ASSERT_EQ(s.shrinkage.size(), 1u);
  EXPECT_NEAR(s.median_shrinkage, 0.9, 1e-12);
  EXPECT_NEAR(s.shrinkage_ge_70, 1.0, 1e-12);
  EXPECT_EQ(s.flutter_moved, 1);
  EXPECT_EQ(s.flutter_improved, 1);
}

TEST(Scoring, ReadsTheContractExample) {
  const auto j = nlohmann::json::parse(R"({
    "candidates": [{"effect": "actuator", "probability": 0.82, "params": {"natural_frequency_hz": 12.1},
                    "held_out_chi2": 1.4},
                   {"effect": "sensor_delay", "probability": 0.18}],
    "diagnosis": {"effects": ["actuator"], "confounded_with": []},
    "shrinkage": {"held_out_chi2": {"before": 280.0, "after": 1.6}}})");
  CaseRecord r;
  ASSERT_TRUE(ReadDiagnosis(j, &r).ok());
  EXPECT_EQ(r.ranking, (std::vector<std::string>{"actuator", "sensor_delay"}));
  EXPECT_NEAR(r.probability["actuator"], 0.82, 1e-12);
  EXPECT_NEAR(*r.g_before_reported, 280.0, 1e-12);
  const auto bad = nlohmann::json::parse(R"({"candidates": [{"effect": "x"}], "diagnosis": {"effects": ["x"]}})");
  const Status st = ReadDiagnosis(bad, &r);
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("probability"), std::string::npos) << st.message();
}

TEST(Scoring, HeldOutChi2IsOneForTheBendatPiersolSigma) {
  // A model off by exactly one sigma on every line has G = 1.
  std::vector<MeasuredLine> lines;
  std::vector<std::complex<double>> model;
  for (int i = 0; i < 10; ++i) {
    MeasuredLine l;
    l.re = 1e-2 * (i + 1);
    l.coherence = 0.8;
    lines.push_back(l);
    const double sigma = l.re * std::sqrt((1 - 0.8) / (0.8 * 29));
    model.push_back({l.re, sigma});
  }
  EXPECT_NEAR(HeldOutChi2(lines, model, 29), 1.0, 1e-12);
}

// A tiny suite (coarse truth, short records) through the whole harness.
class HarnessRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("aeromu-tunnel-harness-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    auto model = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
    ASSERT_TRUE(model.ok());
    TunnelSettings s = KthLabSettings();
    s.speeds_m_s = {6.0, 14.0};
    s.holdout_m_s = {14.0};
    s.truth.elements = 24;
    s.truth.modes = 5;
    s.truth.ll_induced_apparent_mass = false;
    s.truth.k_points = 40;
    s.truth.max_frequency_hz = 25.0;
    s.chain.response_cap_hz = 25.0;
    s.chain.welch.segment = 256;
    s.chain.welch.averages = 5;
    s.chain.lead_in_s = 5.0;
    s.band_lo_hz = 1.0;
    s.band_hi_hz = 10.0;
    s.draw.truth_elements = 24;
    std::vector<CaseSpec> cases(3);
    cases[0].id = "c001";
    cases[1].id = "c002", cases[1].effects = {"actuator"}, cases[1].tier = "high";
    cases[2].id = "c003", cases[2].effects = {"sensor_calibration"}, cases[2].tier = "high";
    for (int i = 0; i < 3; ++i) cases[i].seed = 100 + i;
    const Status st = WriteSuite(dir_.string(), "test", 1, *model,
                                 std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml", cases, s);
    ASSERT_TRUE(st.ok()) << st;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static StatusOr<SuiteScore> Run(const char* mode, std::string* report) {
    setenv("FAKE_AEROMU_MODE", mode, 1);
    setenv("FAKE_AEROMU_REAL", AEROMU_CLI, 1);
    HarnessOptions o;
    o.suite_dir = dir_.string();
    o.aeromu = FAKE_AEROMU;
    o.work_dir = (dir_ / (std::string("runs-") + mode)).string();
    o.flutter_speeds = "8:30:0.5";
    std::ostringstream os;
    auto r = RunHarness(o, os);
    *report = os.str();
    return r;
  }
  static std::filesystem::path dir_;
};
std::filesystem::path HarnessRun::dir_;

TEST_F(HarnessRun, SealedTruthIsApartFromTheData) {
  EXPECT_TRUE(std::filesystem::exists(dir_ / "cases/c002/frf.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "cases/c002/flutter.json"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "sealed/c002.json"));
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir_ / "cases")) {
    if (!e.is_regular_file()) continue;
    std::ifstream f(e.path());
    std::stringstream ss;
    ss << f.rdbuf();
    EXPECT_EQ(ss.str().find("actuator"), std::string::npos) << e.path();
    EXPECT_EQ(ss.str().find("sensor_calibration"), std::string::npos) << e.path();
  }
  auto rows = ReadMeasuredCsv((dir_ / "cases/c001/frf.csv").string());
  ASSERT_TRUE(rows.ok());
  EXPECT_EQ(rows->size(), 2u * 4u * 23u);  // speeds x sensors x lines k df in 1-10 Hz, df = 100/256 Hz: k = 3..25
}

TEST_F(HarnessRun, AlwaysNoneScoresOneThird) {
  std::string report;
  auto s = Run("none", &report);
  ASSERT_TRUE(s.ok()) << s.status() << "\n" << report;
  EXPECT_EQ(s->failures, 0);
  EXPECT_NEAR(s->top1, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(s->top3, 1.0 / 3.0, 1e-12);
  EXPECT_NE(report.find("| none |"), std::string::npos) << report;
}

TEST_F(HarnessRun, OracleScoresPerfectlyAndTheUnchangedModelShrinksNothing) {
  std::string report;
  auto s = Run("oracle", &report);
  ASSERT_TRUE(s.ok()) << s.status() << "\n" << report;
  EXPECT_NEAR(s->top1, 1.0, 1e-12);
  EXPECT_NEAR(s->brier, 0.0, 1e-12);
  for (const auto& [id, S] : s->shrinkage) EXPECT_NEAR(S, 0.0, 1e-9) << id;  // written = nominal model
}

TEST_F(HarnessRun, NoDiagnoseCommandIsUnavailable) {
  std::string report;
  auto s = Run("nodiagnose", &report);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kUnavailable) << s.status();
}

}  // namespace
}  // namespace aeromu::tunnel
