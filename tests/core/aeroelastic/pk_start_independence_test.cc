// The p-k answer must not depend on the speeds asked for: the first flutter
// onset of the bundled wings and of the test wings is the same for sweeps
// starting anywhere from near zero to just below the onset and for steps of
// 0.1 to 2 m/s, with both theories. The reference is the independent
// determinant solve of Q(i omega, u) = 0 (Eq. (3); flutter_determinant.h), which
// shares no tracking with the p-k; tolerance 0.1 % in speed and frequency.
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/aero/aero_table_cache.h"
#include "core/aeroelastic/flutter_determinant.h"
#include "core/aeroelastic/pk_method.h"
#include "core/aeroelastic/typical_section.h"
#include "core/aeroelastic/wing_system.h"
#include "core/io/model_file.h"

namespace aeromu::aeroelastic {
namespace {

std::vector<double> Range(double a, double b, double step) {
  std::vector<double> v;
  for (int i = 0; a + i * step <= b + 1e-9; ++i) v.push_back(a + i * step);
  return v;
}

// A system as a job would build it for a sweep starting at `start` m/s.
using SystemFor = std::function<AeroelasticSystem(double start)>;

SystemFor Wing(const std::string& file, aero::Theory theory) {
  auto model = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/" + file);
  EXPECT_TRUE(model.ok()) << model.status();
  auto cache = std::make_shared<aero::AeroTableCache>();
  return [m = *model, cache, theory, file](double start) {
    WingSystemOptions o;
    o.theory = theory;
    o.min_speed_m_s = start;
    auto ws = BuildWingSystem(m, file, cache.get(), o);
    EXPECT_TRUE(ws.ok()) << ws.status();
    return ws->system;
  };
}

SystemFor HodgesPierce() {
  auto s = MakeTypicalSectionSystem(TypicalSection{});
  EXPECT_TRUE(s.ok()) << s.status();
  return [sys = *s](double) { return sys; };
}

struct Case {
  const char* name;
  SystemFor system;
  double u_guess;                  ///< Rough onset, to seed the reference determinant solve.
  std::vector<double> steps_m_s;
  std::vector<double> start_fractions;  ///< Sweep starts as fractions of the onset.
};

void ExpectStartAndStepIndependent(const Case& c) {
  // Reference: a coarse sweep locates the onset, the determinant solve pins it.
  const AeroelasticSystem base = c.system(0.5 * c.u_guess);
  auto coarse = SolvePk(base, Range(0.5 * c.u_guess, 1.5 * c.u_guess, 0.01 * c.u_guess));
  ASSERT_TRUE(coarse.ok()) << coarse.status();
  const FlutterCrossing* seed = FirstFlutterOnset(*coarse);
  ASSERT_NE(seed, nullptr) << c.name;
  auto ref = SolveFlutterDeterminant(base, seed->speed_m_s, 2.0 * std::numbers::pi * seed->frequency_hz);
  ASSERT_TRUE(ref.ok()) << ref.status();
  const double u_F = ref->speed_m_s, f_F = ref->frequency_hz;
  std::printf("%s: determinant flutter %.4f m/s, %.4f Hz\n", c.name, u_F, f_F);
  for (double step : c.steps_m_s) {
    for (double fraction : c.start_fractions) {
      // "Just below the onset": the first requested speed within one step of it.
      const double start = fraction < 1.0 ? fraction * u_F : u_F - 0.5 * step;
      const AeroelasticSystem sys = c.system(start);
      auto r = SolvePk(sys, Range(start, 1.15 * u_F, step));
      ASSERT_TRUE(r.ok()) << c.name << " start " << start << " step " << step << ": " << r.status();
      const FlutterCrossing* onset = FirstFlutterOnset(*r);
      ASSERT_NE(onset, nullptr) << c.name << " start " << start << " step " << step << ": no onset";
      EXPECT_NEAR(onset->speed_m_s, u_F, 1e-3 * u_F) << c.name << " start " << start << " step " << step;
      EXPECT_NEAR(onset->frequency_hz, f_F, 1e-3 * f_F) << c.name << " start " << start << " step " << step;
      EXPECT_EQ(onset->branch, seed->branch) << c.name << " start " << start << " step " << step;
      EXPECT_EQ(r->summary.unconverged_points, 0) << c.name << " start " << start << " step " << step;
    }
  }
}

const std::vector<double> kFractions = {0.02, 0.1, 0.3, 0.5, 0.57, 0.65, 0.8, 0.9, 1.0};

TEST(PkStartIndependence, KthLabWingStrip) {
  ExpectStartAndStepIndependent({"kth strip", Wing("kth-labwing.toml", aero::Theory::kStrip), 15.5,
                                 {0.1, 0.25, 0.5, 1.0, 2.0}, kFractions});
}

TEST(PkStartIndependence, KthLabWingLiftingLine) {
  ExpectStartAndStepIndependent({"kth lifting line", Wing("kth-labwing.toml", aero::Theory::kLiftingLine), 17.5,
                                 {0.1, 0.25, 0.5, 1.0, 2.0}, kFractions});
}

TEST(PkStartIndependence, GolandStrip) {
  ExpectStartAndStepIndependent(
      {"goland strip", Wing("goland.toml", aero::Theory::kStrip), 137.0, {0.5, 2.0}, {0.02, 0.5, 0.9, 1.0}});
}

TEST(PkStartIndependence, GolandLiftingLine) {
  ExpectStartAndStepIndependent({"goland lifting line", Wing("goland.toml", aero::Theory::kLiftingLine), 150.0,
                                 {0.5, 2.0}, {0.02, 0.5, 0.9, 1.0}});
}

TEST(PkStartIndependence, HodgesPierceTypicalSection) {
  // U_F / (b omega_theta) = 2.184 (docs/references.md, Typical section), b = 1 m, omega_theta = 100 rad/s.
  ExpectStartAndStepIndependent(
      {"typical section", HodgesPierce(), 218.4, {0.1, 1.0, 2.0}, {0.02, 0.3, 0.6, 0.9, 1.0}});
}

TEST(PkStartIndependence, KthSweepFromTenMetresPerSecond) {
  // The defect of issue 8: `flutter --speeds 10:20:1` found no crossing (two
  // branches had converged onto one root from the first speed on).
  const AeroelasticSystem sys = Wing("kth-labwing.toml", aero::Theory::kLiftingLine)(10.0);
  auto r = SolvePk(sys, Range(10.0, 20.0, 1.0));
  ASSERT_TRUE(r.ok()) << r.status();
  const FlutterCrossing* onset = FirstFlutterOnset(*r);
  ASSERT_NE(onset, nullptr);
  EXPECT_NEAR(onset->speed_m_s, 17.53, 0.01);  // the 5:30 sweep's onset (README, docs/robust.md)
  // Every branch on its own root at every requested speed.
  for (std::size_t i = 0; i < r->branches[0].points.size(); ++i)
    for (std::size_t a = 0; a < r->branches.size(); ++a)
      for (std::size_t b = a + 1; b < r->branches.size(); ++b)
        EXPECT_GT(std::abs(r->branches[a].points[i].p - r->branches[b].points[i].p), 1e-3)
            << "branches " << a + 1 << ", " << b + 1 << " at " << r->branches[a].points[i].speed_m_s;
}

TEST(PkStartIndependence, ASubRangeEqualsTheWholeSweepBitForBit) {
  // A chunk of speeds 12-20 of a 5-30 sweep (same table) has the same roots on
  // the same branches, bit for bit, and the same crossings inside it.
  const AeroelasticSystem sys = Wing("kth-labwing.toml", aero::Theory::kLiftingLine)(5.0);
  auto whole = SolvePk(sys, Range(5.0, 30.0, 0.25));
  auto part = SolvePk(sys, Range(12.0, 20.0, 0.25));
  ASSERT_TRUE(whole.ok() && part.ok());
  const std::size_t offset = 28;  // 12 m/s in the whole sweep
  ASSERT_EQ(whole->branches[0].points[offset].speed_m_s, part->branches[0].points[0].speed_m_s);
  for (std::size_t j = 0; j < part->branches.size(); ++j)
    for (std::size_t i = 0; i < part->branches[j].points.size(); ++i) {
      EXPECT_EQ(part->branches[j].points[i].p, whole->branches[j].points[offset + i].p) << j << " " << i;
    }
  std::vector<FlutterCrossing> inside;
  for (const FlutterCrossing& c : whole->crossings)
    if (c.speed_m_s > 12.0 && c.speed_m_s < 20.0) inside.push_back(c);
  ASSERT_EQ(inside.size(), part->crossings.size());
  for (std::size_t i = 0; i < inside.size(); ++i) {
    EXPECT_EQ(inside[i].branch, part->crossings[i].branch);
    EXPECT_NEAR(inside[i].speed_m_s, part->crossings[i].speed_m_s, 1e-8 * inside[i].speed_m_s);
  }
}

TEST(PkStartIndependence, RepeatedInVacuumFrequenciesAreSeparated) {
  // Two modes at the same in-vacuum frequency 10 rad/s coupled by a real,
  // k-independent aerodynamic stiffness A = [[0, 1], [1, 0]]: the exact roots
  // are p = i sqrt(100 -+ q) (zeta = 0), one per branch. Both branches start
  // from the same guess, so one of them must be moved off the other's root.
  AeroelasticSystem s;
  s.Omega = Eigen::Vector2d(10.0, 10.0);
  s.f = Eigen::VectorXd::Zero(2);
  s.C = Eigen::MatrixXd::Zero(0, 2);
  s.density = 1.0;
  s.b_ref = 1.0;
  s.aero = [](double k) -> StatusOr<aero::GeneralizedForces> {
    aero::GeneralizedForces g;
    g.k = k;
    g.A = Eigen::MatrixXcd::Zero(2, 2);
    g.A(0, 1) = g.A(1, 0) = 1.0;
    g.a = Eigen::VectorXcd::Zero(2);
    return g;
  };
  auto r = SolvePk(s, Range(1.0, 4.0, 1.0));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_GE(r->summary.reseeds, 1);
  for (std::size_t i = 0; i < r->branches[0].points.size(); ++i) {
    const double q = 0.5 * r->branches[0].points[i].speed_m_s * r->branches[0].points[i].speed_m_s;
    double lo = std::min(r->branches[0].points[i].p.imag(), r->branches[1].points[i].p.imag());
    double hi = std::max(r->branches[0].points[i].p.imag(), r->branches[1].points[i].p.imag());
    EXPECT_NEAR(lo, std::sqrt(100.0 - q), 1e-8 * 10.0);
    EXPECT_NEAR(hi, std::sqrt(100.0 + q), 1e-8 * 10.0);
  }
}

}  // namespace
}  // namespace aeromu::aeroelastic
