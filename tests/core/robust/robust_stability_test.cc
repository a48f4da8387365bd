// Robust stability (Eq. 14) and the robust flutter speed on the KTH lab wing.
#include "core/robust/robust_stability.h"

#include <chrono>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/core/robust/robust_test_util.h"

namespace aeromu::robust {
namespace {

using testing::KthLiftingLine;

std::vector<double> Range(double a, double b, double step) {
  std::vector<double> v;
  for (double u = a; u <= b + 1e-9; u += step) v.push_back(u);
  return v;
}

TEST(RobustFlutter, KthWingRobustSpeedBelowNominal) {
  const auto& sys = KthLiftingLine().system;
  UncertaintyModel unc = UncertaintyModel::Paper(sys.num_modes(), 7);
  unc.alpha = 0.13;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = ComputeRobustFlutterSpeed(sys, unc, Range(5.0, 30.0, 0.5));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_TRUE(r->nominal_speed_m_s && r->robust_speed_upper_m_s && r->robust_speed_lower_m_s);
  std::printf("nominal %.4f m/s %.4f Hz; robust upper %.4f m/s %.4f Hz, lower %.4f m/s %.4f Hz; %d mu evals, %.2f s\n",
              *r->nominal_speed_m_s, *r->nominal_frequency_hz, *r->robust_speed_upper_m_s,
              *r->robust_frequency_upper_hz, *r->robust_speed_lower_m_s, *r->robust_frequency_lower_hz,
              r->mu_evaluations, secs);
  for (const auto& s : r->sweep)
    std::printf("  u %.3f  upper %.4f @ %.3f Hz  lower %.4f @ %.3f Hz gap %.2e\n", s.speed_m_s, s.upper.value,
                s.upper.omega / 2 / std::numbers::pi, s.lower.value, s.lower.omega / 2 / std::numbers::pi,
                s.relative_gap);
  EXPECT_LT(*r->robust_speed_upper_m_s, *r->nominal_speed_m_s);
  EXPECT_LE(*r->robust_speed_upper_m_s, *r->robust_speed_lower_m_s + 1e-3);
}

}  // namespace
}  // namespace aeromu::robust
