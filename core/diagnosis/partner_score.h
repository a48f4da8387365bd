// The score (Lagrange-multiplier) test of a second effect at a single's optimum:
// how much the training chi^2 would fall if `partner` were added to the fitted
// `base`, predicted from one Gauss-Newton step of the pair from the single's values
// with the partner at its null (Rao's score test; Buse 1982, "The likelihood ratio,
// Wald, and Lagrange multiplier tests"). The single's own effect and every nuisance
// may re-adjust (the step is projected off their columns); the partner's step is
// bounded by its physical range. It costs one residual per parameter, not a fit,
// so that the diagnosis can ask it of every candidate and pair the single with the one
// the residual asks for: a second effect the first one masks in the singles'
// ranking (docs/diagnosis.md, "Pairs"). The step is then tried on the model itself,
// since a linearisation over a physical range can promise what the model cannot give.
#pragma once

#include "core/diagnosis/candidate_fit.h"

namespace aeromu::diagnosis {

struct PartnerScore {
  Effect partner;
  /// Decrease of chi^2 (training points + the nuisance priors) below the single's own,
  /// >= 0, at the pair's Gauss-Newton step tried on the model itself (the best of full,
  /// half and a quarter length), less that of the same step without the partner.
  double chi2_decrease = 0.0;
  /// The step's decrease as the linearisation predicts it (the textbook score statistic / 2).
  double linear_prediction = 0.0;
  /// The step's point when chi2_decrease > 0 (a start for the pair's fit): physical
  /// values of the single's effect and the partner's, frequency factors, correction.
  std::vector<std::vector<double>> values;
  Eigen::VectorXd omega_factors;
  AeroCorrection aero_correction;
};

/// `base` must be a single's fit (one effect) on `fm`, `partner` another effect.
/// The partner's columns are secants over a typical step (its spec's start, or a
/// tenth of its range, central where the null is inside the range): most effects
/// vanish at their null (a plate of zero height, a clamp) with a zero tangent there.
StatusOr<PartnerScore> ScorePartner(const ForwardModel& fm, const FitResult& base, Effect partner,
                                    const FitOptions& options = {});

}  // namespace aeromu::diagnosis
