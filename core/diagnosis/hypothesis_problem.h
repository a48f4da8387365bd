// The least-squares problem of one hypothesis (candidate_fit.h): its fit
// variables, residuals, bounds and finite-difference Jacobian. Shared by the fit
// (FitHypothesis) and the partner score test (partner_score.h); not a public API.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <list>
#include <vector>

#include <ceres/ceres.h>

#include "core/diagnosis/candidate_fit.h"

namespace aeromu::diagnosis::internal {

// The fit variables x: per effect parameter its value or ln(value), then the
// M frequency factors, then Re and Im of the aerodynamic correction's c (row-major).
struct Layout {
  std::vector<EffectSpec> specs;
  int n_effect = 0, n_modes = 0;
  int store_modes = 0;  ///< Of n_modes, the mounted stores' own.
  int correction_rows = 0, correction_cols = 0;
  int n_correction() const { return 2 * correction_rows * correction_cols; }
  int first_correction() const { return n_effect + n_modes; }
  int size() const { return n_effect + n_modes + n_correction(); }
};

class HypothesisProblem {
 public:
  HypothesisProblem(const ForwardModel& fm, const Hypothesis& h, const FitOptions& o)
      : fm_(fm), h_(h), o_(o), sigma_(EffectiveSigma(fm.data(), o.model_error_relative)) {
    for (Effect e : h.effects) {
      layout_.specs.push_back(SpecFor(e, fm.nominal()));
      layout_.n_effect += static_cast<int>(layout_.specs.back().params.size());
    }
    // A mounted store brings its own mode (structure::WingStructure::KeptModes).
    layout_.store_modes = static_cast<int>(std::count(h.effects.begin(), h.effects.end(), Effect::kMountedStore));
    layout_.n_modes = fm.fit_nominal_system().num_modes() + layout_.store_modes;
    if (o.aero_correction != AeroCorrectionForm::kNone) {
      const int terms = o.aero_correction == AeroCorrectionForm::kPerTerm ? fm.circulation_terms() : 0;
      on_terms_ = terms > 0;
      layout_.correction_rows = o.aero_correction == AeroCorrectionForm::kCommon ? 1
                                : on_terms_                                   ? terms
                                                                              : layout_.n_modes;
      layout_.correction_cols = std::max(0, o.aero_correction_degree) + 1;
      rows_per_mode_ = !on_terms_ && o.aero_correction != AeroCorrectionForm::kCommon;
    }
    const DataSet& d = fm.data();
    train_.resize(d.num_speeds());
    hold_.resize(d.num_speeds());
    for (int i = 0; i < d.num_speeds(); ++i) {
      train_[i] = !d.held_out[i];
      hold_[i] = d.held_out[i];
    }
    for (std::size_t p = 0; p < d.points.size(); ++p)
      (d.held_out[d.points[p].speed] ? hold_points_ : train_points_).push_back(static_cast<int>(p));
  }

  const Layout& layout() const { return layout_; }
  int num_residuals() const {
    return 2 * static_cast<int>(train_points_.size()) + layout_.n_modes + layout_.n_correction();
  }
  int evaluations() const { return evaluations_; }

  // The fit variables of physical effect values (per effect, SpecFor order; missing
  // ones at the spec's start), frequency factors and correction (missing: 1 and 0).
  std::vector<double> Point(const std::vector<std::vector<double>>& values, const Eigen::VectorXd& omega_factors,
                            const AeroCorrection& correction) const {
    std::vector<double> x;
    for (std::size_t e = 0; e < layout_.specs.size(); ++e)
      for (std::size_t k = 0; k < layout_.specs[e].params.size(); ++k) {
        const ParamSpec& p = layout_.specs[e].params[k];
        const double v = (e < values.size() && k < values[e].size()) ? values[e][k] : p.start;
        x.push_back(p.log ? std::log(v) : v);
      }
    // A hypothesis with a mounted store has one mode more than its start may have: at the
    // store's null (the stiffest mount) its mode is the highest, so the start's factors and
    // per-mode rows carry over to the wing's modes and the store's mode starts at 1 and 0.
    const bool warm_factors = WarmFactors(omega_factors);
    for (int j = 0; j < layout_.n_modes; ++j) x.push_back(warm_factors && j < omega_factors.size() ? omega_factors(j) : 1.0);
    const bool warm = WarmCorrection(correction);
    const std::size_t c0 = x.size();
    for (int r = 0; r < layout_.correction_rows; ++r)
      for (int j = 0; j < layout_.correction_cols; ++j) {
        const bool has = warm && r < correction.c.rows();
        x.push_back(has ? correction.c(r, j).real() : 0.0);
        x.push_back(has ? correction.c(r, j).imag() : 0.0);
      }
    // A zero-mean correction is c = x less its rows' mean (Correction), so x is c plus
    // any constant per coefficient: the one nearest 0 that keeps every row inside the
    // bound, where c alone would be clamped and no longer be the fit's (a row of c can
    // reach twice the bound).
    if (ZeroMean() && warm) {
      const int w = 2 * layout_.correction_cols, R = layout_.correction_rows;
      const double b = o_.aero_correction_bound;
      for (int q = 0; q < w; ++q) {
        double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
        for (int r = 0; r < R; ++r) {
          const double v = x[c0 + static_cast<std::size_t>(r * w + q)];
          lo = std::max(lo, -b - v);
          hi = std::min(hi, b - v);
        }
        const double t = lo <= hi ? std::clamp(0.0, lo, hi) : 0.5 * (lo + hi);
        for (int r = 0; r < R; ++r) x[c0 + static_cast<std::size_t>(r * w + q)] += t;
      }
    }
    return x;
  }
  /// `omega_factors` can start this hypothesis's: one per mode, or the stores' fewer.
  bool WarmFactors(const Eigen::VectorXd& omega_factors) const {
    return omega_factors.size() > 0 && omega_factors.size() <= layout_.n_modes &&
           omega_factors.size() >= layout_.n_modes - layout_.store_modes;
  }
  /// `correction` can start this hypothesis's: the same form, at most the store's rows fewer.
  bool WarmCorrection(const AeroCorrection& correction) const {
    return correction.c.cols() == layout_.correction_cols && correction.c.rows() <= layout_.correction_rows &&
           correction.c.rows() >= layout_.correction_rows - (rows_per_mode_ ? layout_.store_modes : 0);
  }

  std::vector<std::vector<double>> Values(const double* x) const {
    std::vector<std::vector<double>> v;
    int k = 0;
    for (const EffectSpec& s : layout_.specs) {
      v.emplace_back();
      for (const ParamSpec& p : s.params) {
        v.back().push_back(p.log ? std::exp(x[k]) : x[k]);
        ++k;
      }
    }
    return v;
  }
  Eigen::VectorXd Factors(const double* x) const {
    return Eigen::Map<const Eigen::VectorXd>(x + layout_.n_effect, layout_.n_modes);
  }
  AeroCorrection Correction(const double* x) const {
    AeroCorrection c;
    if (layout_.n_correction() == 0) return c;
    c.k_ref = fm_.correction_k_ref();
    c.on_terms = on_terms_;
    c.flap_loads = o_.aero_correction_flap_loads;
    c.c.resize(layout_.correction_rows, layout_.correction_cols);
    const double* p = x + layout_.first_correction();
    for (int r = 0; r < layout_.correction_rows; ++r)
      for (int j = 0; j < layout_.correction_cols; ++j, p += 2) c.c(r, j) = {p[0], p[1]};
    if (ZeroMean()) c.c.rowwise() -= c.c.colwise().mean();
    return c;
  }
  bool ZeroMean() const { return o_.aero_correction_zero_mean && layout_.correction_rows > 1; }

  // The system for the effect part of x, rebuilt only for effect values not among the
  // last few: a finite-difference Jacobian visits x and x + h_k for every effect
  // parameter, and the solver comes back to x (on c010 of the development suite an
  // end-plate fit rebuilt 90 times for 51 distinct heights with one system kept).
  StatusOr<const aeroelastic::AeroelasticSystem*> System(const double* x) const {
    std::vector<double> key(x, x + layout_.n_effect);
    for (auto it = built_.begin(); it != built_.end(); ++it)
      if (it->key == key) {
        built_.splice(built_.begin(), built_, it);
        return &built_.front().system;
      }
    Built b;
    AEROMU_ASSIGN_OR_RETURN(b.system, fm_.SystemWith(h_, Values(x)));
    if (!fm_.KeepsAerodynamics(h_)) {
      AEROMU_ASSIGN_OR_RETURN(b.samples, fm_.Sample(b.system, std::vector<bool>(fm_.data().num_speeds(), true)));
    }
    b.key = std::move(key);
    built_.push_front(std::move(b));
    if (built_.size() > static_cast<std::size_t>(layout_.n_effect) + 2) built_.pop_back();
    return &built_.front().system;
  }
  // The samples of the system System() returned last.
  const AeroSamples* Samples() const {
    return fm_.KeepsAerodynamics(h_) ? &fm_.fit_nominal_samples() : &built_.front().samples;
  }

  // Residuals: sqrt(2) Re/Im(g_d - g_m)/sigma_eff per training point, so that
  // 1/2 sum r^2 = chi^2; then (factor - 1)/sigma_p per mode, then each correction
  // coefficient / its prior sigma.
  // With `jacobian` (row-major, num_residuals x layout.size()): also the nuisance
  // columns, analytically (ForwardModel::Predict's d_nuisance); effect columns untouched.
  bool Residuals(const double* x, double* r, double* jacobian = nullptr) const {
    ++evaluations_;
    auto sys = System(x);
    if (!sys.ok()) return false;
    const AeroCorrection corr = Correction(x);
    Eigen::MatrixXcd dn;
    if (!fm_.Predict(**sys, Factors(x), train_, &pred_, true, Samples(), &corr, jacobian ? &dn : nullptr).ok())
      return false;
    if (jacobian) {
      const int n = layout_.size(), n0 = layout_.n_effect, nn = layout_.n_modes + layout_.n_correction();
      if (ZeroMean()) {
        // Through c = x - mean over rows: each column less the mean of its rows' columns.
        const int R = layout_.correction_rows, w = 2 * layout_.correction_cols, c0 = layout_.n_modes;
        const Eigen::MatrixXcd raw = dn.middleCols(c0, R * w);
        for (int q = 0; q < w; ++q) {
          Eigen::VectorXcd mean = Eigen::VectorXcd::Zero(dn.rows());
          for (int r = 0; r < R; ++r) mean += raw.col(r * w + q);
          mean /= static_cast<double>(R);
          for (int r = 0; r < R; ++r) dn.col(c0 + r * w + q) = raw.col(r * w + q) - mean;
        }
      }
      int row = 0;
      for (int p : train_points_) {
        const double s = -std::sqrt(2.0) / sigma_[p];
        for (int c = 0; c < nn; ++c) {
          jacobian[row * n + n0 + c] = s * dn(p, c).real();
          jacobian[(row + 1) * n + n0 + c] = s * dn(p, c).imag();
        }
        row += 2;
      }
      for (int j = 0; j < nn; ++j) {
        for (int c = 0; c < nn; ++c) jacobian[(row + j) * n + n0 + c] = 0.0;
        jacobian[(row + j) * n + n0 + j] =
            1.0 / (j < layout_.n_modes ? o_.omega_prior_sigma : o_.aero_correction_prior_sigma);
      }
    }
    const DataSet& d = fm_.data();
    int k = 0;
    for (int p : train_points_) {
      const std::complex<double> e = (d.points[p].g - pred_[p]) * (std::sqrt(2.0) / sigma_[p]);
      r[k++] = e.real();
      r[k++] = e.imag();
    }
    for (int j = 0; j < layout_.n_modes; ++j) r[k++] = (x[layout_.n_effect + j] - 1.0) / o_.omega_prior_sigma;
    for (int j = 0; j < layout_.n_correction(); ++j)
      r[k++] = x[layout_.first_correction() + j] / o_.aero_correction_prior_sigma;
    for (int i = 0; i < k; ++i)
      if (!std::isfinite(r[i])) return false;
    return true;
  }

  double Cost(const double* x) const {
    std::vector<double> r(num_residuals());
    if (!Residuals(x, r.data())) return std::numeric_limits<double>::infinity();
    double c = 0.0;
    for (double v : r) c += 0.5 * v * v;
    return c;
  }

  // chi^2 of every point at x (prediction at all speeds).
  Status Score(const double* x, FitResult* out) const {
    AEROMU_ASSIGN_OR_RETURN(const aeroelastic::AeroelasticSystem* sys, System(x));
    std::vector<bool> all(fm_.data().num_speeds(), true);
    out->aero_correction = Correction(x);
    AEROMU_RETURN_IF_ERROR(fm_.Predict(*sys, Factors(x), all, &out->prediction, true, Samples(), &out->aero_correction));
    const DataSet& d = fm_.data();
    out->chi2_train = out->chi2_holdout = 0.0;
    for (int p : train_points_) out->chi2_train += std::norm(d.points[p].g - out->prediction[p]) / (sigma_[p] * sigma_[p]);
    for (int p : hold_points_) out->chi2_holdout += std::norm(d.points[p].g - out->prediction[p]) / (sigma_[p] * sigma_[p]);
    out->prior_cost = 0.0;
    for (int j = 0; j < layout_.n_modes; ++j)
      out->prior_cost += 0.5 * std::pow((x[layout_.n_effect + j] - 1.0) / o_.omega_prior_sigma, 2);
    for (int j = 0; j < layout_.n_correction(); ++j)
      out->prior_cost += 0.5 * std::pow(x[layout_.first_correction() + j] / o_.aero_correction_prior_sigma, 2);
    out->n_train = static_cast<int>(train_points_.size());
    out->n_holdout = static_cast<int>(hold_points_.size());
    return Status::Ok();
  }

  void Bounds(std::vector<double>* lo, std::vector<double>* hi) const {
    for (const EffectSpec& s : layout_.specs)
      for (const ParamSpec& p : s.params) {
        lo->push_back(p.log ? std::log(p.lo) : p.lo);
        hi->push_back(p.log ? std::log(p.hi) : p.hi);
      }
    for (int j = 0; j < layout_.n_modes; ++j) {
      lo->push_back(1.0 - o_.omega_bound);
      hi->push_back(1.0 + o_.omega_bound);
    }
    for (int j = 0; j < layout_.n_correction(); ++j) {
      lo->push_back(-o_.aero_correction_bound);
      hi->push_back(o_.aero_correction_bound);
    }
  }

 private:
  const ForwardModel& fm_;
  Hypothesis h_;
  FitOptions o_;
  std::vector<double> sigma_;
  Layout layout_;
  std::vector<bool> train_, hold_;
  std::vector<int> train_points_, hold_points_;
  mutable std::vector<std::complex<double>> pred_;
  struct Built {
    std::vector<double> key;  // the effect part of x
    aeroelastic::AeroelasticSystem system;
    AeroSamples samples;  // when the effect changes the aerodynamics
  };
  mutable std::list<Built> built_;  // most recent first
  mutable int evaluations_ = 0;
  bool on_terms_ = false;
  bool rows_per_mode_ = false;  // the correction's rows are the modes (kPerMode)
};

// The Jacobian: forward differences inside the bounds for the effect columns,
// the nuisance columns (frequency factors, correction) analytically.
class FdCost : public ceres::CostFunction {
 public:
  FdCost(const HypothesisProblem& p, std::vector<double> lo, std::vector<double> hi)
      : p_(p), lo_(std::move(lo)), hi_(std::move(hi)) {
    set_num_residuals(p.num_residuals());
    mutable_parameter_block_sizes()->push_back(p.layout().size());
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int n = p_.layout().size(), m = num_residuals();
    std::vector<double> x(parameters[0], parameters[0] + n);
    const bool want = jacobians && jacobians[0];
    // Ceres's bounded trust region evaluates each step's point three times: its line
    // search's first trial (with the gradient, for the cubic interpolation), the candidate's
    // cost, and, the step accepted, residuals and Jacobian again. The last point's are
    // kept, so the repeats cost nothing (the same bits: the model is deterministic).
    if (x == last_x_ && (!want || last_has_jacobian_)) {
      std::copy(last_r_.begin(), last_r_.end(), residuals);
      if (want) std::copy(last_J_.begin(), last_J_.end(), jacobians[0]);
      return true;
    }
    // The nuisance columns analytically, with the residuals; the effect columns by
    // forward differences (a rebuild each for effects that change modes or tables).
    if (!p_.Residuals(x.data(), residuals, want ? jacobians[0] : nullptr)) return false;
    if (want && !EffectColumns(x, residuals, 0, p_.layout().n_effect, jacobians[0])) return false;
    last_x_ = std::move(x);
    last_r_.assign(residuals, residuals + m);
    last_has_jacobian_ = want;
    if (want) last_J_.assign(jacobians[0], jacobians[0] + static_cast<std::size_t>(m) * n);
    return true;
  }
  // Columns [first, first + count) of the row-major Jacobian at x by forward
  // differences inside the bounds, r0 being the residuals at x.
  bool EffectColumns(const std::vector<double>& x, const double* r0, int first, int count, double* jacobian) const {
    const int n = p_.layout().size(), m = num_residuals();
    std::vector<double> r(m);
    for (int k = first; k < first + count; ++k) {
      double h = 1e-4 * std::max(1.0, std::abs(x[k]));
      if (x[k] + h > hi_[k]) h = -h;
      std::vector<double> xp = x;
      xp[k] += h;
      if (!p_.Residuals(xp.data(), r.data())) return false;
      for (int i = 0; i < m; ++i) jacobian[i * n + k] = (r[i] - r0[i]) / h;
    }
    return true;
  }

 private:
  const HypothesisProblem& p_;
  std::vector<double> lo_, hi_;
  mutable std::vector<double> last_x_, last_r_, last_J_;  // the last point evaluated
  mutable bool last_has_jacobian_ = false;
};

inline std::vector<double> Clamp(std::vector<double> x, const std::vector<double>& lo, const std::vector<double>& hi) {
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  return x;
}

}  // namespace aeromu::diagnosis::internal
