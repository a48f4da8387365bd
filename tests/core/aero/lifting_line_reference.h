// The lifting line as it was computed before the mode-independent operator was split
// off (core/aero/lifting_line.cc at ed1c113, verbatim but for the name): every
// quantity recomputed from the wing and the modes at every call. The independent
// reference of lifting_line_operator_test.cc, which requires the operator path
// (fresh or cached) to reproduce it bit for bit. For tests only.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/aero/lifting_line.h"
#include "core/aero/lifting_line_kernel.h"
#include "core/aero/lifting_line_solver.h"
#include "core/aero/strip_theory.h"
#include "core/aero/theodorsen.h"
#include "core/common/format.h"

namespace aeromu::aero::testing {

inline StatusOr<CirculationDecomposition> ReferenceLiftingLine(const structure::WingStructure& wing,
                                                               const structure::ModalModel& modal,
                                                               double b_ref, double k,
                                                               const LiftingLineOptions& options) {
  constexpr double kPi = std::numbers::pi;
  const cd kI(0.0, 1.0);
  constexpr int kPointsPerInterval = 8;
  auto Bad = [](const std::string& key, double value, const char* why) { return InvalidValue(key, value, why); };
  if (Status s = options.Validate(); !s.ok()) return s;
  if (!(std::isfinite(b_ref) && b_ref > 0.0)) return Bad("b_ref", b_ref, "must be > 0");
  if (!(std::isfinite(k) && k >= 0.0)) return Bad("k", k, "must be >= 0");
  const double L = wing.semispan;
  if (!(std::isfinite(L) && L > 0.0)) return Bad("structure.semispan", L, "must be > 0");
  const int M = modal.num_modes();
  const int nodes = static_cast<int>(modal.node_y.size());
  if (M < 1) return Bad("modal.omega.size()", M, "must be >= 1");
  if (nodes < 2) return Bad("modal.node_y.size()", nodes, "must be >= 2");
  if (modal.Phi.rows() != modal.Dofs().size() || modal.Phi.cols() != M)
    return Bad("modal.Phi.rows()", modal.Phi.rows(),
               "must be 3 (nodes - 1) (plus spring-held root rotations) with one column per mode");
  if (std::abs(modal.node_y(0)) > 1e-9 * L || std::abs(modal.node_y(nodes - 1) - L) > 1e-9 * L)
    return Bad("modal.node_y.back()", modal.node_y(nodes - 1),
               "the nodes must run from the root y = 0 to the tip y = structure.semispan");
  for (int i = 1; i < nodes; ++i)
    if (!(modal.node_y(i) > modal.node_y(i - 1)))
      return Bad("modal.node_y[" + std::to_string(i) + "]", modal.node_y(i), "must be ascending");

  lifting_line::Planform planform;
  planform.semispan = L;
  planform.end_plate_height = options.end_plate_height;
  planform.section = [&wing](double y) { return SectionGeometryAt(wing, y); };
  lifting_line::SpanwiseOptions so;
  so.terms = options.terms;
  so.kernel = options.kernel;
  so.quadrature_points = options.quadrature_points;
  StatusOr<lifting_line::SpanwiseSolver> solver =
      lifting_line::SpanwiseSolver::Create(planform, b_ref, k, so);
  if (!solver.ok()) return solver.status();
  const int N = solver->terms();  // sines (+ the end plate's tip term)
  const int sines = solver->sines();

  // Right-hand sides: 3/4-chord upwash Q/u of every mode and of the flap (delta column;
  // it vanishes off the flap, where c = 1 gives T10 = T11 = 0).
  Eigen::MatrixXcd rhs(N, M + 1);
  for (int j = 0; j < N; ++j) {
    const double y = solver->y()[j];
    const SectionGeometry& geo = solver->sections()[j];
    const RowVector3cd s = UpwashRow(k * geo.b / b_ref, geo);
    const structure::ModeShapeValues sh = modal.ShapeAt(y);
    for (int m = 0; m < M; ++m) rhs(j, m) = s(0) * sh.w(m) + s(1) * sh.theta(m);
    rhs(j, M) = s(2);
    // Flap effectiveness scales the flap's circulatory upwash (zero off the flap).
    if (wing.flap && wing.flap->effectiveness != 1.0)
      rhs(j, M) *= FlapEffectiveness(wing.flap->effectiveness, wing.flap->effectiveness_lag, k * geo.b / b_ref, geo);
  }
  CirculationDecomposition out;
  out.k = k;
  out.gamma = solver->Solve(rhs).transpose();  // (M+1) x N

  // Quadrature over the FE elements, split at the flap ends, in theta (y = L cos theta)
  // so that the square-root tip behaviour of phi_n is integrated exactly enough.
  std::vector<double> breaks(modal.node_y.data(), modal.node_y.data() + nodes);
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
  std::vector<double> qtheta, qweight;  // dy = L sin(theta) dtheta folded into the weight
  for (std::size_t e = 0; e + 1 < breaks.size(); ++e) {
    const double t_hi = std::acos(std::clamp(breaks[e] / L, -1.0, 1.0));
    const double t_lo = std::acos(std::clamp(breaks[e + 1] / L, -1.0, 1.0));
    const double mid = 0.5 * (t_hi + t_lo), half = 0.5 * (t_hi - t_lo);
    for (int q = 0; q < kPointsPerInterval; ++q) {
      const double t = mid + half * gx[q];
      qtheta.push_back(t);
      qweight.push_back(half * gw[q] * L * std::sin(t));
    }
  }
  const double nu = k / b_ref;
  const bool induced_mass = options.induced_apparent_mass && nu > 0.0;
  Eigen::MatrixXcd Dq;
  if (induced_mass) {
    Dq = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(qtheta.size()), N);
    Dq.leftCols(sines) = lifting_line::InducedDownwashMatrix(L, nu, options.kernel, sines,
                                                             options.quadrature_points, qtheta);
    if (const lifting_line::EndPlateWake* plate = solver->plate()) {
      std::vector<double> qy(qtheta.size());
      for (std::size_t q = 0; q < qtheta.size(); ++q) qy[q] = L * std::cos(qtheta[q]);
      Dq += plate->Downwash(qy);
    }
  }

  out.A0 = Eigen::MatrixXcd::Zero(M, M);
  out.a0 = Eigen::VectorXcd::Zero(M);
  out.V = Eigen::MatrixXcd::Zero(M, N);
  Eigen::MatrixXd S(2, M);
  for (std::size_t q = 0; q < qtheta.size(); ++q) {
    const double t = qtheta[q], wq = qweight[q];
    const double y = L * std::cos(t);
    const SectionGeometry geo = SectionGeometryAt(wing, y);
    if (!(geo.b > 0.0) || !std::isfinite(geo.b)) return Bad("semichord at y", y, "must be > 0");
    const double kl = k * geo.b / b_ref;
    const structure::ModeShapeValues sh = modal.ShapeAt(y);
    S.row(0) = sh.w.transpose();
    S.row(1) = sh.theta.transpose();
    const Matrix3cd Anc = NoncirculatoryLoads(kl, geo);
    out.A0.noalias() += wq * (S.transpose().cast<cd>() * Anc.topLeftCorner<2, 2>() * S.cast<cd>());
    out.a0.noalias() += wq * (S.transpose().cast<cd>() * Anc.block<2, 1>(0, 2));
    // Circulatory (L, M) per unit Gamma/u at the quarter chord: r C / (2 pi b g).
    const Eigen::Vector2cd per_gamma = CirculatoryLoadVector(geo).head<2>() *
                                       (TheodorsenC(kl) / (2.0 * kPi * geo.b * CirculationTransferG(kl)));
    const Eigen::VectorXcd proj = S.transpose().cast<cd>() * per_gamma;  // M
    Eigen::VectorXcd proj_nc;
    if (induced_mass) {
      // Induced downwash acts as a plunge velocity w_i (w up): equivalent w = w_i/(i omega),
      // i.e. Anc(:, 0) (w_i/u)/(i nu); only the apparent-mass (B) part of column 0 is non-zero.
      const Eigen::Vector2cd per_wi = Anc.block<2, 1>(0, 0) / (kI * nu);
      proj_nc = S.transpose().cast<cd>() * per_wi;
    }
    for (int n = 0; n < N; ++n) {
      out.V.col(n) += (wq * lifting_line::BasisN(n, sines, t)) * proj;
      if (induced_mass) out.V.col(n) += (wq * Dq(q, n)) * proj_nc;
    }
  }
  return out;
}


}  // namespace aeromu::aero::testing
