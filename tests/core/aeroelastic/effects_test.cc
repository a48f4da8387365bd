// The physical effects beyond the paper's model (model-format.md) as they act in
// the aeroelastic system: each against an identity that must hold exactly, or an
// analytic value, and each acting only where it physically acts (docs/physical-effects.md).
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/aero/strip_theory.h"
#include "core/aeroelastic/flutter_determinant.h"
#include "core/aeroelastic/frequency_response.h"
#include "core/aeroelastic/pk_method.h"
#include "core/aeroelastic/tunnel_blockage.h"
#include "core/aeroelastic/typical_section.h"
#include "core/aeroelastic/wing_system.h"
#include "core/io/model_file.h"

namespace aeromu::aeroelastic {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

WingModel Kth() {
  auto m = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
  EXPECT_TRUE(m.ok()) << m.status();
  return *m;
}

WingSystem Build(const WingModel& m, aero::Theory theory) {
  WingSystemOptions o;
  o.theory = theory;
  o.min_speed_m_s = 4.0;
  o.max_omega = 2.0 * kPi * 20.0;
  auto ws = BuildWingSystem(m, io::ModelContentHash(m), nullptr, o);
  EXPECT_TRUE(ws.ok()) << ws.status();
  return *ws;
}

std::vector<double> Freqs() {
  std::vector<double> f;
  for (double x = 0.5; x <= 12.0; x += 0.37) f.push_back(x);
  return f;
}

FrfResult Frf(const AeroelasticSystem& s, double u) {
  auto r = ComputeFrf(s, u, Freqs());
  EXPECT_TRUE(r.ok()) << r.status();
  return *r;
}

std::vector<double> Speeds(double lo, double hi, double step) {
  std::vector<double> v;
  for (double u = lo; u <= hi + 1e-9; u += step) v.push_back(u);
  return v;
}

// --- modal damping -----------------------------------------------------------

// A list equal to the scalar gives the same system bit for bit; a list whose tail
// is missing repeats its last value.
TEST(ModalDamping, ListWithMissingTailRepeatsTheLastValue) {
  WingModel a = Kth(), b = Kth(), c = Kth();
  a.structure.modal_damping = {0.004};
  b.structure.modal_damping = {0.004, 0.004, 0.004, 0.004, 0.004};
  c.structure.modal_damping = {0.01, 0.02};
  const WingSystem sa = Build(a, aero::Theory::kStrip), sb = Build(b, aero::Theory::kStrip),
                   sc = Build(c, aero::Theory::kStrip);
  EXPECT_EQ(sa.system.zeta, sb.system.zeta);
  EXPECT_EQ(Frf(sa.system, 12.0).g, Frf(sb.system, 12.0).g);
  ASSERT_EQ(sc.system.zeta.size(), 5);
  EXPECT_EQ(sc.system.zeta(0), 0.01);
  for (int j = 1; j < 5; ++j) EXPECT_EQ(sc.system.zeta(j), 0.02) << j;
}

// Two uncoupled modes without aerodynamics: the roots of Eq. (1) are exactly
// p_j = omega_j (-zeta_j +- i sqrt(1 - zeta_j^2)), and the receptance of mode j,
// 1/(omega_j^2 - omega^2 + 2 i zeta_j omega_j omega), has the half-power
// bandwidth 2 zeta_j omega_j sqrt(1 - zeta_j^2)... to O(zeta^2): changing zeta_2
// changes only mode 2's root and peak width; mode 1's are unchanged.
TEST(ModalDamping, ChangesOnlyItsOwnModesPeakWidth) {
  AeroelasticSystem s;
  s.Omega = Eigen::Vector2d(10.0, 30.0);
  s.f = Eigen::VectorXd::Zero(2);
  s.C = Eigen::MatrixXd::Identity(2, 2);
  s.density = 1.0;
  s.b_ref = 1.0;
  s.aero = [](double k) -> StatusOr<aero::GeneralizedForces> {
    aero::GeneralizedForces g;
    g.k = k;
    g.A = Eigen::MatrixXcd::Zero(2, 2);
    g.a = Eigen::VectorXcd::Ones(2);  // unit modal force per q and rad
    return g;
  };
  for (const Eigen::Vector2d& zeta : {Eigen::Vector2d(0.01, 0.01), Eigen::Vector2d(0.01, 0.05)}) {
    s.zeta = zeta;
    auto pk = SolvePk(s, {1.0, 2.0});
    ASSERT_TRUE(pk.ok()) << pk.status();
    for (int j = 0; j < 2; ++j) {
      const cd p = pk->branches[j].points.back().p;
      EXPECT_NEAR(p.real(), -zeta(j) * s.Omega(j), 1e-9 * s.Omega(j)) << j;
      EXPECT_NEAR(p.imag(), s.Omega(j) * std::sqrt(1.0 - zeta(j) * zeta(j)), 1e-9 * s.Omega(j)) << j;
    }
    // Half-power points of |y_j / delta| around omega_j: width 2 zeta_j omega_j (1 + O(zeta^2)).
    const double u = 1.0;  // q = 1/2: y_j = q / (omega_j^2 - omega^2 + 2 i zeta_j omega_j omega)
    for (int j = 0; j < 2; ++j) {
      const double w0 = s.Omega(j);
      auto mag = [&](double w) {
        auto r = ComputeFrf(s, u, {w / (2.0 * kPi)}, {j});
        return std::abs(r->g(0, 0));
      };
      double peak = 0.0, w_peak = w0;
      for (double w = 0.8 * w0; w <= 1.2 * w0; w += 1e-4 * w0)
        if (mag(w) > peak) peak = mag(w), w_peak = w;
      auto crossing = [&](double lo, double hi) {  // |g| = peak / sqrt(2) between lo and hi
        for (int it = 0; it < 80; ++it) {
          const double m = 0.5 * (lo + hi);
          ((mag(m) > peak / std::sqrt(2.0)) == (mag(lo) > peak / std::sqrt(2.0)) ? lo : hi) = m;
        }
        return 0.5 * (lo + hi);
      };
      const double width = crossing(w_peak, 1.5 * w0) - crossing(0.5 * w0, w_peak);
      EXPECT_NEAR(width / (2.0 * zeta(j) * w0), 1.0, 2.0 * zeta(j) * zeta(j) + 1e-6) << j;
    }
  }
}

// --- flap servo and sensor latency ----------------------------------------------

// With an actuator the FRF is y/delta_cmd = H_a(i omega) y/delta exactly, with
// H_a = w_n^2 / (w_n^2 - omega^2 + 2 i zeta w_n omega) e^{-i omega tau}: at
// omega = w_n, |H_a| = 1/(2 zeta) and its phase -pi/2 - w_n tau (analytic).
// The p-k roots (flutter of the prescribed-flap system) are unchanged bit for bit.
TEST(FlapActuator, MultipliesTheFrfAndLeavesTheFlutterAlone) {
  FlapActuator act;
  act.natural_frequency_hz = 6.0;
  act.damping_ratio = 0.35;
  act.delay_s = 0.004;
  const double wn = 2.0 * kPi * 6.0;
  EXPECT_NEAR(std::abs(act.Response(wn)), 1.0 / 0.7, 1e-12);
  EXPECT_NEAR(std::remainder(std::arg(act.Response(wn)) - (-kPi / 2.0 - wn * 0.004), 2.0 * kPi), 0.0, 1e-12);
  EXPECT_EQ(act.Response(0.0), cd(1.0));

  WingModel nominal = Kth(), with = Kth();
  with.actuator = act;
  const WingSystem a = Build(nominal, aero::Theory::kStrip), b = Build(with, aero::Theory::kStrip);
  const FrfResult ga = Frf(a.system, 14.0), gb = Frf(b.system, 14.0);
  for (std::size_t i = 0; i < ga.frequency_hz.size(); ++i) {
    const cd h = act.Response(2.0 * kPi * ga.frequency_hz[i]);
    for (int s = 0; s < ga.g.rows(); ++s)
      EXPECT_LT(std::abs(gb.g(s, i) - h * ga.g(s, i)), 1e-13 * std::abs(ga.g(s, i))) << s << " " << i;
  }
  auto pa = SolvePk(a.system, Speeds(5.0, 25.0, 1.0)), pb = SolvePk(b.system, Speeds(5.0, 25.0, 1.0));
  ASSERT_TRUE(pa.ok() && pb.ok());
  ASSERT_EQ(pa->crossings.size(), pb->crossings.size());
  for (std::size_t c = 0; c < pa->crossings.size(); ++c)
    EXPECT_EQ(pa->crossings[c].speed_m_s, pb->crossings[c].speed_m_s);

  // Delay 0 and no servo dynamics: the nominal FRF bit for bit.
  with.actuator = FlapActuator{};
  EXPECT_EQ(Frf(Build(with, aero::Theory::kStrip).system, 14.0).g, ga.g);
}

// A sensor latency tau_s changes only that sensor's phase, by exactly -omega tau_s
// (magnitudes equal to round-off, other sensors bit for bit); tau = 0 is the nominal FRF.
TEST(SensorDelay, IsAPhaseLinearInFrequencyOnThatSensorOnly) {
  WingModel nominal = Kth(), with = Kth();
  with.structure.sensors[1].delay_s = 0.012;
  const FrfResult ga = Frf(Build(nominal, aero::Theory::kStrip).system, 10.0);
  const FrfResult gb = Frf(Build(with, aero::Theory::kStrip).system, 10.0);
  for (std::size_t i = 0; i < ga.frequency_hz.size(); ++i) {
    const double w = 2.0 * kPi * ga.frequency_hz[i];
    for (int s = 0; s < ga.g.rows(); ++s) {
      if (s != 1) {
        EXPECT_EQ(gb.g(s, i), ga.g(s, i));
        continue;
      }
      EXPECT_NEAR(std::abs(gb.g(s, i)) / std::abs(ga.g(s, i)), 1.0, 1e-14);
      EXPECT_NEAR(std::remainder(std::arg(gb.g(s, i) / ga.g(s, i)) + w * 0.012, 2.0 * kPi), 0.0, 1e-12);
    }
  }
  with.structure.sensors[1].delay_s = 0.0;
  EXPECT_EQ(Frf(Build(with, aero::Theory::kStrip).system, 10.0).g, ga.g);
}

// A latency spread uniformly over [tau - D/2, tau + D/2] within the record
// (exposure, clock drift) is the average of exp(-i omega t) over that interval:
// checked against a 2001-point midpoint average of the pure-delay FRFs (its error
// (omega D)^2 / (24 n^2) < 1e-7 relative up to 50 Hz), magnitudes not above the
// pure delay's, D = 0 the pure delay.
TEST(SensorDelaySpread, IsTheAverageOfPureDelaysOverTheSpread) {
  const double tau = 0.010, D = 0.012;
  WingModel pure = Kth(), spread = Kth();
  pure.structure.sensors[2].delay_s = tau;
  spread.structure.sensors[2].delay_s = tau;
  spread.structure.sensors[2].delay_spread_s = D;
  const FrfResult gp = Frf(Build(pure, aero::Theory::kStrip).system, 10.0);
  const FrfResult gs = Frf(Build(spread, aero::Theory::kStrip).system, 10.0);
  const int n = 2001;
  for (std::size_t i = 0; i < gp.frequency_hz.size(); ++i) {
    const double w = 2.0 * kPi * gp.frequency_hz[i];
    std::complex<double> avg = 0.0;
    for (int j = 0; j < n; ++j) avg += std::polar(1.0, -w * (-0.5 * D + D * (j + 0.5) / n));
    avg /= static_cast<double>(n);
    EXPECT_LT(std::abs(gs.g(2, i) - gp.g(2, i) * avg), 1e-7 * std::abs(gp.g(2, i)));
    EXPECT_LE(std::abs(gs.g(2, i)), std::abs(gp.g(2, i)) * (1.0 + 1e-15));
    EXPECT_EQ(gs.g(0, i), gp.g(0, i));
  }
  spread.structure.sensors[2].delay_spread_s = 0.0;
  EXPECT_EQ(Frf(Build(spread, aero::Theory::kStrip).system, 10.0).g, gp.g);
}

// --- tunnel blockage -------------------------------------------------------------

// Blockage dq is the speed change u -> u sqrt(1 + dq) of every aerodynamic term
// at the same density: the FRF at u with dq equals the FRF at u sqrt(1 + dq)
// without (strip and lifting line; both read the same table point, so to
// round-off), and the p-k flutter speed divides by sqrt(1 + dq).
TEST(TunnelBlockage, IsASpeedChange) {
  const double dq = 0.12, s = std::sqrt(1.0 + dq);
  for (aero::Theory theory : {aero::Theory::kStrip, aero::Theory::kLiftingLine}) {
    WingModel nominal = Kth(), blocked = Kth();
    blocked.aero.blockage = dq;
    const WingSystem a = Build(nominal, theory), b = Build(blocked, theory);
    const FrfResult ga = Frf(a.system, 12.0 * s), gb = Frf(b.system, 12.0);
    EXPECT_LT((ga.g - gb.g).norm(), 1e-12 * ga.g.norm()) << aero::TheoryName(theory);
    auto pa = SolvePk(a.system, Speeds(6.0, 30.0, 0.5)), pb = SolvePk(b.system, Speeds(6.0, 30.0, 0.5));
    ASSERT_TRUE(pa.ok() && pb.ok());
    ASSERT_FALSE(pa->crossings.empty());
    ASSERT_FALSE(pb->crossings.empty());
    EXPECT_NEAR(pb->crossings.front().speed_m_s, pa->crossings.front().speed_m_s / s,
                1e-7 * pa->crossings.front().speed_m_s)
        << aero::TheoryName(theory);
    EXPECT_NEAR(pb->crossings.front().frequency_hz, pa->crossings.front().frequency_hz,
                1e-7 * pa->crossings.front().frequency_hz);
  }
}

// Hodges & Pierce typical section (Theodorsen in closed form, no table): the
// determinant flutter speed with blockage is U_F / sqrt(1 + dq) with the same
// frequency, U_F / (b omega_theta) = 2.1839 (docs/references.md, Typical section).
TEST(TunnelBlockage, TypicalSectionFlutterSpeedDividesBySqrtOnePlusDq) {
  TypicalSection ts;
  auto nominal = MakeTypicalSectionSystem(ts);
  ASSERT_TRUE(nominal.ok());
  AeroelasticSystem blocked = *nominal;
  ASSERT_TRUE(ApplyBlockage(0.2, &blocked).ok());
  const double uref = ts.b * ts.omega_theta;
  auto a = SolveFlutterDeterminant(*nominal, 2.0 * uref, 0.6 * ts.omega_theta);
  auto b = SolveFlutterDeterminant(blocked, 2.0 * uref, 0.6 * ts.omega_theta);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a->speed_m_s / uref, 2.1839, 2e-3 * 2.1839);
  EXPECT_NEAR(b->speed_m_s * std::sqrt(1.2), a->speed_m_s, 1e-9 * a->speed_m_s);
  EXPECT_NEAR(b->omega, a->omega, 1e-9 * a->omega);
  // dq = 0 leaves the system untouched; dq <= -1 is refused naming the key.
  AeroelasticSystem same = *nominal;
  ASSERT_TRUE(ApplyBlockage(0.0, &same).ok());
  EXPECT_EQ((*same.aero(0.3)).A, (*nominal->aero(0.3)).A);
  const Status bad = ApplyBlockage(-1.0, &same);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("aero.blockage"), std::string::npos);
}

// --- flap effectiveness -----------------------------------------------------------

// eta acts on the flap column a(ik) only: A, hence every p-k root, is the same
// bit for bit; eta = 1 gives the nominal a bit for bit (any lag).
TEST(FlapEffectiveness, ActsOnTheFlapColumnOnly) {
  for (aero::Theory theory : {aero::Theory::kStrip, aero::Theory::kLiftingLine}) {
    WingModel nominal = Kth(), reduced = Kth(), one = Kth();
    reduced.structure.flap->effectiveness = 0.6;
    reduced.structure.flap->effectiveness_lag = 1.5;
    one.structure.flap->effectiveness_lag = 3.0;  // eta = 1: the lag has nothing to delay
    const WingSystem a = Build(nominal, theory), b = Build(reduced, theory), c = Build(one, theory);
    for (double k : {0.0, 0.1, 0.7}) {
      auto ga = a.system.aero(k), gb = b.system.aero(k), gc = c.system.aero(k);
      ASSERT_TRUE(ga.ok() && gb.ok() && gc.ok());
      EXPECT_EQ(gb->A, ga->A) << aero::TheoryName(theory) << " k = " << k;
      EXPECT_EQ(gc->a, ga->a);
      EXPECT_GT((gb->a - ga->a).norm(), 0.05 * ga->a.norm());
    }
    auto pa = SolvePk(a.system, Speeds(6.0, 24.0, 2.0)), pb = SolvePk(b.system, Speeds(6.0, 24.0, 2.0));
    ASSERT_TRUE(pa.ok() && pb.ok());
    for (int j = 0; j < a.system.num_modes(); ++j)
      for (std::size_t i = 0; i < pa->branches[j].points.size(); ++i)
        EXPECT_EQ(pa->branches[j].points[i].p, pb->branches[j].points[i].p);
  }
}

// Steady flap lift per unit span and dynamic pressure of thin-airfoil theory:
// c_l,delta = 2 (pi - theta_h + sin theta_h) = 2 T10 with cos theta_h = c (Abbott &
// von Doenhoff, Theory of Wing Sections, §4.7; T10 = sqrt(1 - c^2) + acos c), so
// L/q = 2b 2 T10; at k = 0 all of it is circulatory and scales by eta. At k > 0
// with lag: a(eta) - a(1) = (eta(k) - 1) (a(1) - a(0)), a(0) (eta = 0) being the
// noncirculatory flap column alone, eta(k) = 1 - (1 - eta) exp(-i k lag c_f / b).
TEST(FlapEffectiveness, ScalesTheCirculatoryFlapLiftWithConvectiveLag) {
  WingModel m1 = Kth(), m0 = Kth(), me = Kth();
  m0.structure.flap->effectiveness = 0.0;
  me.structure.flap->effectiveness = 0.7;
  me.structure.flap->effectiveness_lag = 2.0;
  // Strip forces computed directly (the table's spline would add its 1e-7 error).
  const WingSystem s1 = Build(m1, aero::Theory::kStrip);
  const double b = 0.175, hinge = m1.structure.flap->hinge, c = 2.0 * hinge - 1.0;
  const double flap_chord_per_b = 1.0 - c;  // c_f / b
  for (double k : {0.0, 0.2, 0.9}) {
    auto f1 = aero::ComputeStripForces(m1.structure, s1.modal, b, k);
    auto f0 = aero::ComputeStripForces(m0.structure, s1.modal, b, k);
    auto fe = aero::ComputeStripForces(me.structure, s1.modal, b, k);
    ASSERT_TRUE(f1.ok() && f0.ok() && fe.ok());
    EXPECT_EQ(fe->A, f1->A);
    // Uniform chord: local k = k (b = b_ref), omega tau = k lag c_f / b.
    const cd eta_k = 1.0 - 0.3 * std::exp(cd(0.0, -k * 2.0 * flap_chord_per_b));
    EXPECT_LT((fe->a - f1->a - (eta_k - 1.0) * (f1->a - f0->a)).norm(), 1e-13 * f1->a.norm()) << k;
  }
  // The steady flap lift against thin-airfoil theory, through strip theory: a
  // rigid plunge "mode" (w = 1 outboard of the first node) under a flap on
  // [0.4, 1.6] m gets a = eta 4 b T10 (1.2 m) at k = 0.
  structure::WingStructure w = m1.structure;
  w.flap->y_start = 0.4;
  w.flap->effectiveness = 0.7;
  structure::ModalModel plunge;
  plunge.node_y = Eigen::VectorXd::LinSpaced(17, 0.0, 1.6);
  plunge.omega = Eigen::VectorXd::Ones(1);
  plunge.zeta = Eigen::VectorXd::Zero(1);
  plunge.Phi = Eigen::MatrixXd::Zero(48, 1);
  for (int node = 1; node <= 16; ++node) plunge.Phi(3 * (node - 1), 0) = 1.0;
  auto strip = aero::ComputeStripForces(w, plunge, b, 0.0);
  ASSERT_TRUE(strip.ok()) << strip.status();
  const double T10 = std::sqrt(1.0 - c * c) + std::acos(c);
  EXPECT_NEAR(strip->a(0).real(), 0.7 * 4.0 * b * T10 * 1.2, 1e-10);
  EXPECT_NEAR(strip->a(0).imag(), 0.0, 1e-12);
}

// --- end plate ---------------------------------------------------------------------

// A tip end plate moves the lifting line towards 2-D flow: the KTH wing's p-k
// flutter speed with a 0.2 m plate (h/b = 0.06) lies between the plate-free
// lifting line's and strip theory's (17.53 and 15.47 m/s; measured 16.50 m/s),
// and strip theory, which has no tip, ignores the plate bit for bit.
TEST(EndPlate, FlutterSpeedMovesTowardsStripTheory) {
  WingModel nominal = Kth(), plated = Kth();
  plated.aero.end_plate_height_m = 0.2;
  auto speed = [](const WingModel& m, aero::Theory t) {
    auto pk = SolvePk(Build(m, t).system, Speeds(5.0, 22.0, 0.5));
    EXPECT_TRUE(pk.ok()) << pk.status();
    if (!pk.ok() || pk->crossings.empty()) {
      ADD_FAILURE() << "no flutter crossing";
      return 0.0;
    }
    return pk->crossings.front().speed_m_s;
  };
  const double ll = speed(nominal, aero::Theory::kLiftingLine), ep = speed(plated, aero::Theory::kLiftingLine);
  const double strip = speed(nominal, aero::Theory::kStrip);
  std::printf("KTH flutter: lifting line %.3f, with 0.2 m end plate %.3f, strip %.3f m/s\n", ll, ep, strip);
  EXPECT_LT(ep, ll - 0.2);
  EXPECT_GT(ep, strip + 0.2);
  EXPECT_EQ(speed(plated, aero::Theory::kStrip), strip);
  EXPECT_EQ(Build(plated, aero::Theory::kStrip).effects.size(), 0u);  // not reported where it has no effect
  EXPECT_EQ(Build(plated, aero::Theory::kLiftingLine).effects.size(), 1u);
}

}  // namespace
}  // namespace aeromu::aeroelastic
