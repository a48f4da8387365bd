// The fits' aerodynamic correction (forward_model.h, AeroCorrection) against
// independent formulations: a constant real factor 1 + c on every row is the
// dynamic pressure times 1 + c (the density), and a per-row factor linear in k
// is the core's ComputeFrf on aerodynamics whose rows are scaled by hand.
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>

#include "core/aeroelastic/frequency_response.h"
#include "core/diagnosis/forward_model.h"
#include "core/io/model_file.h"
#include "tests/common/kth_model.h"

namespace aeromu::diagnosis {
namespace {

aeroelastic::WingModel Kth() { return testing::KthModel(); }

// Two speeds, every sensor, 1-15 Hz (values are irrelevant: only the lines are used).
DataSet Lines(const aeroelastic::WingModel& m) {
  std::vector<io::MeasuredFrfRow> rows;
  for (double u : {6.0, 12.0})
    for (const auto& s : m.structure.sensors)
      for (double f = 1.0; f <= 15.0 + 1e-9; f += 0.25) rows.push_back({u, f, s.name, 1.0, 0.0, 0.9});
  DataOptions o;
  o.averages = 10;
  std::vector<std::string> names;
  for (const auto& s : m.structure.sensors) names.push_back(s.name);
  auto d = BuildDataSet(rows, names, o, "test");
  EXPECT_TRUE(d.ok()) << d.status().message();
  return *d;
}

double MaxRelative(const std::vector<std::complex<double>>& a, const std::vector<std::complex<double>>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]) / std::abs(b[i]));
  return e;
}

// The KTH model's forward model on Lines(), at the lines themselves (no window).
struct Fixture {
  aeroelastic::WingModel m = Kth();
  DataSet d = Lines(m);
  std::vector<bool> all = std::vector<bool>(d.num_speeds(), true);
  std::optional<ForwardModel> fm;
  explicit Fixture(bool sample_decomposition = false) {
    ForwardOptions fo;
    fo.hann_window = false;
    fo.theory = aero::Theory::kLiftingLine;  // the model's: the correction per term needs its gammas
    fo.sample_decomposition = sample_decomposition;
    auto f = ForwardModel::Create(m, d, fo);
    EXPECT_TRUE(f.ok()) << f.status().message();
    if (f.ok()) fm = std::move(*f);
  }
  /// The fits' prediction with correction `c`.
  std::vector<std::complex<double>> Corrected(const AeroCorrection& c) const {
    std::vector<std::complex<double>> y;
    EXPECT_TRUE(fm->Predict(fm->fit_nominal_system(), {}, all, &y, true, &fm->fit_nominal_samples(), &c).ok());
    return y;
  }
  /// Largest |y - H| / |H| over every point, H the core's ComputeFrf of `s` at the lines.
  double ErrorAgainstCoreFrf(const aeroelastic::AeroelasticSystem& s, const std::vector<std::complex<double>>& y) const {
    double e = 0.0;
    for (int i = 0; i < d.num_speeds(); ++i) {
      auto frf = aeroelastic::ComputeFrf(s, d.speeds_m_s[i], d.frequency_hz[i], d.sensor_rows);
      EXPECT_TRUE(frf.ok()) << frf.status().message();
      if (!frf.ok()) return std::numeric_limits<double>::infinity();
      for (std::size_t p = 0; p < d.points.size(); ++p) {
        const DataPoint& dp = d.points[p];
        if (dp.speed != i) continue;
        const std::complex<double> ref = frf->g(dp.sensor_row, dp.line);
        e = std::max(e, std::abs(y[p] - ref) / std::abs(ref));
      }
    }
    return e;
  }
};

TEST(AeroCorrection, ConstantRealFactorIsTheDynamicPressure) {
  const Fixture x;
  ASSERT_TRUE(x.fm);
  const ForwardModel& fm = *x.fm;
  AeroCorrection c;
  c.c = Eigen::MatrixXcd::Constant(1, 1, 0.1);
  c.k_ref = fm.correction_k_ref();
  std::vector<std::complex<double>> denser;
  aeroelastic::AeroelasticSystem s = fm.fit_nominal_system();
  s.density *= 1.1;
  ASSERT_TRUE(fm.Predict(s, {}, x.all, &denser, true, &fm.fit_nominal_samples()).ok());
  EXPECT_LT(MaxRelative(x.Corrected(c), denser), 1e-12);
  // c = 0: the uncorrected prediction bit for bit.
  std::vector<std::complex<double>> plain;
  AeroCorrection z;
  z.c = Eigen::MatrixXcd::Zero(5, 2);
  ASSERT_TRUE(fm.Predict(fm.fit_nominal_system(), {}, x.all, &plain, true, &fm.fit_nominal_samples()).ok());
  EXPECT_EQ(plain, x.Corrected(z));
}

// Without flap_loads the correction leaves the flap's loads a alone: the same as
// scaling A only by hand.
TEST(AeroCorrection, MotionOnlyLeavesTheFlapLoads) {
  const Fixture x;
  ASSERT_TRUE(x.fm);
  AeroCorrection c;
  c.k_ref = x.fm->correction_k_ref();
  c.c = Eigen::MatrixXcd::Constant(1, 1, std::complex<double>(0.08, -0.05));
  c.flap_loads = false;
  aeroelastic::AeroelasticSystem s = x.fm->fit_nominal_system();
  const auto base = s.aero;
  s.aero = [base](double k) -> StatusOr<aero::GeneralizedForces> {
    AEROMU_ASSIGN_OR_RETURN(aero::GeneralizedForces g, base(k));
    g.A *= std::complex<double>(1.08, -0.05);
    return g;
  };
  EXPECT_LT(x.ErrorAgainstCoreFrf(s, x.Corrected(c)), 1e-10);
}

TEST(AeroCorrection, PerModeRowsLinearInKMatchScaledAerodynamics) {
  const Fixture x;
  ASSERT_TRUE(x.fm);
  const int M = x.fm->fit_nominal_system().num_modes();
  AeroCorrection c;
  c.k_ref = x.fm->correction_k_ref();
  c.c.resize(M, 2);
  for (int r = 0; r < M; ++r) c.c.row(r) << std::complex<double>(0.05 * (r - 2), 0.03), std::complex<double>(-0.04, 0.02 * r);
  // Independent: the core's FRF on aerodynamics with rows scaled by 1 + c0 + c1 k / k_ref.
  aeroelastic::AeroelasticSystem s = x.fm->fit_nominal_system();
  const auto base = s.aero;
  const Eigen::MatrixXcd cc = c.c;
  const double k_ref = c.k_ref;
  s.aero = [base, cc, k_ref](double k) -> StatusOr<aero::GeneralizedForces> {
    AEROMU_ASSIGN_OR_RETURN(aero::GeneralizedForces g, base(k));
    for (Eigen::Index r = 0; r < g.A.rows(); ++r) {
      const std::complex<double> f = 1.0 + cc(r, 0) + cc(r, 1) * (k / k_ref);
      g.A.row(r) *= f;
      g.a(r) *= f;
    }
    return g;
  };
  EXPECT_LT(x.ErrorAgainstCoreFrf(s, x.Corrected(c)), 1e-10);
}

// On circulation terms, every gamma_mn of Eqs. (6)-(7) times 1 + c_n0 + c_n1 k / k_ref:
// the core's FRF on the decomposition reassembled with the scaled gammas.
TEST(AeroCorrection, OnTermsScalesTheCirculationCoefficients) {
  const Fixture x(/*sample_decomposition=*/true);
  ASSERT_TRUE(x.fm);
  const int N = x.fm->circulation_terms();
  ASSERT_EQ(N, x.m.aero.terms);
  AeroCorrection c;
  c.k_ref = x.fm->correction_k_ref();
  c.on_terms = true;
  c.c.resize(N, 2);
  for (int n = 0; n < N; ++n) c.c.row(n) << std::complex<double>(0.04 * n - 0.1, 0.02), std::complex<double>(0.03, -0.01 * n);
  aeroelastic::AeroelasticSystem s = x.fm->fit_nominal_system();
  const auto dec = s.decomposition;
  const Eigen::MatrixXcd cc = c.c;
  const double k_ref = c.k_ref;
  s.aero = [dec, cc, k_ref](double k) -> StatusOr<aero::GeneralizedForces> {
    AEROMU_ASSIGN_OR_RETURN(aero::CirculationDecomposition g, dec(k));
    Eigen::MatrixXcd gamma = g.gamma;
    for (Eigen::Index n = 0; n < gamma.cols(); ++n) gamma.col(n) *= 1.0 + cc(n, 0) + cc(n, 1) * (k / k_ref);
    return g.Assemble(gamma);
  };
  EXPECT_LT(x.ErrorAgainstCoreFrf(s, x.Corrected(c)), 1e-10);
}

// The analytic derivatives with respect to the nuisance (frequency factors, the
// correction's Re/Im parts, on modes and on terms) against central differences
// of the prediction itself (step 1e-6: truncation ~1e-12, round-off ~1e-10 |y|/h,
// hence the floor 1e-8 max |y| for columns that hardly act).
TEST(AeroCorrection, NuisanceDerivativesMatchCentralDifferences) {
  const aeroelastic::WingModel m = Kth();
  const DataSet d = Lines(m);
  ForwardOptions fo;  // with the Hann window
  fo.theory = aero::Theory::kLiftingLine;
  fo.sample_decomposition = true;
  auto fm = ForwardModel::Create(m, d, fo);
  ASSERT_TRUE(fm.ok()) << fm.status().message();
  const int M = fm->fit_nominal_system().num_modes(), N = fm->circulation_terms();
  const std::vector<bool> all(d.num_speeds(), true);
  for (bool on_terms : {false, true})
    for (bool flap_loads : {true, false}) {
      AeroCorrection c;
      c.k_ref = fm->correction_k_ref();
      c.on_terms = on_terms;
      c.flap_loads = flap_loads;
      c.c = Eigen::MatrixXcd::Constant(on_terms ? N : M, 2, std::complex<double>(0.05, -0.02));
      Eigen::VectorXd phi = Eigen::VectorXd::Constant(M, 1.01);
      std::vector<std::complex<double>> y0;
      Eigen::MatrixXcd dn;
      ASSERT_TRUE(fm->Predict(fm->fit_nominal_system(), phi, all, &y0, true, &fm->fit_nominal_samples(), &c, &dn).ok());
      ASSERT_EQ(dn.cols(), M + 2 * c.c.size());
      const double h = 1e-6;
      double y_max = 0.0;
      for (const auto& v : y0) y_max = std::max(y_max, std::abs(v));
      for (int col = 0; col < dn.cols(); ++col) {
        auto shifted = [&](double s) {
          Eigen::VectorXd ph = phi;
          AeroCorrection cc = c;
          if (col < M) {
            ph(col) += s;
          } else {
            const int e = (col - M) / 2;
            const int r = e / static_cast<int>(c.c.cols()), j = e % static_cast<int>(c.c.cols());
            cc.c(r, j) += (col - M) % 2 ? std::complex<double>(0.0, s) : std::complex<double>(s, 0.0);
          }
          std::vector<std::complex<double>> y;
          EXPECT_TRUE(fm->Predict(fm->fit_nominal_system(), ph, all, &y, true, &fm->fit_nominal_samples(), &cc).ok());
          return y;
        };
        const auto yp = shifted(h), ym = shifted(-h);
        double err = 0.0, scale = 0.0;
        for (std::size_t p = 0; p < y0.size(); ++p) {
          const std::complex<double> fd = (yp[p] - ym[p]) / (2.0 * h);
          err = std::max(err, std::abs(fd - dn(p, col)));
          scale = std::max(scale, std::abs(dn(p, col)));
        }
        EXPECT_LT(err, 1e-5 * scale + 1e-8 * y_max) << "column " << col << (on_terms ? " on terms" : " on modes")
                                     << (flap_loads ? "" : ", motion only");
      }
    }
}

}  // namespace
}  // namespace aeromu::diagnosis
