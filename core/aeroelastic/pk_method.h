// The p-k method (Hassig 1971; the paper's "p-k method", Ref. 8): for each
// airspeed u and branch j, find p with det[I p^2 + 2 zeta Omega p + Omega^2 - q A(k)] = 0
// where the aerodynamics are evaluated at the real reduced frequency
// k = |Im p| b / u, iterating until p and k agree.
//
// The branches do not depend on the speeds a caller asks for. They start at
// the system's own start speed u_s (PkStartSpeed) from the in-vacuum poles, by
// a homotopy in the dynamic pressure q -> lambda q(u_s), lambda: 0 -> 1, and
// are then followed in u on an internal geometric grid u_s (1 + h)^i, h =
// PkOptions::track_step, outwards to the requested range. Every step is checked
// (one-to-one eigenvector assignment, correlation, convergence, two branches on
// one root) and halved while it is ambiguous; two branches left on one root are
// re-seeded from the free eigenvalues or the sweep fails. Each requested speed
// is solved from the grid point next to it on the side of u_s, so a requested
// point has the same branch and root whatever the other requested speeds are.
// Crossings of Re p = 0 are searched on the grid and the requested points
// inside the requested range and refined by root finding in u.
#pragma once

#include <complex>
#include <stop_token>
#include <vector>

#include "core/aeroelastic/aeroelastic_system.h"

namespace aeromu::aeroelastic {

/// Reduced frequency of 1.5 x the top in-vacuum mode at the start speed u_s;
/// tables built by BuildWingSystem always reach it.
inline constexpr double kPkStartReducedFrequency = 8.0;

/// The start speed u_s [m/s] of every branch: where 1.5 x the top in-vacuum
/// frequency has reduced frequency kPkStartReducedFrequency, raised if the
/// aerodynamics stop below that (k_max > 0). Depends on the system only.
double PkStartSpeed(const Eigen::VectorXd& Omega, double b_ref, double k_max = 0.0);

struct PkOptions {
  double tolerance = 1e-10;        ///< Converged when |dp| <= tolerance (|p| + omega_1).
  int max_iterations = 200;        ///< p-k iterations per point.
  double min_correlation = 0.9;    ///< Eigenvector MAC below this halves the step.
  int max_refinements = 8;         ///< Halvings allowed per step.
  bool refine_crossings = true;    ///< Root-find every Re p = 0 crossing in u.
  double crossing_tolerance = 1e-9;  ///< Relative tolerance on the crossing speed.
  double track_step = 0.04;        ///< Relative step h of the internal speed grid.
  int homotopy_steps = 4;          ///< Initial steps of lambda from 0 to 1 at u_s.
  /// Polled before every step: a stop request ends the sweep with kCancelled
  /// (the server's job cancellation).
  std::stop_token stop;
  Status Validate() const;
};

/// One p-k eigenvalue on one branch.
struct PkPoint {
  double speed_m_s = 0.0;
  std::complex<double> p;   ///< [1/s] real part, [rad/s] imaginary part.
  double k = 0.0;           ///< Converged reduced frequency |Im p| b / u.
  Eigen::VectorXcd eta;     ///< Modal eigenvector, unit 2-norm.
  bool converged = false;   ///< p-k iteration met the tolerance.
  int iterations = 0;
  double correlation = 1.0; ///< MAC with the same branch at the point it was solved from.
  bool reassigned = false;  ///< The assignment re-ordered roots at this point.
  bool requested = true;    ///< A caller's speed (every reported point is one).
};

struct PkBranch {
  int branch = 0;  ///< 1-based, in order of in-vacuum frequency.
  std::vector<PkPoint> points;  ///< At the requested speeds, ascending.
};

enum class CrossingKind { kOnset, kOffset };
const char* CrossingKindName(CrossingKind kind);  // "onset" | "offset"

/// Re p = 0 on a branch: a flutter onset (becomes unstable) or offset (re-stabilises).
struct FlutterCrossing {
  double speed_m_s = 0.0;
  double frequency_hz = 0.0;  ///< Im p / 2 pi at the crossing.
  double k = 0.0;             ///< Reduced frequency at the crossing.
  int branch = 0;
  CrossingKind kind = CrossingKind::kOnset;
  bool divergence = false;    ///< Zero-frequency crossing (static divergence).
  bool refined = false;       ///< Root finding converged to crossing_tolerance.
};

/// What the sweep did, over every point it solved (internal ones included).
struct PkSummary {
  int eigen_solves = 0;
  int step_refinements = 0;    ///< Halved steps.
  int unconverged_points = 0;  ///< Points accepted without meeting the tolerance.
  int reassignments = 0;       ///< Steps whose assignment re-ordered the roots.
  int low_correlation_points = 0;
  int tracking_points = 0;     ///< Internal points: homotopy, grid, sub-steps.
  int reseeds = 0;             ///< Branches moved off a root another branch holds.
};

struct PkResult {
  std::vector<PkBranch> branches;
  std::vector<FlutterCrossing> crossings;  ///< In the requested range, ascending in speed.
  PkSummary summary;
  double start_speed_m_s = 0.0;  ///< u_s, where the branches left the in-vacuum poles.
};

/// The flutter point: the lowest-speed onset that is not a static divergence, or
/// nullptr when the range has none.
const FlutterCrossing* FirstFlutterOnset(const PkResult& result);

/// Tracks all M branches and reports them at `speeds_m_s` (ascending, > 0).
/// kNumericalIssue if two branches end on one root that no re-seed separates.
StatusOr<PkResult> SolvePk(const AeroelasticSystem& system,
                           const std::vector<double>& speeds_m_s,
                           const PkOptions& options = {});

/// Converges one p-k root at speed u from the guess p0 (exposed for tests).
StatusOr<PkPoint> SolvePkPoint(const AeroelasticSystem& system,
                               double u,
                               std::complex<double> p0,
                               const PkOptions& options = {});

}  // namespace aeromu::aeroelastic
