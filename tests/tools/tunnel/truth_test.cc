// The virtual tunnel's truth model against independent formulations: the core's
// FRF and p-k on the same discretisation, the exact static compliance of a softened
// root, a stiff store mount against a rigid point mass, blockage as a speed change,
// and Sears' function against its closed Hankel form.
#include <cmath>
#include <cstdio>
#include <complex>
#include <numbers>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "core/aeroelastic/frequency_response.h"
#include "core/aeroelastic/pk_method.h"
#include "core/aeroelastic/wing_system.h"
#include "core/io/model_file.h"
#include "core/structure/modal_analysis.h"
#include "tools/tunnel/truth/strip_gust.h"
#include "tools/tunnel/truth/truth_flutter.h"
#include "tools/tunnel/truth/truth_system.h"

namespace aeromu::tunnel {
namespace {

using cd = std::complex<double>;

aeroelastic::WingModel Kth() {
  auto m = io::ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
  EXPECT_TRUE(m.ok()) << m.status();
  return *m;
}

// The nominal model's own discretisation and lifting line.
TruthOptions SameAsNominal() {
  TruthOptions o;
  o.elements = 24;
  o.modes = 5;
  o.aero = TruthAeroKind::kLiftingLine;
  o.ll_terms = 7;
  o.ll_induced_apparent_mass = false;
  o.k_points = 120;
  o.max_frequency_hz = 25.0;
  return o;
}

TEST(SearsFunction, EqualsClosedHankelForm) {
  // Wronskian form S(k) = 2 i / (pi k [H1(k) + i H0(k)]), H = H^(2) (e^{+i omega t}).
  for (double k : {0.05, 0.3, 1.0, 2.5}) {
    const cd H0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
    const cd H1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
    const cd closed = 2.0 * cd(0.0, 1.0) / (std::numbers::pi * k * (H1 + cd(0.0, 1.0) * H0));
    EXPECT_LT(std::abs(SearsFunction(k) - closed), 1e-12) << k;
  }
  EXPECT_NEAR(std::abs(SearsFunction(0.1)), 0.8374, 1e-4);  // tabulated |S(0.1)| = 0.84
  EXPECT_NEAR(HelmboldFactor(6.0), 0.72 / 1.0, 0.005);       // gap notes' table: AR 6 -> 0.72
}

// With the nominal discretisation and no effect, the truth's FRF (own table, own
// assembly of Z and the flap right-hand side) equals the core's ComputeFrf.
TEST(TruthSystem, NoEffectOnNominalDiscretisationIsTheCoreFrf) {
  const aeroelastic::WingModel kth = Kth();
  auto truth = BuildTruthSystem(kth, {}, SameAsNominal());
  ASSERT_TRUE(truth.ok()) << truth.status();
  aeroelastic::WingSystemOptions wo;
  wo.min_speed_m_s = 6.0;
  wo.max_omega = 2 * std::numbers::pi * 25.0;
  auto ws = aeroelastic::BuildWingSystem(kth, "kth", nullptr, wo);
  ASSERT_TRUE(ws.ok()) << ws.status();
  for (double u : {6.0, 14.0}) {
    std::vector<double> f;
    for (double x = 0.5; x <= 15.0; x += 0.25) f.push_back(x);
    auto frf = aeroelastic::ComputeFrf(ws->system, u, f);
    ASSERT_TRUE(frf.ok()) << frf.status();
    double worst = 0.0;
    for (size_t i = 0; i < f.size(); ++i) {
      auto r = EvaluateTruthResponse(*truth, f[i], u);
      ASSERT_TRUE(r.ok()) << r.status();
      const double scale = frf->g.col(i).norm();
      worst = std::max(worst, (r->flap - frf->g.col(i)).norm() / scale);
    }
    std::printf("u = %g m/s: truth vs core FRF, worst relative difference %.2e\n", u, worst);
    EXPECT_LT(worst, 2e-4) << "u = " << u;  // the two k-tables' interpolation
  }
}

// The truth starts from the plain wing: the nominal model's own effect keys (the
// diagnoser's candidate forms) do not reach it.
TEST(TruthSystem, IgnoresTheNominalsEffectKeys) {
  const aeroelastic::WingModel kth = Kth();
  aeroelastic::WingModel with = kth;
  with.structure.root_bending_stiffness = 500.0;
  with.structure.flap->effectiveness = 0.6;
  with.structure.flap->effectiveness_lag = 0.5;
  with.structure.sensors[0].delay_s = 0.01;
  auto a = BuildTruthSystem(kth, {}, SameAsNominal());
  auto b = BuildTruthSystem(with, {}, SameAsNominal());
  ASSERT_TRUE(a.ok() && b.ok()) << b.status();
  for (double f : {1.0, 5.0, 10.0}) {
    auto ra = EvaluateTruthResponse(*a, f, 10.0), rb = EvaluateTruthResponse(*b, f, 10.0);
    ASSERT_TRUE(ra.ok() && rb.ok());
    EXPECT_LT((ra->flap - rb->flap).norm() / ra->flap.norm(), 1e-12) << f;
  }
}

// The truth's p-k against the core's p-k on the nominal lifting-line system.
TEST(TruthFlutter, AgreesWithCorePk) {
  const aeroelastic::WingModel kth = Kth();
  aeroelastic::WingSystemOptions wo;
  wo.min_speed_m_s = 4.0;
  auto ws = aeroelastic::BuildWingSystem(kth, "kth", nullptr, wo);
  ASSERT_TRUE(ws.ok());
  std::vector<double> speeds;
  for (double u = 4.0; u <= 30.0; u += 0.5) speeds.push_back(u);
  auto core = aeroelastic::SolvePk(ws->system, speeds);
  ASSERT_TRUE(core.ok()) << core.status();
  const aeroelastic::FlutterCrossing* first = aeroelastic::FirstFlutterOnset(*core);
  ASSERT_NE(first, nullptr);
  const aeroelastic::AeroelasticSystem& s = ws->system;
  PkProblem P;
  const int M = s.num_modes();
  P.M = Eigen::MatrixXd::Identity(M, M);
  P.D = (2.0 * s.ZetaVector().array() * s.Omega.array()).matrix().asDiagonal();
  P.K = (s.Omega.array().square()).matrix().asDiagonal().toDenseMatrix().cast<cd>();
  P.b_ref = s.b_ref;
  P.QA = [&s](double u, double k) -> StatusOr<Eigen::MatrixXcd> {
    AEROMU_ASSIGN_OR_RETURN(const aero::GeneralizedForces g, s.aero(k));
    return Eigen::MatrixXcd(s.DynamicPressure(u) * g.A);
  };
  P.start_omega = s.Omega;
  auto mine = SolvePkFlutter(P, {});
  ASSERT_TRUE(mine.ok()) << mine.status();
  ASSERT_TRUE(mine->has_value());
  std::printf("flutter: truth p-k %.6f m/s %.5f Hz, core p-k %.6f m/s %.5f Hz\n", (*mine)->speed_m_s,
              (*mine)->frequency_hz, first->speed_m_s, first->frequency_hz);
  EXPECT_NEAR((*mine)->speed_m_s, first->speed_m_s, 1e-6 * first->speed_m_s);
  EXPECT_NEAR((*mine)->frequency_hz, first->frequency_hz, 1e-5 * first->frequency_hz);
}

// A store on a soft mount near the torsion modes (three close roots): the flutter
// point found is a root of the flutter determinant, Z(i omega, u) singular.
TEST(TruthFlutter, StoreCaseFlutterPointIsSingular) {
  const aeroelastic::WingModel kth = Kth();
  TruthOptions o = SameAsNominal();
  WingEffects e;
  e.store = TipStore{1.48, 0.06, 0.127, 5.19, 0.05};
  auto t = BuildTruthSystem(kth, e, o);
  ASSERT_TRUE(t.ok()) << t.status();
  auto f = SolvePkFlutter(TruthPkProblem(*t), {});
  ASSERT_TRUE(f.ok()) << f.status();
  ASSERT_TRUE(f->has_value());
  const double u = (*f)->speed_m_s, w = 2 * std::numbers::pi * (*f)->frequency_hz;
  auto L = AeroLoads(*t, u, w * t->b_ref / u);
  ASSERT_TRUE(L.ok());
  const TruthStructuralMatrices s = StructuralMatrices(*t);
  const Eigen::MatrixXcd Z = -w * w * s.M.cast<cd>() + cd(0, w) * s.D.cast<cd>() + s.K - L->QA;
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(Z);
  const Eigen::VectorXd sv = svd.singularValues();
  EXPECT_LT(sv(sv.size() - 1) / sv(0), 1e-7) << "u = " << u << " f = " << (*f)->frequency_hz;
  EXPECT_GT(u, 10.0);
  EXPECT_LT(u, 30.0);
}

// Softened root elements: the static tip compliance, sum_j w_tip,j^2 / omega_j^2 over
// the modes, equals the beam's  L^3/(3 EI) + (1/s - 1)(L^3 - (L - l)^3)/(3 EI).
TEST(TruthStructure, SoftenedRootHasTheBeamsStaticCompliance) {
  aeroelastic::WingModel kth = Kth();
  kth.structure.point_masses.clear();
  TruthOptions o = SameAsNominal();
  o.elements = 64;
  o.modes = 30;
  WingEffects e;
  e.root = RootCompliance{0.075, 0.3};  // 3 elements of 0.025 m
  auto truth = BuildTruthSystem(kth, e, o);
  ASSERT_TRUE(truth.ok()) << truth.status();
  const structure::ModeShapeValues tip = truth->modal.ShapeAt(kth.structure.semispan);
  const double c = (tip.w.array().square() / truth->modal.omega.array().square()).sum();
  const double L = 1.6, l = 0.075, EI = 48.72, s = 0.3;
  const double exact = L * L * L / (3 * EI) + (1 / s - 1) * (L * L * L - std::pow(L - l, 3)) / (3 * EI);
  std::printf("softened root: static tip compliance %.6e vs beam %.6e\n", c, exact);
  EXPECT_NEAR(c / exact, 1.0, 2e-4);  // modal truncation at 30 modes
}

// A store on a very stiff mount moves with the wing: the FRF below the mount
// frequency equals that of the same mass rigidly attached (a point mass).
TEST(TruthSystem, StiffStoreIsARigidPointMass) {
  const aeroelastic::WingModel kth = Kth();
  TruthOptions o = SameAsNominal();
  WingEffects store, rigid;
  store.store = TipStore{1.5, 0.1, 0.05, 2000.0, 0.02};
  rigid.added_masses.push_back(AddedMass{1.5, 0.1, 0.05, 0.0, 0.0});
  auto a = BuildTruthSystem(kth, store, o);
  auto b = BuildTruthSystem(kth, rigid, o);
  ASSERT_TRUE(a.ok() && b.ok());
  for (double f : {1.0, 4.0, 8.0, 12.0}) {
    auto ra = EvaluateTruthResponse(*a, f, 10.0), rb = EvaluateTruthResponse(*b, f, 10.0);
    ASSERT_TRUE(ra.ok() && rb.ok());
    // Rigid-mass limit up to the store's own (f / f_s)^2 ~ 4e-5 and the 5 modes'
    // truncation of the point mass (the rigid mass is in the FE, the store in modal space).
    EXPECT_LT((ra->flap - rb->flap).norm() / rb->flap.norm(), 5e-3) << f;
  }
}

// Pure blockage dq is the same flow at u sqrt(1 + dq): H(f, u; dq) = H(f, u sqrt(1 + dq)).
TEST(TruthSystem, BlockageIsASpeedScale) {
  const aeroelastic::WingModel kth = Kth();
  TruthOptions o = SameAsNominal();
  WingEffects w;
  w.wall = WallInterference{0.08, 0.0, 0.3};
  auto a = BuildTruthSystem(kth, w, o);
  auto b = BuildTruthSystem(kth, {}, o);
  ASSERT_TRUE(a.ok() && b.ok());
  for (double f : {1.0, 3.0, 6.0}) {
    auto ra = EvaluateTruthResponse(*a, f, 10.0), rb = EvaluateTruthResponse(*b, f, 10.0 * std::sqrt(1.08));
    ASSERT_TRUE(ra.ok() && rb.ok());
    EXPECT_LT((ra->flap - rb->flap).norm() / rb->flap.norm(), 1e-9) << f;
  }
}

// Steady gust = steady incidence: at k -> 0 the gust column equals the load of a unit
// rigid pitch about the elastic axis, which the lifting line gives through the modes
// only approximately, so compare the strip gust with strip theory's pitch column
// through the generalised coordinates of the rigid pitch (Helmbold factor 1).
TEST(StripGust, SteadyGustIsAnIncidence) {
  const aeroelastic::WingModel kth = Kth();
  auto modal = structure::ComputeModalModel(kth.structure);
  ASSERT_TRUE(modal.ok());
  const Eigen::VectorXcd g = StripGustColumn(kth.structure, *modal, 0.175, 0.0, 1.0);
  // Steady strip lift per unit incidence is 2 pi c q at the quarter chord:
  // g_j = int 2 pi c [w_j - (x_qc - x_ea) theta_j] dy.
  Eigen::VectorXd ref = Eigen::VectorXd::Zero(modal->num_modes());
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double y = (i + 0.5) * 1.6 / n;
    const structure::Station s = kth.structure.SectionAt(y);
    const structure::ModeShapeValues m = modal->ShapeAt(y);
    ref += (1.6 / n) * 2 * std::numbers::pi * s.chord * (m.w - (0.25 - s.elastic_axis) * s.chord * m.theta);
  }
  EXPECT_LT((g - ref.cast<cd>()).norm() / ref.norm(), 1e-5);
}

}  // namespace
}  // namespace aeromu::tunnel
