// Fitting one hypothesis (a set of candidate effects) to the training speeds by
// nonlinear least squares (Ceres Solver, Levenberg-Marquardt, bounds = the
// physical ranges of SpecFor). Every hypothesis, `none` included, also fits one
// in-vacuum frequency factor per mode with a Gaussian prior of the GVT
// tolerance, so that a nominal stiffness or mass within tolerance is not blamed
// on an effect, and a smooth-in-k aerodynamic correction (forward_model.h), so
// that the nominal theory's own aerodynamic error is not either. The cost is chi^2 = sum |g_data - g_model|^2 / sigma_eff^2
// over the training points plus the prior, sigma_eff^2 = sigma^2 + (eps |g|)^2
// with eps the nominal model's own relative error floor.
#pragma once

#include <complex>
#include <utility>
#include <vector>

#include "core/diagnosis/forward_model.h"

namespace aeromu::diagnosis {

/// Rows of the aerodynamic correction (forward_model.h, AeroCorrection).
/// kPerTerm needs the lifting line's decomposition and falls back to kPerMode without it.
enum class AeroCorrectionForm { kNone, kCommon, kPerMode, kPerTerm };

struct FitOptions {
  double model_error_relative = 0.03;  ///< eps of sigma_eff.
  /// The smooth-in-k aerodynamic correction fitted inside every hypothesis, `none`
  /// included: its form, polynomial degree in k / k_ref, bound on |Re c|, |Im c|
  /// and the std. dev. of its Gaussian prior.
  AeroCorrectionForm aero_correction = AeroCorrectionForm::kPerMode;
  int aero_correction_degree = 1;
  double aero_correction_bound = 0.3;
  double aero_correction_prior_sigma = 0.1;
  bool aero_correction_flap_loads = true;  ///< Also on the flap's loads a (AeroCorrection).
  /// Per-mode/per-term rows: remove the rows' mean from every coefficient, so the
  /// correction cannot scale all loads alike. A common factor on every generalised
  /// force is a dynamic-pressure change, which is the wall-blockage candidate's
  /// (tunnel_blockage.h), not the nominal theory's error of the loads' distribution.
  bool aero_correction_zero_mean = true;
  double omega_prior_sigma = 0.005;    ///< Std. dev. of the per-mode frequency factor.
  double omega_bound = 0.015;          ///< |factor - 1| <= this (a GVT-identified frequency).
  int max_iterations = 20;
  int max_iterations_rebuild = 10;  ///< For effects that rebuild the modes or the table.
  /// Points per spring of the root-flexibility start's grid (log-spaced over the
  /// spec's scan range, both springs: root_scan_points^2 rebuilds).
  int root_scan_points = 10;
  /// Points of the mounted store's start scan over its mount frequency (log-spaced up
  /// to the spec's scan_hi), each with a light and a heavy store at 1/6, 1/2 and 5/6 of the chord.
  int store_scan_points = 12;
  /// Starting values per effect (physical, SpecFor order); empty = the spec's starts
  /// and a coarse scan of the first parameter.
  std::vector<std::vector<double>> start;
  /// With `start` given, still scan this effect of the hypothesis (its index) from the
  /// best start, as a fit without a start scans every effect: a pair's partner that the
  /// best single's residual hides from its own single fit (-1 = no scan with a start).
  int scan_effect = -1;
  /// Starting frequency factors and aerodynamic correction (e.g. the `none` fit's),
  /// so that a hypothesis that contains `none` starts no worse; empty = 1 and 0.
  Eigen::VectorXd start_omega_factors;
  AeroCorrection start_correction;
  /// Further starts, each tried beside the above (effect values per effect in SpecFor
  /// order, frequency factors, correction): e.g. a pair's score-test step
  /// (partner_score.h), a point a local fit from the singles' values need not reach.
  struct Start {
    std::vector<std::vector<double>> values;
    Eigen::VectorXd omega_factors;
    AeroCorrection correction;
  };
  std::vector<Start> extra_starts;
  /// Effects that move the modes, started from a warm nuisance, also start from the
  /// nominal one with their own scan (FitHypothesis); off for a refit from a point
  /// already known to be better than the fit's.
  bool cold_start = true;
};

struct FitResult {
  Hypothesis hypothesis;
  std::vector<std::vector<double>> values;  ///< Physical values per effect.
  std::vector<std::vector<std::pair<double, double>>> intervals;  ///< 95 % per value.
  Eigen::VectorXd omega_factors;
  AeroCorrection aero_correction;
  double chi2_train = 0.0;    ///< sum over training points, sigma_eff.
  double chi2_holdout = 0.0;  ///< sum over held-out points, sigma_eff.
  double prior_cost = 0.0;    ///< 1/2 sum ((factor - 1)/sigma_p)^2 + the correction's prior.
  int n_train = 0, n_holdout = 0;  ///< Complex points.
  int n_params = 0;                ///< Effect parameters (the nuisance not counted).
  int evaluations = 0;
  bool converged = false;
  std::vector<std::complex<double>> prediction;  ///< At every data point.
};

/// sigma_eff of every data point.
std::vector<double> EffectiveSigma(const DataSet& data, double model_error_relative);

StatusOr<FitResult> FitHypothesis(const ForwardModel& model, const Hypothesis& h, const FitOptions& options = {});

/// The objective a fit minimises, chi^2 over the training points plus the priors' cost.
inline double Objective(const FitResult& f) { return f.chi2_train + f.prior_cost; }

/// The objective of `h` at a point (physical values per effect, frequency factors,
/// correction; clamped to the bounds), without a fit: whether a point found by another
/// hypothesis's fit is a better start. Infinite where the model fails there.
double ObjectiveAt(const ForwardModel& model, const Hypothesis& h, const FitOptions& options,
                   const std::vector<std::vector<double>>& values, const Eigen::VectorXd& omega_factors,
                   const AeroCorrection& correction);

}  // namespace aeromu::diagnosis
