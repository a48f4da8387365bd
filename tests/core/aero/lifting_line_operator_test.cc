// Tests of the mode-independent lifting-line operator and its cache
// (core/aero/lifting_line_operator*.h). Reference: the lifting line as computed
// before the split (lifting_line_reference.h, the code of ed1c113), which rebuilds
// everything from the wing and the modes. The operator path must reproduce it
// bit for bit (operator==, no tolerance), for modes that differ from the ones the
// operator was first made for (root springs, an added point mass: what the
// diagnosis's fits change).
#include "core/aero/lifting_line_operator.h"

#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include "core/aero/aero_table.h"
#include "core/aero/lifting_line.h"
#include "core/aero/lifting_line_operator_cache.h"
#include "core/structure/modal_analysis.h"
#include "tests/core/aero/lifting_line_reference.h"
#include "tests/core/structure/test_wings.h"

namespace aeromu::aero {
namespace {

// KTH lab wing (docs/references.md, KTH SD2810 lab wing) with its full-span flap
// (hinge at 0.29/0.35 of the chord), 12 elements, 4 modes.
structure::WingStructure Kth() {
  structure::WingStructure w = structure::testing::KthLabWing(/*elements=*/12, /*modes=*/4);
  structure::Flap f;
  f.y_start = 0.0;
  f.y_end = 1.6;
  f.hinge = 0.29 / 0.35;
  w.flap = f;
  return w;
}

// The same planform and mesh, other modes: spring-held root and an added mass.
structure::WingStructure KthChangedModes() {
  structure::WingStructure w = Kth();
  w.root_bending_stiffness = 400.0;
  w.root_torsion_stiffness = 900.0;
  w.point_masses.push_back({1.2, 0.2, 0.05, 0.0});
  return w;
}

structure::ModalModel Modes(const structure::WingStructure& w) {
  auto m = structure::ComputeModalModel(w);
  EXPECT_TRUE(m.ok()) << m.status();
  return m.ok() ? *m : structure::ModalModel{};
}

void ExpectIdentical(const CirculationDecomposition& got, const CirculationDecomposition& want) {
  ASSERT_EQ(got.gamma.rows(), want.gamma.rows());
  ASSERT_EQ(got.gamma.cols(), want.gamma.cols());
  ASSERT_EQ(got.V.cols(), want.V.cols());
  ASSERT_EQ(got.A0.rows(), want.A0.rows());
  EXPECT_TRUE(got.gamma == want.gamma) << "gamma differs by " << (got.gamma - want.gamma).cwiseAbs().maxCoeff();
  EXPECT_TRUE(got.A0 == want.A0) << "A0 differs by " << (got.A0 - want.A0).cwiseAbs().maxCoeff();
  EXPECT_TRUE(got.a0 == want.a0) << "a0 differs by " << (got.a0 - want.a0).cwiseAbs().maxCoeff();
  EXPECT_TRUE(got.V == want.V) << "V differs by " << (got.V - want.V).cwiseAbs().maxCoeff();
}

struct Case {
  WakeKernel kernel;
  bool induced_apparent_mass;
  double end_plate_height;  // [m]
};

std::vector<Case> Cases() {
  return {{WakeKernel::kOscillatingTrailing, false, 0.0},
          {WakeKernel::kPseudoSteady, false, 0.0},
          {WakeKernel::kOscillatingTrailing, true, 0.0},
          {WakeKernel::kOscillatingTrailing, false, 0.2},
          {WakeKernel::kOscillatingTrailing, true, 0.2}};
}

LiftingLineOptions Options(const Case& c) {
  LiftingLineOptions o;
  o.kernel = c.kernel;
  o.induced_apparent_mass = c.induced_apparent_mass;
  o.end_plate_height = c.end_plate_height;
  return o;
}

const double kB = 0.175;  // b_ref [m]

// ComputeLiftingLine (now operator-based) against the pre-split code, with flap effectiveness.
TEST(LiftingLineOperator, ComputeLiftingLineIsUnchanged) {
  structure::WingStructure wing = KthChangedModes();
  wing.flap->effectiveness = 0.8;
  wing.flap->effectiveness_lag = 0.6;
  const structure::ModalModel modal = Modes(wing);
  for (const Case& c : Cases())
    for (double k : {0.0, 1e-3, 0.3, 1.4}) {
      SCOPED_TRACE(::testing::Message() << "kernel " << static_cast<int>(c.kernel) << " iam "
                                      << c.induced_apparent_mass << " plate " << c.end_plate_height << " k " << k);
      auto got = ComputeLiftingLine(wing, modal, kB, k, Options(c));
      auto want = testing::ReferenceLiftingLine(wing, modal, kB, k, Options(c));
      ASSERT_TRUE(got.ok() && want.ok());
      ExpectIdentical(*got, *want);
    }
}

// An operator made for the nominal wing, applied to other modes on the same mesh.
TEST(LiftingLineOperator, ReusedForChangedModes) {
  const structure::WingStructure nominal = Kth(), changed = KthChangedModes();
  const structure::ModalModel m0 = Modes(nominal), m1 = Modes(changed);
  ASSERT_TRUE(m0.node_y == m1.node_y);
  ASSERT_GT((m0.omega - m1.omega).cwiseAbs().maxCoeff(), 0.1);  // the modes did change
  for (const Case& c : Cases())
    for (double k : {0.0, 0.05, 0.7}) {
      SCOPED_TRACE(::testing::Message() << "kernel " << static_cast<int>(c.kernel) << " iam "
                                      << c.induced_apparent_mass << " plate " << c.end_plate_height << " k " << k);
      auto s0 = LiftingLineSampling::Of(nominal, m0.node_y, kB, k, Options(c));
      auto s1 = LiftingLineSampling::Of(changed, m1.node_y, kB, k, Options(c));
      ASSERT_TRUE(s0.ok() && s1.ok());
      EXPECT_EQ(s0->Key(), s1->Key());  // what lets the cache hit
      auto op = LiftingLineOperator::Create(*s0);
      ASSERT_TRUE(op.ok()) << op.status();
      auto want = testing::ReferenceLiftingLine(changed, m1, kB, k, Options(c));
      ASSERT_TRUE(want.ok());
      ExpectIdentical(*op->Apply(m1), *want);
      ExpectIdentical(*op->Apply(m0), *testing::ReferenceLiftingLine(nominal, m0, kB, k, Options(c)));
    }
}

// Every planform input and option is in the key; the modes and the flap effectiveness are not.
TEST(LiftingLineOperator, KeyCoversThePlanform) {
  const structure::WingStructure w = Kth();
  const structure::ModalModel m = Modes(w);
  const LiftingLineOptions o;
  const std::string key = LiftingLineSampling::Of(w, m.node_y, kB, 0.3, o)->Key();
  auto key_of = [&](const structure::WingStructure& v, double b_ref, double k, const LiftingLineOptions& opt) {
    return LiftingLineSampling::Of(v, m.node_y, b_ref, k, opt)->Key();
  };
  structure::WingStructure chord = w;
  chord.stations.back().chord = 0.3;
  structure::WingStructure axis = w;
  axis.stations.front().elastic_axis = 0.4;
  structure::WingStructure hinge = w;
  hinge.flap->hinge = 0.8;
  structure::WingStructure flap_end = w;
  flap_end.flap->y_end = 1.2;
  structure::WingStructure span = w;
  span.semispan = 1.5;
  structure::WingStructure eta = w;
  eta.flap->effectiveness = 0.7;
  EXPECT_NE(key, key_of(chord, kB, 0.3, o));
  EXPECT_NE(key, key_of(axis, kB, 0.3, o));
  EXPECT_NE(key, key_of(hinge, kB, 0.3, o));
  EXPECT_NE(key, key_of(flap_end, kB, 0.3, o));
  EXPECT_NE(key, key_of(span, kB, 0.3, o));
  EXPECT_NE(key, key_of(w, 0.17, 0.3, o));
  EXPECT_NE(key, key_of(w, kB, 0.31, o));
  for (int field = 0; field < 5; ++field) {
    LiftingLineOptions p = o;
    if (field == 0) p.terms = 8;
    if (field == 1) p.kernel = WakeKernel::kPseudoSteady;
    if (field == 2) p.induced_apparent_mass = true;
    if (field == 3) p.quadrature_points = 32;
    if (field == 4) p.end_plate_height = 0.1;
    EXPECT_NE(key, key_of(w, kB, 0.3, p)) << "option " << field;
  }
  Eigen::VectorXd other_mesh = Eigen::VectorXd::LinSpaced(9, 0.0, 1.6);
  EXPECT_NE(key, LiftingLineSampling::Of(w, other_mesh, kB, 0.3, o)->Key());
  EXPECT_EQ(key, key_of(eta, kB, 0.3, o));  // applied in Apply, not part of the operator

  // Modes on another mesh are refused.
  auto op = LiftingLineOperator::Create(*LiftingLineSampling::Of(w, other_mesh, kB, 0.3, o));
  ASSERT_TRUE(op.ok());
  EXPECT_EQ(op->Apply(m).status().code(), StatusCode::kInvalidArgument);
}

void ExpectSameTable(const AeroTable& got, const AeroTable& want) {
  ASSERT_EQ(got.k_grid(), want.k_grid());
  for (int i = 0; i <= 200; ++i) {
    const double k = want.k_max() * i / 200.0;
    auto g = got.EvaluateDecomposition(k), w = want.EvaluateDecomposition(k);
    ASSERT_TRUE(g.ok() && w.ok());
    ExpectIdentical(*g, *w);
    auto ga = got.Evaluate(k), wa = want.Evaluate(k);
    ASSERT_TRUE(ga.ok() && wa.ok());
    EXPECT_TRUE(ga->A == wa->A && ga->a == wa->a) << "k = " << k;
  }
}

AeroSettings LiftingLineSettings() {
  AeroSettings s;
  s.theory = Theory::kLiftingLine;
  s.reference_semichord = kB;  // fixed, so that a planform change is not also a b_ref change
  s.k_points = 10;
  s.k_max = 1.5;
  return s;
}

// AeroTable::Build with a cache: hits for changed modes and flap effectiveness, misses for
// a changed planform or end plate, and always the table of a build without the cache.
TEST(LiftingLineOperatorCache, TableBuildReusesOperators) {
  LiftingLineOperatorCache cache;
  const AeroSettings st = LiftingLineSettings();
  const structure::WingStructure nominal = Kth();
  auto t0 = AeroTable::Build(nominal, Modes(nominal), st, 0.0, {}, &cache);
  ASSERT_TRUE(t0.ok()) << t0.status();
  EXPECT_EQ(cache.stats().misses, 10u);
  EXPECT_EQ(cache.stats().hits, 0u);

  structure::WingStructure changed = KthChangedModes();
  changed.flap->effectiveness = 0.75;
  changed.flap->effectiveness_lag = 0.4;
  const structure::ModalModel m1 = Modes(changed);
  auto cached = AeroTable::Build(changed, m1, st, 0.0, {}, &cache);
  auto fresh = AeroTable::Build(changed, m1, st);
  ASSERT_TRUE(cached.ok() && fresh.ok());
  EXPECT_EQ(cache.stats().hits, 10u);
  EXPECT_EQ(cache.stats().misses, 10u);
  ExpectSameTable(*cached, *fresh);
  // And the grid values are the pre-split lifting line's.
  for (double k : cached->k_grid()) {
    auto d = cached->EvaluateDecomposition(k);
    auto want = testing::ReferenceLiftingLine(changed, m1, cached->b_ref(), k, {});
    ASSERT_TRUE(d.ok() && want.ok());
    EXPECT_LE((d->V - want->V).cwiseAbs().maxCoeff(), 1e-12 * want->V.cwiseAbs().maxCoeff()) << k;
    EXPECT_LE((d->gamma - want->gamma).cwiseAbs().maxCoeff(), 1e-12 * want->gamma.cwiseAbs().maxCoeff()) << k;
  }

  structure::WingStructure tapered = Kth();  // same b_ref, mesh and modes' kind: only the chord differs
  tapered.stations.back().chord = 0.25;
  const structure::ModalModel m2 = Modes(tapered);
  auto t2 = AeroTable::Build(tapered, m2, st, 0.0, {}, &cache);
  ASSERT_TRUE(t2.ok());
  EXPECT_EQ(cache.stats().misses, 20u);
  ExpectSameTable(*t2, *AeroTable::Build(tapered, m2, st));

  AeroSettings plate = st;
  plate.end_plate_height_m = 0.1;
  auto t3 = AeroTable::Build(nominal, Modes(nominal), plate, 0.0, {}, &cache);
  ASSERT_TRUE(t3.ok());
  EXPECT_EQ(cache.stats().misses, 30u);
  EXPECT_EQ(cache.stats().entries, 30u);
  ExpectSameTable(*t3, *AeroTable::Build(nominal, Modes(nominal), plate));

  // Another plate height: a miss that reuses the plate-independent part, one entry per k still.
  plate.end_plate_height_m = 0.15;
  auto t4 = AeroTable::Build(changed, m1, plate, 0.0, {}, &cache);
  ASSERT_TRUE(t4.ok());
  EXPECT_EQ(cache.stats().misses, 40u);
  EXPECT_EQ(cache.stats().entries, 30u);
  ExpectSameTable(*t4, *AeroTable::Build(changed, m1, plate));
  // Back to the first height (as a fit's Jacobian revisits its point): still cached.
  plate.end_plate_height_m = 0.1;
  auto t5 = AeroTable::Build(changed, m1, plate, 0.0, {}, &cache);
  ASSERT_TRUE(t5.ok());
  EXPECT_EQ(cache.stats().hits, 20u);
  EXPECT_EQ(cache.stats().misses, 40u);
  ExpectSameTable(*t5, *AeroTable::Build(changed, m1, plate));
}

// The server's workers share one cache: concurrent builds (hits and misses of the same keys).
TEST(LiftingLineOperatorCache, SharedBetweenThreads) {
  LiftingLineOperatorCache cache;
  const AeroSettings st = LiftingLineSettings();
  const structure::WingStructure w0 = Kth(), w1 = KthChangedModes();
  const structure::ModalModel m0 = Modes(w0), m1 = Modes(w1);
  std::vector<std::optional<AeroTable>> out(4);
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t)
    pool.emplace_back([&, t] {
      auto r = AeroTable::Build(t % 2 ? w1 : w0, t % 2 ? m1 : m0, st, 0.0, {}, &cache);
      if (r.ok()) out[t].emplace(std::move(r).value());
    });
  for (auto& th : pool) th.join();
  for (int t = 0; t < 4; ++t) {
    ASSERT_TRUE(out[t].has_value());
    ExpectSameTable(*out[t], *AeroTable::Build(t % 2 ? w1 : w0, t % 2 ? m1 : m0, st));
  }
  EXPECT_EQ(cache.stats().entries, 10u);
  EXPECT_EQ(cache.stats().hits + cache.stats().misses, 40u);
}

TEST(LiftingLineOperatorCache, EvictsBeyondItsBound) {
  LiftingLineOperatorCache cache(/*max_bytes=*/1);  // keeps only the newest
  const AeroSettings st = LiftingLineSettings();
  const structure::WingStructure w = Kth();
  const structure::ModalModel m = Modes(w);
  ASSERT_TRUE(AeroTable::Build(w, m, st, 0.0, {}, &cache).ok());
  EXPECT_EQ(cache.stats().entries, 1u);
  auto again = AeroTable::Build(w, m, st, 0.0, {}, &cache);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(cache.stats().hits, 0u);  // every entry but the newest was evicted
  ExpectSameTable(*again, *AeroTable::Build(w, m, st));
}

}  // namespace
}  // namespace aeromu::aero
