// Mounted stores (structure.mounted_stores): a mass on a spring-damper mount, one
// DOF each, the modes re-solved. Checked against the frequency equation of a
// uniform cantilever carrying a spring-mass at its tip, the stiff-mount limit (a
// point mass), and the exact complex eigenvalues of the non-proportionally damped
// FE model for the mount damper's modal share.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/structure/assembly.h"
#include "core/structure/modal_analysis.h"
#include "core/structure/mounted_store.h"
#include "tests/core/structure/test_wings.h"

namespace aeromu::structure {
namespace {

using testing::UniformWing;

// Uniform Euler-Bernoulli cantilever (EI, mass per length m', length L) with a mass
// M_s on a spring k at the tip. w = A (ch - c) + B (sh - s) (clamped root); the tip
// conditions w''(L) = 0 and EI w'''(L) = -K_d w(L), with the spring-mass's dynamic
// stiffness K_d = w^2 M_s k / (k - w^2 M_s), give
//   (1 - r^2)(1 + cos l cosh l) + l R (cos l sinh l - sin l cosh l) = 0,
// l = beta L, R = M_s / (m' L), r = w / w_s (derived in the comment of
// docs/physical-effects.md, "Mounted store"; r = 0 is the tip-mass equation of
// Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-8).
double TipStoreDeterminant(double l, double R, double r2) {
  const double ch = std::cosh(l), sh = std::sinh(l), c = std::cos(l), s = std::sin(l);
  return ((1.0 - r2) * (1.0 + c * ch) + l * R * (c * sh - s * ch)) / ch;
}

// Frequencies of the tip store beam: scan l for sign changes of the determinant, bisect.
std::vector<double> TipStoreFrequencies(double EI, double m, double L, double Ms, double ws, int count) {
  const double scale = std::sqrt(EI / (m * std::pow(L, 4)));  // omega = l^2 scale
  auto f = [&](double l) {
    const double r = l * l * scale / ws;
    return TipStoreDeterminant(l, Ms / (m * L), r * r);
  };
  std::vector<double> out;
  const int steps = 40000;
  const double lo = 0.05, hi = 12.0;
  double x0 = lo, f0 = f(lo);
  for (int i = 1; i <= steps && static_cast<int>(out.size()) < count; ++i) {
    const double x1 = lo + (hi - lo) * i / steps, f1 = f(x1);
    if (f0 * f1 < 0.0) {
      double a = x0, b = x1, fa = f0;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (a + b), fm = f(mid);
        if (fa * fm <= 0.0) b = mid;
        else a = mid, fa = fm;
      }
      const double l = 0.5 * (a + b);
      out.push_back(l * l * scale);
    }
    x0 = x1;
    f0 = f1;
  }
  return out;
}

// A store tuned between the first two bending modes, and one below the first, on a
// bending-only beam: the first four FE frequencies (three beam modes and the
// store's) against the frequency equation. Tolerance 1e-5: cubic Hermite elements
// converge as h^4 (root_spring_test.cc: 1e-5 for mode 3 at 40 elements).
TEST(MountedStore, TipSpringMassMatchesTheFrequencyEquation) {
  const double L = 2.0, EI = 100.0, m = 3.0;
  Station s{0.0, 0.5, 0.4, 0.4, m, 1e-3, EI, 1e9};  // mass on the elastic axis: bending only
  const double w1 = 1.8751 * 1.8751 * std::sqrt(EI / (m * std::pow(L, 4)));
  for (const auto& [ratio, frequency_ratio] : {std::pair{0.1, 3.0}, std::pair{0.3, 0.6}}) {
    WingStructure w = UniformWing(L, s, 40, 3);
    const double Ms = ratio * m * L, ws = frequency_ratio * w1;
    w.mounted_stores.push_back({L, 0.4 * 0.5, Ms, ws / (2.0 * std::numbers::pi), 0.0});
    auto model = ComputeModalModel(w);
    ASSERT_TRUE(model.ok()) << model.status();
    ASSERT_EQ(model->num_modes(), 4);  // the store's own mode is added to the 3 kept
    EXPECT_EQ(model->Phi.rows(), 3 * 40 + 1);
    const std::vector<double> exact = TipStoreFrequencies(EI, m, L, Ms, ws, 4);
    ASSERT_EQ(exact.size(), 4u);
    for (int n = 0; n < 4; ++n)
      EXPECT_NEAR(model->omega(n) / exact[n], 1.0, 1e-5) << "R = " << ratio << ", mode " << n + 1;
  }
}

// A mount far stiffer than the wing is a point mass at the same place: on the KTH
// lab wing (coupled bending-torsion, fittings, a flap and sensors), a 0.1 kg store
// on a 10 kHz mount against a 0.1 kg point mass. The modes up to ~40 Hz see the
// mount's compliance as a relative (f / f_m)^2 ~ 2e-5 on the store's share of the
// modal mass: frequencies, f and C to 1e-5; the extra mode is the store's, above.
TEST(MountedStore, StiffMountIsAPointMass) {
  WingStructure mass = testing::KthLabWing(24, 5);
  mass.flap = Flap{0.8, 1.6, 0.83, 0.5, std::nullopt, std::nullopt};
  mass.sensors = {{"tip_le", 1.55, 0.02}, {"tip_te", 1.55, 0.33}, {"mid", 0.8, 0.1}};
  WingStructure store = mass;
  mass.point_masses.push_back({1.5, 0.1, 0.1, 0.0});
  store.mounted_stores.push_back({1.5, 0.1, 0.1, 1e4, 0.0});
  auto a = ComputeModalModel(mass), b = ComputeModalModel(store);
  ASSERT_TRUE(a.ok() && b.ok()) << b.status();
  ASSERT_EQ(b->num_modes(), 6);
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(b->omega(j) / a->omega(j), 1.0, 1e-5) << j;
    EXPECT_NEAR(b->f(j), a->f(j), 1e-5 * a->f.cwiseAbs().maxCoeff()) << j;
    for (int s = 0; s < 3; ++s) EXPECT_NEAR(b->C(s, j), a->C(s, j), 1e-5 * a->C.cwiseAbs().maxCoeff()) << j;
  }
  EXPECT_GT(b->omega(5), a->omega(4));
}

// A mount stiffer than the wing's sixth mode: the kept set is the point-mass wing's
// five modes, exact (to the mount's compliance, as above), and the store's own mode,
// its relative DOF solved M-orthogonal to them, near the mount's frequency; not the
// wing's sixth mode, which the store-free model does not keep. Against the dense
// solution of the whole FE model (24 modes): the store's own mode, the 17th at 101.0 Hz,
// is the one whose mount holds most of its strain energy (99 %); the Ritz value is
// within 1 % of it (0.1 %: its vector lacks only the wing's reaction above mode 5).
TEST(MountedStore, AStiffMountKeepsTheStoresOwnModeNotTheWingsNext) {
  WingStructure mass = testing::KthLabWing(24, 5);
  WingStructure store = mass;
  mass.point_masses.push_back({1.5, 0.1, 0.01, 0.0});
  store.mounted_stores.push_back({1.5, 0.1, 0.01, 100.0, 0.0});
  auto a = ComputeModalModel(mass), b = ComputeModalModel(store);
  WingStructure mass6 = mass;
  mass6.modes = 6;
  auto a6 = ComputeModalModel(mass6);
  ASSERT_TRUE(a.ok() && b.ok() && a6.ok()) << b.status();
  ASSERT_EQ(b->num_modes(), 6);
  ASSERT_LT(a6->omega(5), 2.0 * std::numbers::pi * 100.0);  // the wing's sixth is below the mount
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(b->omega(j) / a->omega(j), 1.0, 1e-3) << j;
  const double f_own = b->omega(5) / (2.0 * std::numbers::pi);
  EXPECT_GT(f_own, 1.2 * a6->omega(5) / (2.0 * std::numbers::pi));
  // The whole model's modes: the store's own is the one with the most mount strain energy.
  const BeamModel beam = AssembleBeamModel(store);
  auto all = ComputeModalModel(store, {.num_modes = 24, .solver = EigenSolverKind::kDense});
  ASSERT_TRUE(all.ok()) << all.status();
  const double k = MountStiffness(store.mounted_stores[0]);
  const Eigen::RowVectorXd rel = MountModalDeflection(store, beam.node_y, beam.dofs, 0, all->Phi);
  int own = -1;
  double most = 0.0;
  for (int j = 0; j < all->num_modes(); ++j) {
    const double share = k * rel(j) * rel(j) / (all->omega(j) * all->omega(j));
    if (share > most) {
      most = share;
      own = j;
    }
  }
  ASSERT_GT(most, 0.5);
  EXPECT_GT(own, 5);
  EXPECT_NEAR(f_own / (all->omega(own) / (2.0 * std::numbers::pi)), 1.0, 0.01);
}

// The mount damper's share of the modal damping (MountDamping, the diagonal of
// Phi^T C Phi) against the exact damping ratios -Re(p) / |p| of the damped FE model
// (state space of M q'' + C q' + K q = 0, C = c d d^T, dense), for a store below
// the first wing mode and one between modes 2 and 3 of the KTH wing. The dropped
// off-diagonal terms are second order in the damping: 2 % of each zeta, or 2e-4
// absolute for the modes the mount barely moves.
TEST(MountedStore, MountDampingMatchesTheDampedEigenvalues) {
  for (double f_m : {0.6, 9.0}) {
    WingStructure w = testing::KthLabWing(12, 5);
    w.modal_damping = {0.0};
    w.mounted_stores.push_back({1.55, 0.12, 0.08, f_m, 0.04});
    auto model = ComputeModalModel(w, {.solver = EigenSolverKind::kDense});
    ASSERT_TRUE(model.ok()) << model.status();
    const BeamModel beam = AssembleBeamModel(w);
    const int n = beam.num_dofs();
    const Eigen::MatrixXd K(beam.K), M(beam.M);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    for (const auto& [i, v] : MountRelativeDeflection(w, beam.node_y, beam.dofs, 0)) d(i) += v;
    const Eigen::MatrixXd C = MountDampingCoefficient(w.mounted_stores[0]) * d * d.transpose();
    const Eigen::MatrixXd Minv = M.inverse();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Minv * K;
    A.bottomRightCorner(n, n) = -Minv * C;
    Eigen::EigenSolver<Eigen::MatrixXd> es(A);
    ASSERT_EQ(es.info(), Eigen::Success);
    std::vector<std::complex<double>> poles;
    for (int i = 0; i < 2 * n; ++i)
      if (es.eigenvalues()(i).imag() > 0.0) poles.push_back(es.eigenvalues()(i));
    std::sort(poles.begin(), poles.end(), [](auto a, auto b) { return std::abs(a) < std::abs(b); });
    for (int j = 0; j < model->num_modes(); ++j) {
      const double exact = -poles[j].real() / std::abs(poles[j]);
      EXPECT_NEAR(std::abs(poles[j]) / model->omega(j), 1.0, 1e-3) << "f_m " << f_m << ", mode " << j + 1;
      EXPECT_NEAR(model->zeta(j), exact, std::max(0.02 * exact, 2e-4)) << "f_m " << f_m << ", mode " << j + 1;
    }
    // The store's own mode carries most of the mount's 0.04.
    EXPECT_GT(model->zeta.maxCoeff(), 0.02);
  }
}

// The modal damping list applies to the modes including the store's, and the
// mount damper adds to it; zero mount damping adds nothing.
TEST(MountedStore, StructuralDampingAddsToTheMountsShare) {
  WingStructure w = testing::KthLabWing(12, 5);
  w.mounted_stores.push_back({1.55, 0.12, 0.08, 9.0, 0.0});
  w.modal_damping = {0.01};
  auto undamped_mount = ComputeModalModel(w);
  ASSERT_TRUE(undamped_mount.ok());
  for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(undamped_mount->zeta(j), 0.01);
  w.mounted_stores[0].mount_damping_ratio = 0.04;
  auto damped = ComputeModalModel(w);
  ASSERT_TRUE(damped.ok());
  w.modal_damping = {0.0};
  auto mount_only = ComputeModalModel(w);
  ASSERT_TRUE(mount_only.ok());
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(damped->zeta(j), 0.01 + mount_only->zeta(j), 1e-12);
}

TEST(MountedStore, BadValuesAreNamedByKey) {
  WingStructure w = testing::KthLabWing(12, 5);
  w.mounted_stores.push_back({1.55, 0.12, 0.08, 9.0, 0.04});
  ASSERT_TRUE(w.Validate().ok());
  auto fails = [&](auto edit, const std::string& key) {
    WingStructure bad = w;
    edit(bad.mounted_stores[0]);
    const Status st = bad.Validate();
    EXPECT_FALSE(st.ok()) << key;
    EXPECT_NE(st.message().find(key), std::string::npos) << st.message();
  };
  fails([](MountedStore& s) { s.mass = 0.0; }, "structure.mounted_stores[0].mass");
  fails([](MountedStore& s) { s.y = 2.0; }, "structure.mounted_stores[0].y");
  fails([](MountedStore& s) { s.x = NAN; }, "structure.mounted_stores[0].x");
  fails([](MountedStore& s) { s.mount_frequency_hz = 0.0; }, "structure.mounted_stores[0].mount_frequency_hz");
  fails([](MountedStore& s) { s.mount_damping_ratio = -0.1; }, "structure.mounted_stores[0].mount_damping_ratio");
}

}  // namespace
}  // namespace aeromu::structure
