#include "core/aero/lifting_line_operator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <type_traits>

#include "core/aero/lifting_line_kernel.h"
#include "core/aero/strip_theory.h"
#include "core/common/format.h"

namespace aeromu::aero {
namespace {

constexpr double kPi = std::numbers::pi;
const cd kI(0.0, 1.0);
constexpr int kPointsPerInterval = 8;  // Gauss points in theta per element (or flap-split part)

template <typename T>
void Append(std::string* key, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  key->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

void Append(std::string* key, const std::vector<double>& v) {
  Append(key, v.size());
  key->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

void Append(std::string* key, const std::vector<SectionGeometry>& v) {
  Append(key, v.size());
  for (const SectionGeometry& g : v) {
    Append(key, g.b);
    Append(key, g.a);
    Append(key, g.c);
  }
}

}  // namespace

StatusOr<LiftingLineSampling> LiftingLineSampling::Of(const structure::WingStructure& wing,
                                                      const Eigen::VectorXd& node_y, double b_ref, double k,
                                                      const LiftingLineOptions& options) {
  LiftingLineSampling s;
  const double L = wing.semispan;
  s.semispan = L;
  s.b_ref = b_ref;
  s.k = k;
  s.options = options;
  s.node_y = node_y;
  // The stations of SpanwiseSolver::Create (y_j = L cos theta_j).
  s.station_theta = lifting_line::CollocationTheta(options.CirculationTerms(), lifting_line::Collocation::kMidpoint);
  for (double t : s.station_theta) s.station_section.push_back(SectionGeometryAt(wing, L * std::cos(t)));

  // Quadrature over the FE elements, split at the flap ends, in theta (y = L cos theta)
  // so that the square-root tip behaviour of phi_n is integrated exactly enough.
  std::vector<double> breaks(node_y.data(), node_y.data() + node_y.size());
  if (wing.flap) {
    for (double yf : {wing.flap->y_start, wing.flap->y_end})
      if (yf > 0.0 && yf < L) breaks.push_back(yf);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(),
                           [L](double a, double b) { return std::abs(a - b) <= 1e-12 * L; }),
               breaks.end());
  std::vector<double> gx, gw;
  lifting_line::GaussLegendre(kPointsPerInterval, &gx, &gw);
  for (std::size_t e = 0; e + 1 < breaks.size(); ++e) {
    const double t_hi = std::acos(std::clamp(breaks[e] / L, -1.0, 1.0));
    const double t_lo = std::acos(std::clamp(breaks[e + 1] / L, -1.0, 1.0));
    const double mid = 0.5 * (t_hi + t_lo), half = 0.5 * (t_hi - t_lo);
    for (int q = 0; q < kPointsPerInterval; ++q) {
      const double t = mid + half * gx[q];
      s.load_theta.push_back(t);
      s.load_weight.push_back(half * gw[q] * L * std::sin(t));  // dy = L sin(theta) dtheta
      s.load_section.push_back(SectionGeometryAt(wing, L * std::cos(t)));
    }
  }
  return s;
}

namespace {

std::string KeyOf(const LiftingLineSampling& s, double end_plate_height) {
  std::string key;
  Append(&key, s.semispan);
  Append(&key, s.b_ref);
  Append(&key, s.k);
  Append(&key, s.options.terms);
  Append(&key, static_cast<int>(s.options.kernel));
  Append(&key, s.options.induced_apparent_mass);
  Append(&key, s.options.quadrature_points);
  Append(&key, end_plate_height);
  Append(&key, std::vector<double>(s.node_y.data(), s.node_y.data() + s.node_y.size()));
  Append(&key, s.station_theta);
  Append(&key, s.station_section);
  Append(&key, s.load_theta);
  Append(&key, s.load_weight);
  Append(&key, s.load_section);
  return key;
}

}  // namespace

std::string LiftingLineSampling::Key() const { return KeyOf(*this, options.end_plate_height); }

std::string LiftingLineSampling::WingKey() const {
  return KeyOf(*this, options.end_plate_height > 0.0 ? 1.0 : 0.0);
}

// Section values at one load quadrature point, per unit of the modal (w, theta).
struct LoadPoint {
  Matrix3cd Anc;               // Abar_nc(k_loc)
  Eigen::Vector2cd per_gamma;  // (L, M) per unit Gamma/u: r C / (2 pi b g)
  Eigen::Vector2cd per_wi;     // (L, M) per unit w_i/u (induced apparent mass only)
};

struct LiftingLineOperator::WingPart {
  Eigen::MatrixXcd station_downwash;  // N x sines: the sines' trailing wake at the stations
  std::vector<RowVector3cd> upwash;   // s(k_loc) at the stations, UpwashRow
  std::vector<LoadPoint> load;
  Eigen::MatrixXd basis;        // Q x N, BasisN at the load points
  Eigen::MatrixXcd load_downwash;  // Q x sines, the sines' wake at the load points (induced apparent mass)
  bool induced_mass = false;
};

StatusOr<LiftingLineOperator> LiftingLineOperator::Create(const LiftingLineSampling& sampling,
                                                          const LiftingLineOperator* same_wing) {
  const LiftingLineOptions& options = sampling.options;
  if (Status s = options.Validate(); !s.ok()) return s;
  const double L = sampling.semispan, b_ref = sampling.b_ref, k = sampling.k;
  const int sines = options.terms;
  const int N = options.CirculationTerms();
  const std::vector<double>& qtheta = sampling.load_theta;
  const int Q = static_cast<int>(qtheta.size());
  const double nu = k / b_ref;
  if (static_cast<int>(sampling.station_theta.size()) != N || sampling.load_section.size() != qtheta.size() ||
      sampling.load_weight.size() != qtheta.size())
    return InvalidArgument("lifting line: inconsistent sampling");

  LiftingLineOperator op;
  op.sampling_ = sampling;
  if (same_wing && same_wing->sampling_.WingKey() == sampling.WingKey()) {
    op.wing_ = same_wing->wing_;
  } else {
    auto wing = std::make_shared<WingPart>();
    wing->station_downwash =
        lifting_line::InducedDownwashMatrix(L, nu, options.kernel, sines, options.quadrature_points, sampling.station_theta);
    // 3/4-chord upwash rows Q/u = s(k_loc) [w, theta, delta] at the stations.
    for (const SectionGeometry& geo : sampling.station_section) wing->upwash.push_back(UpwashRow(k * geo.b / b_ref, geo));
    wing->induced_mass = options.induced_apparent_mass && nu > 0.0;
    if (wing->induced_mass)
      wing->load_downwash =
          lifting_line::InducedDownwashMatrix(L, nu, options.kernel, sines, options.quadrature_points, qtheta);
    wing->basis.resize(Q, N);
    wing->load.resize(qtheta.size());
    for (int q = 0; q < Q; ++q) {
      const double t = qtheta[q];
      const SectionGeometry& geo = sampling.load_section[q];
      const double kl = k * geo.b / b_ref;
      LoadPoint& p = wing->load[q];
      p.Anc = NoncirculatoryLoads(kl, geo);
      // Circulatory (L, M) per unit Gamma/u at the quarter chord: r C / (2 pi b g).
      p.per_gamma = CirculatoryLoadVector(geo).head<2>() *
                    (TheodorsenC(kl) / (2.0 * kPi * geo.b * CirculationTransferG(kl)));
      // Induced downwash acts as a plunge velocity w_i (w up): equivalent w = w_i/(i omega),
      // i.e. Anc(:, 0) (w_i/u)/(i nu); only the apparent-mass (B) part of column 0 is non-zero.
      if (wing->induced_mass) p.per_wi = p.Anc.block<2, 1>(0, 0) / (kI * nu);
      for (int n = 0; n < N; ++n) wing->basis(q, n) = lifting_line::BasisN(n, sines, t);
    }
    op.wing_ = std::move(wing);
  }

  lifting_line::SpanwiseOptions so;
  so.terms = options.terms;
  so.kernel = options.kernel;
  so.quadrature_points = options.quadrature_points;
  AEROMU_ASSIGN_OR_RETURN(op.solver_,
                          lifting_line::SpanwiseSolver::Create(L, options.end_plate_height, sampling.station_section,
                                                               b_ref, k, so, &op.wing_->station_downwash));
  for (int q = 0; q < Q; ++q) {
    const SectionGeometry& geo = sampling.load_section[q];
    if (!(geo.b > 0.0) || !std::isfinite(geo.b))
      return InvalidValue("semichord at y", L * std::cos(qtheta[q]), "must be > 0");
  }
  if (op.wing_->induced_mass) {
    op.Dq_ = Eigen::MatrixXcd::Zero(Q, N);
    op.Dq_.leftCols(sines) = op.wing_->load_downwash;
    if (const lifting_line::EndPlateWake* plate = op.solver_.plate()) {
      std::vector<double> qy(qtheta.size());
      for (std::size_t q = 0; q < qtheta.size(); ++q) qy[q] = L * std::cos(qtheta[q]);
      op.Dq_ += plate->Downwash(qy);
    }
  }
  return op;
}

StatusOr<CirculationDecomposition> LiftingLineOperator::Apply(const structure::ModalModel& modal,
                                                              double flap_effectiveness,
                                                              double flap_effectiveness_lag) const {
  const double L = sampling_.semispan, b_ref = sampling_.b_ref, k = sampling_.k;
  const int M = modal.num_modes();
  if (M < 1 || modal.Phi.cols() != M) return InvalidValue("modal.omega.size()", M, "must be >= 1, one per column of Phi");
  if (modal.node_y.size() != sampling_.node_y.size() || modal.node_y != sampling_.node_y)
    return InvalidArgument("lifting-line operator: the modes' mesh (node_y) is not the one it was made for");
  const int N = solver_.terms();

  // Right-hand sides: 3/4-chord upwash Q/u of every mode and of the flap (delta column;
  // it vanishes off the flap, where c = 1 gives T10 = T11 = 0).
  Eigen::MatrixXcd rhs(N, M + 1);
  for (int j = 0; j < N; ++j) {
    const RowVector3cd& s = wing_->upwash[j];
    const structure::ModeShapeValues sh = modal.ShapeAt(solver_.y()[j]);
    for (int m = 0; m < M; ++m) rhs(j, m) = s(0) * sh.w(m) + s(1) * sh.theta(m);
    rhs(j, M) = s(2);
    // Flap effectiveness scales the flap's circulatory upwash (zero off the flap).
    if (flap_effectiveness != 1.0) {
      const SectionGeometry& geo = solver_.sections()[j];
      rhs(j, M) *= FlapEffectiveness(flap_effectiveness, flap_effectiveness_lag, k * geo.b / b_ref, geo);
    }
  }
  CirculationDecomposition out;
  out.k = k;
  out.gamma = solver_.Solve(rhs).transpose();  // (M+1) x N

  // Generalised loads, Eqs. (6)-(7): the modal projections S = [w; theta] of the section loads.
  out.A0 = Eigen::MatrixXcd::Zero(M, M);
  out.a0 = Eigen::VectorXcd::Zero(M);
  out.V = Eigen::MatrixXcd::Zero(M, N);
  Eigen::MatrixXd S(2, M);
  for (std::size_t q = 0; q < wing_->load.size(); ++q) {
    const double wq = sampling_.load_weight[q];
    const double y = L * std::cos(sampling_.load_theta[q]);
    const LoadPoint& p = wing_->load[q];
    const structure::ModeShapeValues sh = modal.ShapeAt(y);
    S.row(0) = sh.w.transpose();
    S.row(1) = sh.theta.transpose();
    out.A0.noalias() += wq * (S.transpose().cast<cd>() * p.Anc.topLeftCorner<2, 2>() * S.cast<cd>());
    out.a0.noalias() += wq * (S.transpose().cast<cd>() * p.Anc.block<2, 1>(0, 2));
    const Eigen::VectorXcd proj = S.transpose().cast<cd>() * p.per_gamma;  // M
    Eigen::VectorXcd proj_nc;
    if (wing_->induced_mass) proj_nc = S.transpose().cast<cd>() * p.per_wi;
    for (int n = 0; n < N; ++n) {
      out.V.col(n) += (wq * wing_->basis(static_cast<Eigen::Index>(q), n)) * proj;
      if (wing_->induced_mass) out.V.col(n) += (wq * Dq_(static_cast<Eigen::Index>(q), n)) * proj_nc;
    }
  }
  return out;
}

std::size_t LiftingLineOperator::MemoryBytes() const {
  const std::size_t N = static_cast<std::size_t>(solver_.terms());
  const std::size_t Q = wing_->load.size();
  // The sampling, the wing part (counted in full even when shared), the solver.
  return sizeof(*this) + sizeof(WingPart) + Q * (sizeof(LoadPoint) + 3 * sizeof(double) + sizeof(SectionGeometry)) +
         static_cast<std::size_t>(wing_->basis.size()) * sizeof(double) +
         static_cast<std::size_t>(wing_->load_downwash.size() + wing_->station_downwash.size() + Dq_.size()) * sizeof(cd) +
         N * N * 3 * sizeof(cd) + N * (sizeof(RowVector3cd) + 2 * sizeof(SectionGeometry) + 4 * sizeof(double));
}

}  // namespace aeromu::aero
