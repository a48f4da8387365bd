// Tests of Theodorsen strip theory over the span (core/aero/strip_theory.h).
// The modal models are made by hand: polynomial "modes" that the element shape
// functions (cubic Hermite w, linear theta) represent exactly, so every
// reference value is a closed-form integral.
#include "core/aero/strip_theory.h"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

namespace aeromu::aero {
namespace {

using structure::ModalModel;
using structure::WingStructure;

struct ModeFn {
  std::function<double(double)> w, dw, theta;
};

// Modal model on `elements` equal elements of [0, L] whose mode j has the
// nodal values of modes[j] (w, w', theta at every free node).
ModalModel HandModal(double L, int elements, const std::vector<ModeFn>& modes) {
  ModalModel m;
  const int n = elements;
  m.node_y = Eigen::VectorXd::LinSpaced(n + 1, 0.0, L);
  m.omega = Eigen::VectorXd::LinSpaced(static_cast<int>(modes.size()), 10.0, 20.0);
  m.Phi = Eigen::MatrixXd::Zero(3 * n, static_cast<int>(modes.size()));
  for (std::size_t j = 0; j < modes.size(); ++j) {
    for (int i = 1; i <= n; ++i) {
      const double y = m.node_y(i);
      m.Phi(3 * (i - 1) + 0, j) = modes[j].w(y);
      m.Phi(3 * (i - 1) + 1, j) = modes[j].dw(y);
      m.Phi(3 * (i - 1) + 2, j) = modes[j].theta(y);
    }
  }
  m.f = Eigen::VectorXd::Zero(static_cast<int>(modes.size()));
  return m;
}

WingStructure RectWing(double L, double chord, double ea) {
  WingStructure w;
  w.semispan = L;
  structure::Station s;
  s.chord = chord;
  s.elastic_axis = ea;
  s.mass = 1.0;
  s.inertia = 1.0;
  s.EI = 1.0;
  s.GJ = 1.0;
  s.y = 0.0;
  w.stations.push_back(s);
  s.y = L;
  w.stations.push_back(s);
  return w;
}

structure::Flap MakeFlap(double y_start, double y_end, double hinge) {
  structure::Flap f;
  f.y_start = y_start;
  f.y_end = y_end;
  f.hinge = hinge;
  return f;
}

double RelErr(const Eigen::MatrixXcd& got, const Eigen::MatrixXcd& ref) {
  return (got - ref).norm() / ref.norm();
}

// Source: definitions b = chord/2, a = 2 e - 1, c = 2 hinge - 1 (strip_theory.h). Exact.
TEST(SectionGeometryAt, InsideAndOutsideFlap) {
  WingStructure w = RectWing(2.0, 0.5, 0.33);
  w.flap = MakeFlap(0.5, 1.5, 0.8);
  const SectionGeometry out = SectionGeometryAt(w, 0.2);
  EXPECT_DOUBLE_EQ(out.b, 0.25);
  EXPECT_NEAR(out.a, -0.34, 1e-15);
  EXPECT_EQ(out.c, 1.0);
  const SectionGeometry in = SectionGeometryAt(w, 1.0);
  EXPECT_NEAR(in.c, 0.6, 1e-15);
}

// Source: area-weighted mean semichord int b^2 dy / int b dy; for a linear taper
// from b0 to b1 that is (2/3)(b0^2 + b0 b1 + b1^2)/(b0 + b1). Tolerance 1e-15.
TEST(MeanSemichord, UniformAndTapered) {
  EXPECT_DOUBLE_EQ(MeanSemichord(RectWing(3.0, 0.4, 0.3)), 0.2);
  WingStructure w = RectWing(3.0, 0.4, 0.3);
  w.stations[1].chord = 0.2;
  const double b0 = 0.2, b1 = 0.1;
  EXPECT_NEAR(MeanSemichord(w), 2.0 / 3.0 * (b0 * b0 + b0 * b1 + b1 * b1) / (b0 + b1), 1e-15);
}

// Source: a rigid "mode" has the same section load at every station, so the
// generalised force is the span times the section value Abar(k) at b = b_ref.
// The root node is clamped, so inside the first element (length l) the nodal
// values 1 are interpolated from 0: theta = xi, w = 3 xi^2 - 2 xi^3, and
// int_0^1 xi^2 = 1/3, int (3xi^2-2xi^3)^2 = 13/35, int xi (3xi^2-2xi^3) = 7/20.
// So A_pq = S_pq [(L - l) + l f_pq]. Tolerance 1e-13 relative (quadrature round-off).
TEST(StripForces, RigidPitchAndPlungeGiveSpanTimesSection) {
  const double L = 1.6, chord = 0.36;
  const int elements = 7;
  const double l = L / elements;
  const WingStructure wing = RectWing(L, chord, 0.4);
  auto one = [](double) { return 1.0; };
  auto zero = [](double) { return 0.0; };
  const ModalModel modal = HandModal(L, elements, {{zero, zero, one}, {one, zero, zero}});
  for (double k : {0.0, 0.1, 0.8, 2.0}) {
    auto r = ComputeStripForces(wing, modal, chord / 2, k);
    ASSERT_TRUE(r.ok()) << r.status();
    const Matrix3cd S = SectionLoads(k, SectionGeometry{chord / 2, 2 * 0.4 - 1, 1.0});
    Eigen::Matrix2cd ref;  // mode 0 = pitch, mode 1 = plunge
    ref << S(1, 1) * ((L - l) + l / 3.0), S(1, 0) * ((L - l) + l * 7.0 / 20.0),
        S(0, 1) * ((L - l) + l * 7.0 / 20.0), S(0, 0) * ((L - l) + l * 13.0 / 35.0);
    EXPECT_LT(RelErr(r->A, ref), 1e-13) << "k = " << k;
    EXPECT_EQ(r->a.norm(), 0.0);
  }
}

// Source: closed-form integrals of polynomial modes theta = y/L, w = y^2/L:
//   A_00 = Abar_MM L/3, A_01 = Abar_Mw L^2/4, A_10 = Abar_Lth L^2/4, A_11 = Abar_Lw L^3/5
// (w cubic and theta linear are exact in the element shape functions; 6 Gauss
// points integrate degree 11). Tolerance 1e-13 relative.
TEST(StripForces, LinearAndQuadraticModesIntegrateExactly) {
  const double L = 2.0, chord = 0.5;
  const WingStructure wing = RectWing(L, chord, 0.3);
  const ModalModel modal = HandModal(
      L, 5,
      {{[](double) { return 0.0; }, [](double) { return 0.0; }, [L](double y) { return y / L; }},
       {[L](double y) { return y * y / L; }, [L](double y) { return 2 * y / L; }, [](double) { return 0.0; }}});
  const double k = 0.45;
  auto r = ComputeStripForces(wing, modal, chord / 2, k);
  ASSERT_TRUE(r.ok()) << r.status();
  const Matrix3cd S = SectionLoads(k, SectionGeometry{chord / 2, -0.4, 1.0});
  Eigen::Matrix2cd ref;
  ref << S(1, 1) * (L / 3), S(1, 0) * (L * L / 4), S(0, 1) * (L * L / 4), S(0, 0) * (L * L * L / 5);
  EXPECT_LT(RelErr(r->A, ref), 1e-13);
}

// Source: a is the integral over the flap span only: for modes theta = 1 and
// w = y (exact), a = [Abar_Mdelta (y2 - y1), Abar_Ldelta (y2^2 - y1^2)/2]
// with the flap section (c = 2 hinge - 1). Flap ends deliberately off the nodes.
// A does not depend on the flap (Theodorsen's 2x2 block has no c). Tolerance 1e-13.
TEST(StripForces, PartialSpanFlapIntegratesOverItsSpanOnly) {
  const double L = 1.5, chord = 0.4, hinge = 0.78, y1 = 0.37, y2 = 1.13;
  WingStructure wing = RectWing(L, chord, 0.35);
  const ModalModel modal = HandModal(
      L, 6,
      {{[](double) { return 0.0; }, [](double) { return 0.0; }, [](double) { return 1.0; }},
       {[](double y) { return y; }, [](double) { return 1.0; }, [](double) { return 0.0; }}});
  auto clean = ComputeStripForces(wing, modal, 0.2, 0.3);
  wing.flap = MakeFlap(y1, y2, hinge);
  auto r = ComputeStripForces(wing, modal, 0.2, 0.3);
  ASSERT_TRUE(r.ok() && clean.ok());
  const Matrix3cd S = SectionLoads(0.3, SectionGeometry{0.2, 2 * 0.35 - 1, 2 * hinge - 1});
  Eigen::Vector2cd ref(S(1, 2) * (y2 - y1), S(0, 2) * 0.5 * (y2 * y2 - y1 * y1));
  EXPECT_LT((r->a - ref).norm() / ref.norm(), 1e-13);
  EXPECT_LT(RelErr(r->A, clean->A), 1e-14);
}

// Source: tapered wing, local reduced frequency k b(y)/b_ref: reference by
// direct composite Simpson integration (4000 panels) of the section loads with
// the bending mode w = y^2/L and the pitch mode theta = y/L. Tolerance 1e-9 relative
// (Simpson's own error). Also checks that using the reference k everywhere
// would be visibly different (> 1 %), i.e. the local k matters.
TEST(StripForces, TaperedWingUsesLocalReducedFrequency) {
  const double L = 3.0, c0 = 0.8, c1 = 0.3, ea = 0.3, b_ref = 0.25, k = 0.6;
  WingStructure wing = RectWing(L, c0, ea);
  wing.stations[1].chord = c1;
  const ModalModel modal = HandModal(
      L, 8,
      {{[L](double y) { return y * y / L; }, [L](double y) { return 2 * y / L; }, [](double) { return 0.0; }},
       {[](double) { return 0.0; }, [](double) { return 0.0; }, [L](double y) { return y / L; }}});
  auto r = ComputeStripForces(wing, modal, b_ref, k);
  ASSERT_TRUE(r.ok());
  auto integrand = [&](double y, bool local) {
    const double b = 0.5 * (c0 + (c1 - c0) * y / L);
    const Matrix3cd S = SectionLoads(local ? k * b / b_ref : k, SectionGeometry{b, 2 * ea - 1, 1.0});
    Eigen::Matrix2d W;
    W << y * y / L, 0.0, 0.0, y / L;  // rows: modes; cols: [w, theta]
    return Eigen::Matrix2cd(W.cast<cd>() * S.topLeftCorner<2, 2>() * W.transpose().cast<cd>());
  };
  auto simpson = [&](bool local) {
    const int n = 4000;
    const double h = L / n;
    Eigen::Matrix2cd s = integrand(0.0, local) + integrand(L, local);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * integrand(i * h, local);
    return Eigen::Matrix2cd(s * h / 3.0);
  };
  const Eigen::Matrix2cd ref = simpson(true);
  EXPECT_LT(RelErr(r->A, ref), 1e-9);
  EXPECT_GT(RelErr(simpson(false), ref), 1e-2);
}

// Source: interface contract (Status, no exceptions). Exact.
TEST(StripForces, RejectsBadInput) {
  const WingStructure wing = RectWing(1.0, 0.2, 0.3);
  const ModalModel modal = HandModal(
      1.0, 2, {{[](double) { return 1.0; }, [](double) { return 0.0; }, [](double) { return 0.0; }}});
  EXPECT_EQ(ComputeStripForces(wing, modal, 0.1, -0.1).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ComputeStripForces(wing, modal, 0.0, 0.1).status().code(), StatusCode::kInvalidArgument);
  ModalModel bad = modal;
  bad.Phi.conservativeResize(4, 1);
  EXPECT_EQ(ComputeStripForces(wing, bad, 0.1, 0.1).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace aeromu::aero
