#include "core/aero/lifting_line_solver.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace aeromu::aero::lifting_line {
namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

std::vector<double> CollocationTheta(int terms, Collocation scheme) {
  std::vector<double> theta(terms);
  for (int j = 1; j <= terms; ++j) {
    theta[j - 1] = scheme == Collocation::kMidpoint ? (2.0 * j - 1.0) * kPi / (4.0 * terms)
                                                    : j * kPi / (2.0 * terms);
  }
  return theta;
}

StatusOr<SpanwiseSolver> SpanwiseSolver::Create(const Planform& planform, double b_ref, double k,
                                                const SpanwiseOptions& options) {
  if (!(planform.semispan > 0.0) || !std::isfinite(planform.semispan))
    return InvalidArgument("planform.semispan must be > 0");
  if (!planform.section) return InvalidArgument("planform.section is empty");
  if (options.terms < 1) return InvalidArgument("terms must be >= 1");
  const int N = options.terms + (planform.end_plate_height > 0.0 ? 1 : 0);  // unknowns and stations
  std::vector<SectionGeometry> sections;
  for (double t : CollocationTheta(N, options.collocation))
    sections.push_back(planform.section(planform.semispan * std::cos(t)));
  return Create(planform.semispan, planform.end_plate_height, sections, b_ref, k, options);
}

StatusOr<SpanwiseSolver> SpanwiseSolver::Create(double semispan, double end_plate_height,
                                                const std::vector<SectionGeometry>& station_sections,
                                                double b_ref, double k, const SpanwiseOptions& options,
                                                const Eigen::MatrixXcd* sine_downwash) {
  if (!(semispan > 0.0) || !std::isfinite(semispan)) return InvalidArgument("planform.semispan must be > 0");
  if (!(b_ref > 0.0) || !std::isfinite(b_ref)) return InvalidArgument("b_ref must be > 0");
  if (!(k >= 0.0) || !std::isfinite(k)) return InvalidArgument("k must be >= 0 and finite");
  if (options.terms < 1) return InvalidArgument("terms must be >= 1");
  if (options.quadrature_points < 2) return InvalidArgument("quadrature_points must be >= 2");

  if (!(std::isfinite(end_plate_height) && end_plate_height >= 0.0))
    return InvalidArgument("planform.end_plate_height must be >= 0");
  SpanwiseSolver s;
  const bool plate = end_plate_height > 0.0;
  s.sines_ = options.terms;
  const int N = options.terms + (plate ? 1 : 0);  // unknowns and stations
  if (static_cast<int>(station_sections.size()) != N)
    return InvalidArgument("lifting line: one section per collocation station is needed");
  if (sine_downwash && (sine_downwash->rows() != N || sine_downwash->cols() != s.sines_))
    return InvalidArgument("lifting line: the sines' downwash must be stations x terms");
  const double L = semispan;
  s.nu_ = k / b_ref;
  s.theta_ = CollocationTheta(N, options.collocation);
  s.y_.resize(N);
  s.sections_ = station_sections;
  s.G_.resize(N);
  for (int j = 0; j < N; ++j) {
    s.y_[j] = L * std::cos(s.theta_[j]);
    const double b = s.sections_[j].b;
    if (!(b > 0.0) || !std::isfinite(b)) {
      std::ostringstream os;
      os << "semichord at collocation station y = " << s.y_[j] << " is " << b << ": must be > 0";
      return InvalidArgument(os.str());
    }
    s.G_(j) = 2.0 * kPi * b * CirculationTransferG(k * b / b_ref);
  }
  s.D_ = Eigen::MatrixXcd::Zero(N, N);
  s.D_.leftCols(s.sines_) =
      sine_downwash ? *sine_downwash
                    : InducedDownwashMatrix(L, s.nu_, options.kernel, s.sines_, options.quadrature_points, s.theta_);
  if (plate) {
    AEROMU_ASSIGN_OR_RETURN(EndPlateWake wake, EndPlateWake::Create(L, end_plate_height, s.nu_,
                                                                     options.kernel, s.sines_));
    s.D_ += wake.Downwash(s.y_);
    s.plate_ = std::move(wake);
  }
  Eigen::MatrixXcd A(N, N);
  for (int j = 0; j < N; ++j)
    for (int n = 0; n < N; ++n) A(j, n) = BasisN(n, s.sines_, s.theta_[j]) + s.G_(j) * s.D_(j, n);
  s.lu_.compute(A);
  const double rcond = s.lu_.rcond();
  if (!(rcond > 1e-14)) return NumericalIssue("lifting-line collocation matrix is singular");
  return s;
}

Eigen::MatrixXcd SpanwiseSolver::Solve(const Eigen::MatrixXcd& upwash) const {
  return lu_.solve(G_.asDiagonal() * upwash);
}

Eigen::VectorXcd SpanwiseSolver::Solve(
    const std::function<cd(double y, const SectionGeometry&)>& upwash) const {
  Eigen::VectorXcd q(y_.size());
  for (std::size_t j = 0; j < y_.size(); ++j) q(j) = upwash(y_[j], sections_[j]);
  return Solve(Eigen::MatrixXcd(q)).col(0);
}

cd CirculationAt(const Eigen::VectorXcd& gamma, double theta, int sines) {
  if (sines < 0) sines = static_cast<int>(gamma.size());
  cd sum = 0.0;
  for (int n = 0; n < gamma.size(); ++n) sum += gamma(n) * BasisN(n, sines, theta);
  return sum;
}

cd CirculatoryLift(const Planform& planform, double b_ref, double k, const Eigen::VectorXcd& gamma,
                   int points) {
  std::vector<double> x, w;
  GaussLegendre(points, &x, &w);
  const double L = planform.semispan;
  const int sines = static_cast<int>(gamma.size()) - (planform.end_plate_height > 0.0 ? 1 : 0);
  cd sum = 0.0;
  for (int q = 0; q < points; ++q) {
    const double t = 0.25 * kPi * (1.0 + x[q]);  // theta in [0, pi/2], dy = L sin(theta) dtheta
    const double y = L * std::cos(t);
    const double kl = k * planform.section(y).b / b_ref;
    sum += 0.25 * kPi * w[q] * L * std::sin(t) * 2.0 * TheodorsenC(kl) / CirculationTransferG(kl) *
           CirculationAt(gamma, t, sines);
  }
  return 2.0 * sum;
}

}  // namespace aeromu::aero::lifting_line
