#include "core/aeroelastic/pk_method.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/aeroelastic/assignment.h"
#include "core/common/format.h"
#include "core/common/scalar_search.h"

namespace aeromu::aeroelastic {
namespace {

using cd = std::complex<double>;

template <typename T>
std::string Str(const T& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

double Mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double den = a.squaredNorm() * b.squaredNorm();
  return den > 0.0 ? std::norm(a.dot(b)) / den : 0.0;
}

// Frequency scale of the system, for absolute tolerances.
double OmegaScale(const AeroelasticSystem& s) {
  return s.Omega.size() ? std::max(s.Omega.minCoeff(), 1e-6) : 1.0;
}

// Two roots are one when both the eigenvalue and the eigenvector coincide.
bool SameRoot(const PkPoint& a, const PkPoint& b, double scale) {
  return std::abs(a.p - b.p) < 1e-7 * scale && Mac(a.eta, b.eta) > 0.999;
}

// Eigen-decomposition of the first-order form of
// [I p^2 + 2 zeta Omega p + Omega^2 - q A(k)] eta = 0 at one (q, k).
Status FirstOrderEigen(const AeroelasticSystem& system, double q, double k,
                       Eigen::ComplexEigenSolver<Eigen::MatrixXcd>* eig) {
  const int M = system.num_modes();
  if (system.zeta.size() != 0 && system.zeta.size() != M) return InvalidArgument("p-k: zeta needs one value per mode");
  AEROMU_ASSIGN_OR_RETURN(const aero::GeneralizedForces G, system.aero(k));
  Eigen::MatrixXcd S = Eigen::MatrixXcd::Zero(2 * M, 2 * M);
  S.topRightCorner(M, M).setIdentity();
  S.bottomLeftCorner(M, M) = q * G.A;
  S.bottomLeftCorner(M, M).diagonal() -= system.Omega.array().square().matrix().cast<cd>();
  S.bottomRightCorner(M, M).diagonal() = (-2.0 * system.ZetaVector().cwiseProduct(system.Omega)).cast<cd>();
  eig->compute(S);
  if (eig->info() != Eigen::Success) return NumericalIssue("p-k: eigenvalue solver failed");
  return Status::Ok();
}

Status CheckTableRange(const AeroelasticSystem& system, double u, double k) {
  if (system.k_max > 0.0 && k > system.k_max)
    return OutOfRange("p-k at " + Str(u) + " m/s needs k = " + Str(k) +
                      " beyond the aerodynamic table (k_max = " + Str(system.k_max) +
                      "); raise aero.k_max or the lowest speed");
  return Status::Ok();
}

// One p-k root at speed u and dynamic pressure lambda q(u), from the guess p0.
// The p-k condition is the fixed point k = |Im p(k)| b / u of the eigenvalue
// p(k) nearest the iterate, i.e. a root of h(k) = |Im p(k)| b / u - k. Plain
// substitution k <- k + h converges only linearly, and slowly for heavily
// damped roots near divergence (rate ~0.95 seen there), so the step is a
// secant step on h, kept on the side of the root that h points to and inside
// the bracket [h > 0, h < 0] once one is known (bisection otherwise); damped
// substitution after 50 iterations breaks the rare 2-cycles.
StatusOr<PkPoint> SolveRoot(const AeroelasticSystem& system, double u, double lambda, cd p0,
                            const PkOptions& options) {
  const double q = lambda * system.DynamicPressure(u);
  const double scale = OmegaScale(system);
  const double b_u = system.b_ref / u;
  PkPoint pt;
  pt.speed_m_s = u;
  cd p = p0;
  double k = std::abs(p.imag()) * b_u;
  double k_prev = 0.0, h_prev = 0.0;
  double k_pos = -1.0, k_neg = -1.0;  // latest k with h > 0 and with h < 0 (-1: none yet)
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eig;
  for (int it = 1; it <= options.max_iterations; ++it) {
    pt.iterations = it;
    AEROMU_RETURN_IF_ERROR(CheckTableRange(system, u, k));
    AEROMU_RETURN_IF_ERROR(FirstOrderEigen(system, q, k, &eig));
    // The root of this branch: the eigenvalue (upper half plane) nearest the iterate.
    int best = -1;
    double best_d = 0.0;
    for (int r = 0; r < eig.eigenvalues().size(); ++r) {
      const cd lam = eig.eigenvalues()(r);
      if (lam.imag() < -1e-9 * scale) continue;
      const double d = std::abs(lam - p);
      if (best < 0 || d < best_d) {
        best = r;
        best_d = d;
      }
    }
    if (best < 0) return NumericalIssue("p-k: no eigenvalue in the upper half plane at " + Str(u) + " m/s");
    p = eig.eigenvalues()(best);
    pt.eta = eig.eigenvectors().col(best).head(system.num_modes()).normalized();
    const double k_fixed = std::abs(p.imag()) * b_u;
    const double h = k_fixed - k;
    // Consistent when the root's own frequency and the one the aerodynamics were taken at agree.
    if (std::abs(h) / b_u <= options.tolerance * (std::abs(p) + scale)) {
      pt.converged = true;
      break;
    }
    (h > 0.0 ? k_pos : k_neg) = k;
    double k_next = k_fixed;
    if (it > 50) {
      k_next = 0.5 * (k + k_fixed);
    } else if (it > 1 && h != h_prev) {
      const double secant = k - h * (k - k_prev) / (h - h_prev);
      const bool bracketed = k_pos >= 0.0 && k_neg >= 0.0;
      const double lo = std::min(k_pos, k_neg), hi = std::max(k_pos, k_neg);
      if (bracketed) {
        k_next = secant > lo && secant < hi ? secant : 0.5 * (lo + hi);
      } else if (secant >= 0.0 && (secant - k) * h > 0.0 && std::abs(secant - k) <= 1e3 * std::abs(h)) {
        k_next = secant;  // towards the root, as substitution would go, but further
      }
    }
    k_prev = k;
    h_prev = h;
    k = k_next;
  }
  pt.p = p;
  pt.k = std::abs(p.imag()) * b_u;
  return pt;
}

// The M branch roots at one point of a continuation path; t is the path
// coordinate (lambda on the homotopy, u on the speed path).
struct Roots {
  double t = 0.0;
  std::vector<PkPoint> branch;
};

enum class Path { kHomotopy, kSpeed };

// Continues all branches along a path from one point to the next, halving the
// step while the continuation is ambiguous.
class Tracker {
 public:
  Tracker(const AeroelasticSystem& system, const PkOptions& options, PkSummary* summary, double u_s)
      : system_(system), options_(options), summary_(summary), u_s_(u_s), M_(system.num_modes()),
        scale_(OmegaScale(system)) {}

  // Roots at t continued from `from`; `before` (may be null) is the point
  // before `from` on the path, for the linear predictor. With `after` (a point
  // beyond t, already tracked) the guess interpolates through all three.
  StatusOr<Roots> Advance(Path path, const Roots* before, const Roots& from, double t, int depth = 0,
                          const Roots* after = nullptr) {
    const double u = path == Path::kHomotopy ? u_s_ : t;
    const double lambda = path == Path::kHomotopy ? t : 1.0;
    if (options_.stop.stop_requested()) return Cancelled("p-k sweep cancelled at " + Str(u) + " m/s");
    std::vector<cd> guess(M_);
    for (int j = 0; j < M_; ++j) {
      const cd p1 = from.branch[j].p;
      const double t1 = from.t;
      guess[j] = p1;
      if (after && before && before->t != t1) {  // quadratic through before, from, after
        const double t0 = before->t, t2 = after->t;
        const cd p0 = before->branch[j].p, p2 = after->branch[j].p;
        guess[j] = p0 * ((t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2))) +
                   p1 * ((t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2))) +
                   p2 * ((t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1)));
      } else if (after) {
        guess[j] = p1 + (after->branch[j].p - p1) * ((t - t1) / (after->t - t1));
      } else if (before && before->t != t1) {
        guess[j] = p1 + (p1 - before->branch[j].p) * ((t - t1) / (t1 - before->t));
      }
    }
    std::vector<PkPoint> pts;
    for (int j = 0; j < M_; ++j) {
      AEROMU_ASSIGN_OR_RETURN(PkPoint pt, SolveRoot(system_, u, lambda, guess[j], options_));
      summary_->eigen_solves += pt.iterations;
      pts.push_back(std::move(pt));
    }
    Eigen::MatrixXd mac(M_, M_);
    for (int a = 0; a < M_; ++a)
      for (int b = 0; b < M_; ++b) mac(a, b) = Mac(from.branch[a].eta, pts[b].eta);
    const std::vector<int> assign = MaximumAssignment(mac);
    bool identity = true, converged = true;
    double worst = 1.0;
    Roots out;
    out.t = t;
    for (int j = 0; j < M_; ++j) {
      identity = identity && assign[j] == j;
      worst = std::min(worst, mac(j, assign[j]));
      out.branch.push_back(pts[assign[j]]);
      out.branch[j].correlation = mac(j, assign[j]);
      converged = converged && out.branch[j].converged;
    }
    std::pair<int, int> dup = Duplicate(out);
    const bool ok = identity && worst >= options_.min_correlation && converged && dup.first < 0;
    if (!ok && depth < options_.max_refinements) {
      ++summary_->step_refinements;
      ++summary_->tracking_points;
      AEROMU_ASSIGN_OR_RETURN(const Roots mid, Advance(path, before, from, 0.5 * (from.t + t), depth + 1));
      return Advance(path, &from, mid, t, depth + 1);
    }
    if (dup.first >= 0) {
      AEROMU_RETURN_IF_ERROR(Reseed(u, lambda, from, guess, &out));
      dup = Duplicate(out);
      if (dup.first >= 0) {
        const PkPoint& r = out.branch[dup.first];
        return NumericalIssue("p-k: branches " + Str(dup.first + 1) + " and " + Str(dup.second + 1) +
                              " end on one root p = " + Str(r.p) + " at " + Str(u) + " m/s" +
                              (path == Path::kHomotopy ? " (dynamic pressure x " + Str(lambda) + ")" : "") +
                              " after " + Str(options_.max_refinements) +
                              " step halvings and a re-seed; a mode is lost");
      }
    }
    for (PkPoint& pt : out.branch) {
      pt.reassigned = !identity;
      if (!pt.converged) ++summary_->unconverged_points;
      if (pt.correlation < options_.min_correlation) ++summary_->low_correlation_points;
    }
    if (!identity) ++summary_->reassignments;
    return out;
  }

 private:
  // First pair of branches on one root, or {-1, -1}.
  std::pair<int, int> Duplicate(const Roots& r) const {
    for (int a = 0; a < M_; ++a)
      for (int b = a + 1; b < M_; ++b)
        if (SameRoot(r.branch[a], r.branch[b], scale_)) return {a, b};
    return {-1, -1};
  }

  // Of every pair of branches on one root, the branch that correlates less
  // with its own previous shape moves to the nearest eigenvalue no other
  // branch holds.
  Status Reseed(double u, double lambda, const Roots& from, const std::vector<cd>& guess, Roots* out) {
    for (std::pair<int, int> dup = Duplicate(*out); dup.first >= 0;) {
      const int j = Mac(from.branch[dup.first].eta, out->branch[dup.first].eta) <
                            Mac(from.branch[dup.second].eta, out->branch[dup.second].eta)
                        ? dup.first
                        : dup.second;
      Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eig;
      const double k = std::abs(guess[j].imag()) * system_.b_ref / u;
      AEROMU_RETURN_IF_ERROR(CheckTableRange(system_, u, k));
      AEROMU_RETURN_IF_ERROR(FirstOrderEigen(system_, lambda * system_.DynamicPressure(u), k, &eig));
      std::vector<cd> candidates;
      for (int r = 0; r < eig.eigenvalues().size(); ++r)
        if (eig.eigenvalues()(r).imag() >= -1e-9 * scale_) candidates.push_back(eig.eigenvalues()(r));
      std::sort(candidates.begin(), candidates.end(),
                [&](cd a, cd b) { return std::abs(a - guess[j]) < std::abs(b - guess[j]); });
      bool moved = false;
      for (const cd& c : candidates) {
        AEROMU_ASSIGN_OR_RETURN(PkPoint pt, SolveRoot(system_, u, lambda, c, options_));
        summary_->eigen_solves += pt.iterations;
        bool taken = false;
        for (int b = 0; b < M_; ++b) taken = taken || (b != j && SameRoot(pt, out->branch[b], scale_));
        if (taken || !pt.converged) continue;
        pt.correlation = Mac(from.branch[j].eta, pt.eta);
        out->branch[j] = std::move(pt);
        ++summary_->reseeds;
        moved = true;
        break;
      }
      if (!moved) return Status::Ok();  // the caller reports the pair
      dup = Duplicate(*out);
    }
    return Status::Ok();
  }

  const AeroelasticSystem& system_;
  const PkOptions& options_;
  PkSummary* summary_;
  double u_s_;
  int M_;
  double scale_;
};

// Illinois (modified regula falsi) on Re p(u) = 0 inside [a, b].
FlutterCrossing RefineCrossing(const AeroelasticSystem& system, const PkOptions& options,
                               const PkPoint& a, const PkPoint& b, int branch) {
  FlutterCrossing c;
  c.branch = branch;
  c.kind = a.p.real() < b.p.real() ? CrossingKind::kOnset : CrossingKind::kOffset;
  const double fa = a.p.real(), fb = b.p.real();
  PkPoint best = std::abs(fa) < std::abs(fb) ? a : b;
  c.speed_m_s = best.speed_m_s;
  if (options.refine_crossings) {
    auto re_p = [&](double u) -> StatusOr<double> {
      const double t = (u - a.speed_m_s) / (b.speed_m_s - a.speed_m_s);
      StatusOr<PkPoint> pt = SolveRoot(system, u, 1.0, a.p + t * (b.p - a.p), options);
      if (!pt.ok()) return pt.status();
      if (!pt->converged) return NotConverged("p-k point not converged");
      best = *pt;
      return pt->p.real();
    };
    IllinoisOptions io;
    io.relative_tolerance = options.crossing_tolerance;
    const StatusOr<RootBracket> root = IllinoisRoot(re_p, a.speed_m_s, fa, b.speed_m_s, fb, io);
    c.refined = root.ok() && root->converged;
    // The root by linear interpolation inside the final bracket, else the closest point.
    c.speed_m_s = c.refined ? root->Root() : best.speed_m_s;
  }
  c.frequency_hz = std::abs(best.p.imag()) / (2.0 * std::numbers::pi);
  c.k = best.k;
  c.divergence = std::abs(best.p.imag()) < 1e-6 * OmegaScale(system);
  if (c.divergence) c.frequency_hz = 0.0;
  return c;
}

}  // namespace

const FlutterCrossing* FirstFlutterOnset(const PkResult& r) {
  for (const FlutterCrossing& c : r.crossings)
    if (c.kind == CrossingKind::kOnset && !c.divergence) return &c;
  return nullptr;
}

const char* CrossingKindName(CrossingKind kind) {
  return kind == CrossingKind::kOnset ? "onset" : "offset";
}

double PkStartSpeed(const Eigen::VectorXd& Omega, double b_ref, double k_max) {
  const double omega = 1.5 * (Omega.size() ? Omega.maxCoeff() : 0.0);
  double u = omega * b_ref / kPkStartReducedFrequency;
  if (k_max > 0.0) u = std::max(u, omega * b_ref / k_max);
  return u > 0.0 ? u : 1.0;
}

Status PkOptions::Validate() const {
  if (!(tolerance > 0.0 && tolerance < 1e-2))
    return InvalidValue("pk.tolerance", tolerance, "must be in (0, 1e-2)");
  if (max_iterations < 1) return InvalidArgument("pk.max_iterations = " + Str(max_iterations) + ": must be >= 1");
  if (!(min_correlation >= 0.0 && min_correlation <= 1.0))
    return InvalidArgument("pk.min_correlation = " + Str(min_correlation) + ": must be in [0, 1]");
  if (max_refinements < 0 || max_refinements > 30)
    return InvalidArgument("pk.max_refinements = " + Str(max_refinements) + ": must be in [0, 30]");
  if (!(track_step > 1e-4 && track_step <= 0.5))
    return InvalidArgument("pk.track_step = " + Str(track_step) + ": must be in (1e-4, 0.5]");
  if (homotopy_steps < 1 || homotopy_steps > 1000)
    return InvalidArgument("pk.homotopy_steps = " + Str(homotopy_steps) + ": must be in [1, 1000]");
  return Status::Ok();
}

StatusOr<PkPoint> SolvePkPoint(const AeroelasticSystem& system, double u, cd p0, const PkOptions& options) {
  return SolveRoot(system, u, 1.0, p0, options);
}

StatusOr<PkResult> SolvePk(const AeroelasticSystem& system, const std::vector<double>& speeds,
                           const PkOptions& options) {
  AEROMU_RETURN_IF_ERROR(options.Validate());
  if (speeds.empty()) return InvalidArgument("speeds: at least one speed is required");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (!(std::isfinite(speeds[i]) && speeds[i] > 0.0))
      return InvalidArgument("speeds[" + Str(i) + "] = " + Str(speeds[i]) + ": must be a finite speed > 0 m/s");
    if (i > 0 && !(speeds[i] > speeds[i - 1]))
      return InvalidArgument("speeds[" + Str(i) + "] = " + Str(speeds[i]) + ": speeds must be strictly ascending");
  }
  const int M = system.num_modes();
  if (system.zeta.size() != 0 && system.zeta.size() != M) return InvalidArgument("p-k: zeta needs one value per mode");
  PkResult result;
  result.branches.resize(M);
  for (int j = 0; j < M; ++j) result.branches[j].branch = j + 1;
  if (M == 0) return result;
  const double u_s = PkStartSpeed(system.Omega, system.b_ref, system.k_max);
  result.start_speed_m_s = u_s;
  Tracker tracker(system, options, &result.summary, u_s);

  // In vacuo (lambda = 0) the roots are the damped structural poles with unit
  // modal vectors; the homotopy brings them to the full dynamic pressure at u_s.
  Roots prev, cur;
  for (int j = 0; j < M; ++j) {
    PkPoint pt;
    pt.speed_m_s = u_s;
    const double w = system.Omega(j), z = system.Zeta(j);
    pt.p = cd(-z * w, w * std::sqrt(std::max(0.0, 1.0 - z * z)));
    pt.eta = Eigen::VectorXcd::Unit(M, j);
    pt.converged = true;
    cur.branch.push_back(std::move(pt));
  }
  for (int s = 1; s <= options.homotopy_steps; ++s) {
    AEROMU_ASSIGN_OR_RETURN(Roots next, tracker.Advance(Path::kHomotopy, s > 1 ? &prev : nullptr, cur,
                                                        static_cast<double>(s) / options.homotopy_steps));
    ++result.summary.tracking_points;
    prev = std::move(cur);
    cur = std::move(next);
  }
  for (PkPoint& pt : cur.branch) pt.k = std::abs(pt.p.imag()) * system.b_ref / u_s;
  cur.t = u_s;

  // The speed grid u_s (1 + h)^i, outwards from u_s until it brackets the
  // requested range: up[i] at u_s (1 + h)^i, down[i] at u_s (1 + h)^-i.
  const double ratio = 1.0 + options.track_step;
  auto march = [&](bool upwards, double until, std::vector<Roots>* grid) -> Status {
    grid->push_back(cur);
    for (int i = 1;; ++i) {
      const double last = grid->back().t;
      if (upwards ? last >= until : last <= until) return Status::Ok();
      const double u = u_s * std::pow(ratio, upwards ? i : -i);
      AEROMU_ASSIGN_OR_RETURN(Roots next,
                              tracker.Advance(Path::kSpeed, i > 1 ? &(*grid)[i - 2] : nullptr, grid->back(), u));
      ++result.summary.tracking_points;
      grid->push_back(std::move(next));
    }
  };
  std::vector<Roots> up, down;
  AEROMU_RETURN_IF_ERROR(march(true, speeds.back(), &up));
  AEROMU_RETURN_IF_ERROR(march(false, speeds.front(), &down));

  // Each requested speed from the grid point next to it on the side of u_s.
  for (const double u : speeds) {
    const std::vector<Roots>& grid = u >= u_s ? up : down;
    std::size_t n = 0;
    while (n + 1 < grid.size() && (u >= u_s ? grid[n + 1].t <= u : grid[n + 1].t >= u)) ++n;
    Roots at;
    if (grid[n].t == u) {
      at = grid[n];
    } else {
      AEROMU_ASSIGN_OR_RETURN(at, tracker.Advance(Path::kSpeed, n > 0 ? &grid[n - 1] : nullptr, grid[n], u, 0,
                                                  n + 1 < grid.size() ? &grid[n + 1] : nullptr));
    }
    for (int j = 0; j < M; ++j) result.branches[j].points.push_back(std::move(at.branch[j]));
  }

  // Crossings on the grid and the requested points inside the requested range.
  for (int j = 0; j < M; ++j) {
    std::vector<const PkPoint*> seq;
    for (const PkPoint& pt : result.branches[j].points) seq.push_back(&pt);
    for (const std::vector<Roots>* grid : {&up, &down})
      for (const Roots& r : *grid) {
        const double u = r.branch[j].speed_m_s;
        if (u > speeds.front() && u < speeds.back() && !std::binary_search(speeds.begin(), speeds.end(), u))
          seq.push_back(&r.branch[j]);
      }
    std::sort(seq.begin(), seq.end(), [](const PkPoint* a, const PkPoint* b) { return a->speed_m_s < b->speed_m_s; });
    for (std::size_t i = 1; i < seq.size(); ++i) {
      const PkPoint& a = *seq[i - 1];
      const PkPoint& b = *seq[i];
      if ((a.p.real() < 0.0) != (b.p.real() < 0.0))
        result.crossings.push_back(RefineCrossing(system, options, a, b, j + 1));
    }
  }
  std::sort(result.crossings.begin(), result.crossings.end(),
            [](const FlutterCrossing& x, const FlutterCrossing& y) { return x.speed_m_s < y.speed_m_s; });
  return result;
}

}  // namespace aeromu::aeroelastic
