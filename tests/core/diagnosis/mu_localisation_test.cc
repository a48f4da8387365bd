// mu_val per uncertainty-block group (mu_localisation.h) against a perturbation
// of known size: data made by solving the wing with mode 2's load column scaled by
// 1 + delta (the method-independent modal participation, perturbed_system.h)
// must need exactly |delta| of group "mode 2" alone -- one complex scalar block,
// so mu is |M| and one point's required norm is the unique delta that reproduces
// it (Eq. (13)); the data come from the direct FRF solve, not from the LFT.
#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "core/aeroelastic/frequency_response.h"
#include "core/aeroelastic/wing_system.h"
#include "core/diagnosis/mu_localisation.h"
#include "core/robust/perturbed_system.h"
#include "tests/common/kth_model.h"

namespace aeromu::diagnosis {
namespace {

using cd = std::complex<double>;

// The KTH wing on the lifting line, its circulation decomposition dropped, so that
// the groups are whole load columns (as on the lattice).
aeroelastic::AeroelasticSystem ColumnSystem() {
  auto ws = aeroelastic::BuildWingSystem(testing::KthModel(), "", nullptr, {});
  EXPECT_TRUE(ws.ok()) << ws.status();
  aeroelastic::AeroelasticSystem s = ws->system;
  s.decomposition = nullptr;
  return s;
}

const UncertaintyGroup& Group(const std::vector<UncertaintyGroup>& groups, const std::string& name) {
  for (const auto& g : groups)
    if (g.group == name) return g;
  ADD_FAILURE() << "no group " << name;
  return groups.front();
}

TEST(MuLocalisation, GroupsAreEachModeTheFlapAndAll) {
  const aeroelastic::AeroelasticSystem s = ColumnSystem();
  const std::vector<UncertaintyGroup> g = UncertaintyGroups(s, 5);
  ASSERT_EQ(g.size(), static_cast<std::size_t>(s.num_modes() + 2));
  EXPECT_EQ(g[0].group, "mode 1");
  EXPECT_EQ(g[0].uncertainty, "1:1");
  EXPECT_EQ(g[s.num_modes()].group, "flap");
  EXPECT_EQ(g.back().group, "all");
  EXPECT_EQ(g.back().model.num_parameters(), s.num_modes() + 1);
  // With circulation coefficients: the paper's first three terms of each.
  auto ws = aeroelastic::BuildWingSystem(testing::KthModel(), "", nullptr, {});
  ASSERT_TRUE(ws.ok());
  const std::vector<UncertaintyGroup> gc = UncertaintyGroups(ws->system, 5);
  EXPECT_EQ(gc[1].uncertainty, "2:1-3");
  EXPECT_EQ(gc[1].model.num_parameters(), 3);
  EXPECT_EQ(gc.back().model.num_parameters(), 3 * (ws->system.num_modes() + 1));
}

TEST(MuLocalisation, TheGroupThatMadeTheDataNeedsExactlyItsDelta) {
  const aeroelastic::AeroelasticSystem s = ColumnSystem();
  const std::vector<UncertaintyGroup> groups = UncertaintyGroups(s, 1);
  const UncertaintyGroup& mode2 = Group(groups, "mode 2");
  const cd delta = std::polar(0.2, 0.7);
  auto truth = robust::PerturbedSystem(s, mode2.model, Eigen::VectorXcd::Constant(1, delta));
  ASSERT_TRUE(truth.ok()) << truth.status();
  std::vector<robust::MeasuredFrf> points;
  for (double u : {6.0, 12.0}) {
    const std::vector<double> f = {2.0, 4.5, 7.0, 11.0, 14.0};
    auto frf = aeroelastic::ComputeFrf(*truth, u, f);
    ASSERT_TRUE(frf.ok()) << frf.status();
    for (int r = 0; r < frf->g.rows(); ++r)
      for (std::size_t i = 0; i < f.size(); ++i) points.push_back({u, f[i], r, frf->g(r, static_cast<int>(i)), 0.99});
  }
  const MuValGroup m2 = TestGroup(s, mode2, points);
  ASSERT_TRUE(m2.error.empty()) << m2.error;
  EXPECT_NEAR(m2.alpha_required, 0.2, 1e-6);
  EXPECT_NEAR(m2.alpha_required_lower_bound, 0.2, 1e-6);
  // Every group holding mode 2 can do with 0.2 (the upper bound of mu is not below the true mu).
  const MuValGroup all = TestGroup(s, Group(groups, "all"), points);
  EXPECT_LE(all.alpha_required_lower_bound, 0.2 * (1.0 + 1e-6));
  // No other single column mimics mode 2's at every point with as little.
  for (const auto& g : groups) {
    if (g.group == "mode 2" || g.group == "all") continue;
    const MuValGroup r = TestGroup(s, g, points);
    ASSERT_TRUE(r.error.empty()) << g.group << ": " << r.error;
    EXPECT_GT(r.alpha_required, 0.3) << g.group;  // measured: the flap 0.352, modes 1, 3-5 12.9-80.7
  }
  // The noise block of a coherence of 0.99 over 29 averages lowers the need, never raises it.
  const MuValGroup noisy = TestGroup(s, mode2, points, LocalisationOptions(29, static_cast<int>(points.size())));
  ASSERT_TRUE(noisy.error.empty()) << noisy.error;
  EXPECT_LE(noisy.alpha_required, 0.2 * (1.0 + 1e-6));
  EXPECT_GT(noisy.alpha_required, 0.1);
}

TEST(MuLocalisation, PointsAreEachCellsWorstMovedByTheWindowsBias) {
  DataSet d;
  d.speeds_m_s = {6.0};
  d.held_out = {false};
  d.frequency_hz = {{1.0, 1.5, 3.0, 3.5}};  // two lines in each of the bands [1, 2) and [2, 3.5]
  d.sensor_names = {"y1"};
  d.sensor_rows = {0};
  const std::vector<cd> g = {{1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}, {4.0, 0.0}};
  const std::vector<cd> windowed = {{1.1, 0.0}, {1.0, 0.0}, {3.0, 0.1}, {4.0, 0.0}};
  const std::vector<cd> exact = {{1.0, 0.0}, {2.0, 0.0}, {6.0, 0.0}, {4.0, 0.0}};
  for (int i = 0; i < 4; ++i) d.points.push_back({0, i, 0, g[i], 0.9, 0.01});
  const std::vector<robust::MeasuredFrf> p = LocalisationPoints(d, exact, windowed, 1);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].frequency_hz, 1.5);  // |z| 100 against 10
  EXPECT_NEAR(std::abs(p[0].g - cd(4.0, 0.0)), 0.0, 1e-12);  // 2 x 2 / 1
  EXPECT_DOUBLE_EQ(p[1].frequency_hz, 3.0);  // |z| 10 against 0
  EXPECT_NEAR(std::abs(p[1].g - cd(3.0, 0.0) * 6.0 / cd(3.0, 0.1)), 0.0, 1e-12);
  EXPECT_EQ(LocalisationPoints(d, exact, windowed, 2).size(), 4u);
  EXPECT_TRUE(LocalisationPoints(d, exact, windowed, 0).empty());
}

}  // namespace
}  // namespace aeromu::diagnosis
