// `aeromu diagnose` against the diagnose contract: bad data is refused with the
// row or field named (exit 2), and the written model reproduces the "after"
// figures through `aeromu frf` and `aeromu flutter`.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/common/cli_run.h"

namespace {

using aeromu::testing::RunCli;
using nlohmann::json;

const std::string kModel = std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml";

std::string Tmp(const std::string& name) { return ::testing::TempDir() + "/diag_" + name; }

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The CSV of `model`'s FRFs (aeromu frf) at the speeds, coherence g2 on every row.
std::string FrfCsv(const std::string& model, const std::vector<double>& speeds, const std::string& freqs) {
  std::ostringstream csv;
  csv << "speed_m_s,frequency_hz,sensor,re,im,coherence\n";
  csv.precision(17);
  for (double u : speeds) {
    std::ostringstream args;
    args << "frf " << model << " --speed " << u << " --freqs " << freqs << " --json";
    const auto r = RunCli(args.str());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    for (const auto& s : j["sensors"])
      for (const auto& p : s["points"])
        csv << u << "," << p["frequency_hz"].get<double>() << "," << s["name"].get<std::string>() << ","
            << p["re"].get<double>() << "," << p["im"].get<double>() << ",0.95\n";
  }
  return csv.str();
}

TEST(CliDiagnose, BadDataNamesRowOrField) {
  const std::string head = "speed_m_s,frequency_hz,sensor,re,im,coherence\n";
  struct Case {
    std::string csv, args, expect;
  };
  const std::vector<Case> cases = {
      {head + "6,1,y1,1e-3,0,0.9\n6,2,y1,1e-3,0,0.9\n", "", "single airspeed"},
      {head + "6,1,y1,1e-3,0,0.9\n9,1,y7,1e-3,0,0.9\n", "", "row 2: sensor = \"y7\""},
      {head + "6,1,y1,1e-3,0,0.9\n9,1,y1,1e-3,0,1.5\n", "", "coherence = 1.5"},
      {head + "6,1,y1,nan,0,0.9\n9,1,y1,1e-3,0,0.9\n", "", "re"},
      {head + "6,1,y1,1e-3,0,0.9\n9,1,y1,1e-3,0,0.9\n", "--holdout 14", "--holdout 14: no data at 14 m/s"},
      {head + "6,1,y1,1e-3,0,0.9\n6,1,y2,1e-3,0,0.9\n9,1,y1,1e-3,0,0.9\n", "", "speed 9 m/s has no data for sensor \"y2\""},
      {head + "6,1,y1,1e-3,0,0.9\n9,1,y1,1e-3,0,0.9\n", "--candidates actuator,gremlins",
       "--candidates \"actuator,gremlins\": \"gremlins\" is not an effect (end_plates, "},
      {head + "6,1,y1,1e-3,0,0.9\n9,1,y1,1e-3,0,0.9\n", "--candidates actuator,actuator",
       "diagnosis.candidates[1] = \"actuator\": listed twice"},
      {head + "6,1,y1,1e-3,0,0.9\n9,1,y1,1e-3,0,0.9\n", "--aero-correction cubic",
       "--aero-correction \"cubic\": must be none, common, per-mode or per-term"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string f = Tmp("bad" + std::to_string(i++) + ".csv");
    Write(f, c.csv);
    const auto r = RunCli("diagnose " + kModel + " --data " + f + " --averages 29 " + c.args + " --json");
    EXPECT_EQ(r.exit_code, 2) << c.expect << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("aeromu: error:"), std::string::npos) << r.err;
  }
}

// Through the theory the diagnosis ran on: the model's own lifting line (the data's
// theory: an identity check, the gap closes) and the default doublet lattice (the
// written model carries theory = "dlm"; the lifting line's own error stays).
class CliDiagnoseTheory : public ::testing::TestWithParam<std::string> {};

TEST_P(CliDiagnoseTheory, WrittenModelReproducesTheAfterFigures) {
  const std::string theory = GetParam();
  const bool identity = theory == "lifting-line";
  // Truth: the KTH model with a 10 ms latency on every sensor.
  std::ifstream in(kModel);
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  for (std::size_t p = 0; (p = toml.find("[[sensors]]\n", p)) != std::string::npos; p += 12)
    toml.insert(p + 12, "delay_s = 0.01\n");
  const std::string truth = Tmp("truth.toml");
  Write(truth, toml);
  const std::string data = Tmp("data_" + theory + ".csv"), written = Tmp("written_" + theory + ".toml");
  Write(data, FrfCsv(truth, {6, 9, 12, 14}, "0.5:15:0.25"));
  const auto r = RunCli("diagnose " + kModel + " --data " + data + (identity ? " --theory lifting-line" : "") +
                        " --averages 29 --holdout 14 --window none --json --write-model " + written);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["theory"], theory);
  EXPECT_EQ(j["diagnosis"]["effects"][0], "sensor_delay");
  {
    std::ifstream w(written);
    std::stringstream wt;
    wt << w.rdbuf();
    EXPECT_NE(wt.str().find("theory = \"" + theory + "\""), std::string::npos) << wt.str().substr(0, 400);
  }
  // held_out_chi2 "after" from `aeromu frf` of the written model at 14 m/s.
  const auto f = RunCli("frf " + written + " --speed 14 --freqs 0.5:15:0.25 --json");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const json g = json::parse(f.out);
  std::ifstream csv(data);
  std::string line;
  std::getline(csv, line);
  double chi2 = 0.0;
  int n = 0;
  while (std::getline(csv, line)) {
    double u, fr, re, im, c;
    char sensor[8];
    if (std::sscanf(line.c_str(), "%lf,%lf,%7[^,],%lf,%lf,%lf", &u, &fr, sensor, &re, &im, &c) != 6 || u != 14.0) continue;
    for (const auto& s : g["sensors"]) {
      if (s["name"] != sensor) continue;
      for (const auto& p : s["points"])
        if (std::abs(p["frequency_hz"].get<double>() - fr) < 1e-9) {
          const double dr = re - p["re"].get<double>(), di = im - p["im"].get<double>();
          chi2 += (dr * dr + di * di) / ((re * re + im * im) * (1 - c) / (c * 29));
          ++n;
        }
    }
  }
  ASSERT_GT(n, 200);
  const double after = j["shrinkage"]["held_out_chi2"]["after"].get<double>();
  EXPECT_NEAR(chi2 / n, after, 1e-6 * std::max(1.0, after));
  EXPECT_LT(after, (identity ? 0.1 : 0.5) * j["shrinkage"]["held_out_chi2"]["before"].get<double>());
  // The flutter point "after" from `aeromu flutter` of the written model.
  const auto fl = RunCli("flutter " + written + " --speeds 3:42:0.25 --json");
  ASSERT_EQ(fl.exit_code, 0) << fl.err;
  const json k = json::parse(fl.out);
  ASSERT_TRUE(k["flutter"].is_array() && !k["flutter"].empty()) << fl.out.substr(0, 300);
  const json& c0 = k["flutter"][0];
  // Both are refined crossings of the same p-k branches; the speed grids differ.
  EXPECT_NEAR(c0["speed_m_s"].get<double>(), j["shrinkage"]["flutter"]["after"]["speed_m_s"].get<double>(), 1e-6 * 17.5);
}

INSTANTIATE_TEST_SUITE_P(Theories, CliDiagnoseTheory, ::testing::Values("lifting-line", "dlm"),
                         [](const auto& info) { return info.param == "dlm" ? std::string("Dlm") : std::string("LiftingLine"); });

}  // namespace
