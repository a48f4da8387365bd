// WHERE by mu_val per uncertainty-block group: the norm alpha of Eq. (13) that
// one group of aerodynamic uncertainty parameters alone needs to reproduce the
// measured FRFs -- the gamma_mn (Eq. (8)) of one vibration mode, or of the flap
// (mode M+1); on aerodynamics without circulation coefficients (the lattice,
// strips) that mode's whole load column -- against every group together.
// The group that needs the smallest alpha is the part of the aerodynamic model
// that can absorb the gap; a gap that no group absorbs at a modest alpha is not
// one the paper's uncertainty covers (structure, servo, sensors).
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "core/aeroelastic/aeroelastic_system.h"
#include "core/common/status.h"
#include "core/diagnosis/measured_data.h"
#include "core/robust/mu_validation.h"
#include "core/robust/uncertainty_model.h"

namespace aeromu::diagnosis {

struct UncertaintyGroup {
  std::string group;        ///< "mode 1", ..., "flap", or "all" (every group together).
  std::string uncertainty;  ///< The same selection in `--uncertain` syntax, e.g. "2:1-3".
  robust::UncertaintyModel model;
};

struct MuValGroup {
  std::string group, uncertainty;  ///< As in UncertaintyGroup.
  /// Eq. (13) on the localisation points: the norm at which the found
  /// perturbations of this group reproduce every point (infinite if some point
  /// has none), and the norm below which some point is certainly not reproduced.
  double alpha_required = std::numeric_limits<double>::infinity();
  double alpha_required_lower_bound = 0.0;
  double critical_speed_m_s = 0.0, critical_frequency_hz = 0.0;  ///< The point that sets alpha_required.
  int critical_sensor_row = -1;
  std::string error;  ///< Why the test failed (then alpha_required is infinite).
};

struct MuLocalisation {
  std::vector<MuValGroup> groups;  ///< Modes in order, the flap, then "all".
  int points = 0;                  ///< Measured points each group was tested on.
};

/// The groups of a system with `num_terms` circulation terms: each vibration
/// mode and the flap, with their first min(3, num_terms) terms (the paper's
/// choice of terms), and "all" of them; one modal-participation parameter per
/// group when the system has no circulation decomposition.
std::vector<UncertaintyGroup> UncertaintyGroups(const aeroelastic::AeroelasticSystem& system, int num_terms);

/// The points of the test: per speed, sensor and band of `where.cells`
/// (BandEdges), the `per_cell` lines of largest normalised residual |g - w| / sigma against the model as the H1
/// estimate sees it (w, `windowed`), which are the points that set alpha. The
/// data are moved by the estimator's bias the model predicts, g * m / w (m the
/// model's FRF at the line, `exact`), so that Eq. (13), which compares with m,
/// does not read the window's bias as an aerodynamic error.
std::vector<robust::MeasuredFrf> LocalisationPoints(const DataSet& data,
                                                    const std::vector<std::complex<double>>& exact,
                                                    const std::vector<std::complex<double>>& windowed, int per_cell);

/// Eq. (13) for one group on the points, with `options` (the paper's test, or
/// a noise block per point). On failure the group's alpha_required stays
/// infinite and `error` says why.
MuValGroup TestGroup(const aeroelastic::AeroelasticSystem& system, const UncertaintyGroup& group,
                     const std::vector<robust::MeasuredFrf>& points, const robust::MuValOptions& options = {});

/// The noise block of each point's coherence for the localisation: 95 % over
/// all `candidate_points` of the data together (the points were picked among
/// them as the worst, so the union bound must count them all); the paper's
/// test when averages <= 0 (no coherence).
robust::MuValOptions LocalisationOptions(int averages, int candidate_points);

}  // namespace aeromu::diagnosis
