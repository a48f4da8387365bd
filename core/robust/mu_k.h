// The mu-k method (D. Borglund, "The mu-k method for robust flutter solutions",
// J. Aircraft 41(5), 2004), in the form used here: at a fixed reduced frequency
// k the flutter matrix of Eq. (3) with omega = k u / b is a quadratic matrix
// polynomial in the airspeed,
//   F(u) = Omega^2 + u (2 i zeta Omega k / b) + u^2 (-(k/b)^2 I - (rho/2) A(k)),
// so the speeds where it is singular are the eigenvalues of a quadratic
// eigenvalue problem, and along each k the robust flutter speed is the smallest u
// with mu_RS(k u / b, u) = 1 -- a one-dimensional search seeded by those roots,
// with no sweep over airspeed. The robust flutter speed is the minimum over k.
// (Borglund's paper treats u as a real LFT parameter; this 1-D root search on the
// same mu condition is an equivalent way to the same number, and a cross-check
// of the (omega, u) search of robust_stability.h.)
#pragma once

#include <optional>
#include <vector>

#include "core/robust/robust_stability.h"

namespace aeromu::robust {

struct MuKOptions {
  MuRsOptions murs;              ///< realisation and mu options (upper bound used)
  std::vector<double> k_grid;    ///< Reduced frequencies scanned (empty: 48 log-spaced in [0.02, 2]).
  double speed_tolerance_m_s = 1e-4;
  int k_refinements = 30;        ///< Golden-section steps on k around the best grid point.
  double max_speed_m_s = 0.0;    ///< Only roots below this count (0: none).
};

struct MuKPoint {
  double k = 0.0;
  std::optional<double> nominal_speed_m_s;  ///< Smallest real root of F(u) (flutter at this k).
  std::optional<double> robust_speed_m_s;   ///< Smallest u with mu = 1 along this k.
};

struct MuKResult {
  std::optional<double> robust_speed_m_s;
  std::optional<double> robust_frequency_hz;
  std::optional<double> k;
  std::vector<MuKPoint> scan;
  int mu_evaluations = 0;
};

/// Real-axis closeness of a root: a root u_j of F counts as a seed if
/// |Im u_j| <= 0.5 |u_j|.
StatusOr<std::vector<std::complex<double>>> FlutterSpeedRoots(const aeroelastic::AeroelasticSystem& system,
                                                              double k);

StatusOr<MuKResult> SolveMuK(const aeroelastic::AeroelasticSystem& system,
                             const UncertaintyModel& uncertainty,
                             const MuKOptions& options = {});

}  // namespace aeromu::robust
