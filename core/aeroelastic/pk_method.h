// The p-k method (Hassig 1971; the paper's "p-k method", Ref. 8): for each
// airspeed u and branch j, find p with det[I p^2 + 2 zeta Omega p + Omega^2 - q A(k)] = 0
// where the aerodynamics are evaluated at the real reduced frequency
// k = |Im p| b / u, iterating until p and k agree. Branches are tracked across
// speeds by eigenvector correlation solved as a one-to-one assignment, with the
// speed step halved where the correlation drops; every crossing of Re p = 0 is
// refined by root finding in u.
#pragma once

#include <complex>
#include <stop_token>
#include <vector>

#include "core/aeroelastic/aeroelastic_system.h"

namespace aeromu::aeroelastic {

struct PkOptions {
  double tolerance = 1e-10;        ///< Converged when |dp| <= tolerance (|p| + omega_1).
  int max_iterations = 200;        ///< p-k iterations per point.
  double min_correlation = 0.9;    ///< Eigenvector MAC below this halves the speed step.
  int max_refinements = 8;         ///< Halvings allowed per requested speed step.
  bool refine_crossings = true;    ///< Root-find every Re p = 0 crossing in u.
  double crossing_tolerance = 1e-9;  ///< Relative tolerance on the crossing speed.
  /// Polled before every requested speed: a stop request ends the sweep with
  /// kCancelled (the server's job cancellation).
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
  double correlation = 1.0; ///< MAC with the same branch at the previous speed.
  bool reassigned = false;  ///< The assignment re-ordered roots at this speed.
  bool requested = true;    ///< A user speed (false: inserted by step refinement).
};

struct PkBranch {
  int branch = 0;  ///< 1-based, in order of in-vacuum frequency.
  std::vector<PkPoint> points;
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

struct PkSummary {
  int eigen_solves = 0;
  int step_refinements = 0;
  int unconverged_points = 0;
  int reassignments = 0;
  int low_correlation_points = 0;
};

struct PkResult {
  std::vector<PkBranch> branches;
  std::vector<FlutterCrossing> crossings;  ///< Ascending in speed.
  PkSummary summary;
};

/// Tracks all M branches over `speeds_m_s` (ascending, > 0).
StatusOr<PkResult> SolvePk(const AeroelasticSystem& system,
                           const std::vector<double>& speeds_m_s,
                           const PkOptions& options = {});

/// Converges one p-k root at speed u from the guess p0 (exposed for tests).
StatusOr<PkPoint> SolvePkPoint(const AeroelasticSystem& system,
                               double u,
                               std::complex<double> p0,
                               const PkOptions& options = {});

}  // namespace aeromu::aeroelastic
