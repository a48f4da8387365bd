#include "core/diagnosis/forward_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/aeroelastic/frequency_response.h"
#include "core/aero/aero_table.h"
#include "core/aero/lifting_line_operator_cache.h"
#include "core/aero/strip_theory.h"
#include "core/aeroelastic/tunnel_blockage.h"
#include "core/common/pivoted_lu.h"

namespace aeromu::diagnosis {

std::string Hypothesis::Name() const {
  if (effects.empty()) return "none";
  std::string s;
  for (Effect e : effects) {
    if (!s.empty()) s += "+";
    s += EffectName(e);
  }
  return s;
}

std::complex<double> AeroCorrection::Factor(int row, double k) const {
  if (empty()) return 1.0;
  const int r = c.rows() == 1 ? 0 : row;
  if (r >= c.rows()) return 1.0;  // e.g. the end plate's extra circulation term
  std::complex<double> f = 1.0;
  double p = 1.0;
  for (Eigen::Index j = 0; j < c.cols(); ++j, p *= k / k_ref) f += c(r, j) * p;
  return f;
}

namespace {

// |W(x)|^2 of the Hann window, x = nu T: W ~ sinc(x) / (1 - x^2).
double HannPower(double x) {
  if (std::abs(x) < 1e-12) return 1.0;
  if (std::abs(std::abs(x) - 1.0) < 1e-12) return 0.25;
  const double px = std::numbers::pi * x;
  const double w = std::sin(px) / px / (1.0 - x * x);
  return w * w;
}

bool Uniform(const std::vector<double>& f, double* df) {
  if (f.size() < 3) return false;
  *df = (f.back() - f.front()) / static_cast<double>(f.size() - 1);
  for (std::size_t i = 1; i < f.size(); ++i)
    if (std::abs(f[i] - f[i - 1] - *df) > 1e-3 * *df) return false;
  return *df > 0.0;
}

bool NeedsRebuild(const Hypothesis& h, const aeroelastic::WingModel& nominal) {
  for (Effect e : h.effects) {
    if (SpecFor(e, nominal).rebuilds) return true;
    if (e == Effect::kWallBlockage && nominal.aero.blockage != 0.0) return true;
  }
  return false;
}

}  // namespace

StatusOr<ForwardModel> ForwardModel::Create(const aeroelastic::WingModel& nominal, const DataSet& data,
                                            const ForwardOptions& options) {
  ForwardModel fm;
  fm.nominal_ = nominal;
  if (options.theory) fm.nominal_.aero.theory = *options.theory;  // what every build here uses
  fm.data_ = &data;
  fm.options_ = options;
  double f_max = 0.0;
  for (const auto& f : data.frequency_hz) f_max = std::max(f_max, f.back());
  fm.build_options_.theory = options.theory;
  fm.build_options_.min_speed_m_s = data.speeds_m_s.front();
  fm.build_options_.max_omega = 2.0 * std::numbers::pi * f_max * 1.1;
  fm.build_options_.parallel_for = options.table_parallel_for;
  if (options.nominal_table) {
    AEROMU_ASSIGN_OR_RETURN(aeroelastic::WingSystem ws, fm.Build(fm.nominal_));
    fm.base_ = std::make_shared<const aeroelastic::WingSystem>(std::move(ws));
  }
  // The data's largest k, with room for the window and a blockage down to -0.05 (b_ref:
  // every table's, aero_table.cc).
  const double b_ref = aero::ReferenceSemichord(fm.nominal_.aero, fm.nominal_.structure);
  fm.fit_k_max_ = 1.15 * fm.build_options_.max_omega * b_ref / data.speeds_m_s.front();
  AEROMU_ASSIGN_OR_RETURN(aeroelastic::AeroelasticSystem fs, fm.FitBuild(fm.nominal_));
  fm.fit_base_ = std::make_shared<const aeroelastic::AeroelasticSystem>(std::move(fs));
  const int os = std::max(1, options.oversample);
  for (const auto& f : data.frequency_hz) {
    SpeedGrid g;
    double df = 0.0;
    if (options.hann_window && Uniform(f, &df)) {
      const int half = 2 * os;  // main lobe |x| < 2
      for (int m = -half; m <= half; ++m) g.weights.push_back(HannPower(static_cast<double>(m) / os));
      double sum = 0.0;
      for (double w : g.weights) sum += w;
      for (double& w : g.weights) w /= sum;
      const int n = static_cast<int>(f.size());
      for (int j = 0; j < os * (n - 1) + 2 * half + 1; ++j)
        g.fine_hz.push_back(std::max(f.front() + (j - half) * df / os, 0.25 * df));
      for (int l = 0; l < n; ++l) g.first.push_back(os * l);
    } else {
      g.fine_hz = f;
      g.weights = {1.0};
      for (int l = 0; l < static_cast<int>(f.size()); ++l) g.first.push_back(l);
    }
    fm.grids_.push_back(std::move(g));
  }
  fm.points_of_speed_.assign(data.speeds_m_s.size(), {});
  for (std::size_t i = 0; i < data.points.size(); ++i)
    fm.points_of_speed_[data.points[i].speed].push_back(static_cast<int>(i));
  AEROMU_ASSIGN_OR_RETURN(AeroSamples samples, fm.Sample(*fm.fit_base_, std::vector<bool>(data.speeds_m_s.size(), true)));
  fm.fit_samples_ = std::make_shared<const AeroSamples>(std::move(samples));
  return fm;
}

StatusOr<aeroelastic::WingSystem> ForwardModel::Build(const aeroelastic::WingModel& model,
                                                       double min_speed_m_s) const {
  aeroelastic::WingSystemOptions o = build_options_;
  if (min_speed_m_s > 0.0 && min_speed_m_s < o.min_speed_m_s) o.min_speed_m_s = min_speed_m_s;
  return aeroelastic::BuildWingSystem(model, "", nullptr, o);
}

StatusOr<aeroelastic::AeroelasticSystem> ForwardModel::FitBuild(const aeroelastic::WingModel& model,
                                                                 bool lattice_fixed) const {
  if (model.actuator) AEROMU_RETURN_IF_ERROR(model.actuator->Validate());
  AEROMU_ASSIGN_OR_RETURN(const structure::ModalModel modal, aeroelastic::BuildModalModel(model));
  aero::AeroSettings st = model.aero;
  if (options_.theory) st.theory = *options_.theory;
  st.k_points = std::max(4, options_.fit_k_points);
  st.k_max = fit_k_max_;
  // A fit that re-solves the modes on one lattice pays the per-DOF solve once; one
  // that moves the plate would pay it at every new height (dlm_forces.h).
  st.dlm_dof_basis = lattice_fixed;
  // The fits change the modes (or the end plate) but not the planform: the lifting line's
  // mode-independent part is shared across rebuilds (and threads; bounded, thread-safe).
  static aero::LiftingLineOperatorCache operators;
  AEROMU_ASSIGN_OR_RETURN(aero::AeroTable t,
                          aero::AeroTable::Build(model.structure, modal, st, fit_k_max_, {}, &operators));
  auto table = std::make_shared<const aero::AeroTable>(std::move(t));
  // As BuildWingSystem assembles it (wing_system.cc).
  aeroelastic::AeroelasticSystem s;
  s.Omega = modal.omega;
  s.zeta = modal.zeta;
  s.actuator = model.actuator;
  s.sensor_delay_s = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.structure.sensors.size()));
  for (std::size_t j = 0; j < model.structure.sensors.size(); ++j)
    s.sensor_delay_s(static_cast<Eigen::Index>(j)) = model.structure.sensors[j].delay_s;
  s.sensor_delay_spread_s = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.structure.sensors.size()));
  for (std::size_t j = 0; j < model.structure.sensors.size(); ++j)
    s.sensor_delay_spread_s(static_cast<Eigen::Index>(j)) = model.structure.sensors[j].delay_spread_s;
  s.f = modal.f;
  s.C = modal.C;
  s.sensor_names = modal.sensor_names;
  s.density = st.density;
  s.b_ref = table->b_ref();
  s.k_max = table->k_max();
  s.aero = [table](double k) { return table->Evaluate(k); };
  if (table->theory() == aero::Theory::kLiftingLine)
    s.decomposition = [table](double k) { return table->EvaluateDecomposition(k); };
  AEROMU_RETURN_IF_ERROR(aeroelastic::ApplyBlockage(st.blockage, &s));
  return s;
}

StatusOr<aeroelastic::WingModel> ForwardModel::ModelWith(const Hypothesis& h,
                                                         const std::vector<std::vector<double>>& values) const {
  if (values.size() != h.effects.size()) return InvalidArgument("hypothesis " + h.Name() + ": value sets do not match");
  aeroelastic::WingModel m = nominal_;
  for (std::size_t i = 0; i < h.effects.size(); ++i) AEROMU_RETURN_IF_ERROR(ApplyEffect(h.effects[i], values[i], &m));
  return m;
}

StatusOr<aeroelastic::AeroelasticSystem> ForwardModel::SystemWith(
    const Hypothesis& h, const std::vector<std::vector<double>>& values) const {
  if (NeedsRebuild(h, nominal_)) {
    AEROMU_ASSIGN_OR_RETURN(const aeroelastic::WingModel m, ModelWith(h, values));
    const bool plate = std::find(h.effects.begin(), h.effects.end(), Effect::kEndPlates) != h.effects.end();
    return FitBuild(m, !plate);
  }
  aeroelastic::AeroelasticSystem s = *fit_base_;
  for (std::size_t i = 0; i < h.effects.size(); ++i) {
    const std::vector<double>& v = values[i];
    switch (h.effects[i]) {
      case Effect::kActuator: {
        aeroelastic::FlapActuator a;
        a.natural_frequency_hz = v[0];
        a.damping_ratio = v[1];
        a.delay_s = v[2];
        s.actuator = a;
        break;
      }
      case Effect::kSensorDelay:
        s.sensor_delay_s = Eigen::VectorXd::Constant(s.C.rows(), v[0]);
        s.sensor_delay_spread_s = Eigen::VectorXd::Constant(s.C.rows(), v[1]);
        break;
      case Effect::kStructuralDamping:
        s.zeta = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()))
                     .head(s.num_modes());
        break;
      case Effect::kWallBlockage:
        AEROMU_RETURN_IF_ERROR(aeroelastic::ApplyBlockage(v[0], &s));
        break;
      default:
        return InvalidArgument(std::string("effect ") + EffectName(h.effects[i]) + " needs a rebuild");
    }
  }
  return s;
}

int ForwardModel::circulation_terms() const {
  if (!fit_base_->decomposition) return 0;
  auto d = fit_base_->decomposition(0.5 * fit_k_max_);
  return d.ok() ? d->num_terms() : 0;
}

bool ForwardModel::KeepsAerodynamics(const Hypothesis& h) const {
  if (NeedsRebuild(h, nominal_)) return false;
  return std::none_of(h.effects.begin(), h.effects.end(), [](Effect e) { return e == Effect::kWallBlockage; });
}

StatusOr<AeroSamples> ForwardModel::Sample(const aeroelastic::AeroelasticSystem& s,
                                           const std::vector<bool>& use_speed) const {
  AeroSamples a;
  a.at.resize(grids_.size());
  if (s.decomposition && options_.sample_decomposition) a.decomposition.resize(grids_.size());
  for (std::size_t i = 0; i < grids_.size(); ++i) {
    if (!use_speed[i]) continue;
    const double u = data_->speeds_m_s[i];
    for (double f : grids_[i].fine_hz) {
      const double k = 2.0 * std::numbers::pi * f * s.b_ref / u;
      AEROMU_ASSIGN_OR_RETURN(aero::GeneralizedForces g, s.aero(k));
      a.at[i].push_back(std::move(g));
      if (s.decomposition && options_.sample_decomposition) {
        AEROMU_ASSIGN_OR_RETURN(aero::CirculationDecomposition c, s.decomposition(k));
        a.decomposition[i].push_back(std::move(c));
      }
    }
  }
  return a;
}

Status ForwardModel::Predict(const aeroelastic::AeroelasticSystem& system, const Eigen::VectorXd& omega_factors,
                             const std::vector<bool>& use_speed, std::vector<std::complex<double>>* out,
                             bool window, const AeroSamples* samples, const AeroCorrection* correction,
                             Eigen::MatrixXcd* d_nuisance) const {
  const DataSet& d = *data_;
  out->resize(d.points.size());
  aeroelastic::AeroelasticSystem s = system;
  const bool scaled = omega_factors.size() == s.Omega.size();
  if (scaled) s.Omega = s.Omega.cwiseProduct(omega_factors);
  const bool corrected = correction && !correction->empty();
  const int Mn = s.num_modes();
  const int n_corr = corrected ? static_cast<int>(2 * correction->c.size()) : 0;
  if (d_nuisance) {
    if (!samples || !window) return FailedPrecondition("nuisance derivatives need the sampled aerodynamics of the fits");
    d_nuisance->setZero(static_cast<Eigen::Index>(d.points.size()), Mn + n_corr);
  }
  std::vector<int> row_index(d.sensor_names.size(), -1);
  for (std::size_t r = 0; r < d.sensor_rows.size(); ++r) row_index[d.sensor_rows[r]] = static_cast<int>(r);
  for (int i = 0; i < d.num_speeds(); ++i) {
    if (!use_speed[i]) continue;
    SpeedGrid raw;
    if (!window) {
      raw.fine_hz = d.frequency_hz[i];
      raw.weights = {1.0};
      for (int l = 0; l < static_cast<int>(raw.fine_hz.size()); ++l) raw.first.push_back(l);
    }
    const SpeedGrid& g = window ? grids_[i] : raw;
    aeroelastic::FrfResult frf;
    if (samples && window && samples->at[i].size() == g.fine_hz.size()) {
      // Eqs. (3)-(4) with the sampled A, a (as ComputeFrf does).
      const double u = d.speeds_m_s[i], q = s.DynamicPressure(u);
      const int M = s.num_modes();
      Eigen::MatrixXd C(d.sensor_rows.size(), M);
      for (std::size_t r = 0; r < d.sensor_rows.size(); ++r) C.row(r) = s.C.row(d.sensor_rows[r]);
      const Eigen::VectorXd zeta = s.ZetaVector();
      frf.g.resize(C.rows(), static_cast<Eigen::Index>(g.fine_hz.size()));
      // Per fine point the same arithmetic; the operands live outside the loop (no allocations).
      const Eigen::MatrixXcd Cc = C.cast<std::complex<double>>();
      const Eigen::VectorXcd fc = s.f.cast<std::complex<double>>();
      Eigen::MatrixXcd Q(M, M);
      PivotedLu lu(M);  // PartialPivLU without its rcond norm (pivoted_lu.h)
      Eigen::VectorXcd rhs(M), eta(M), y(C.rows()), out_factor(C.rows());
      Eigen::MatrixXcd Qi(M, M), deta(M, Mn + n_corr);  // every column set at every point
      // Per fine point, d y / d nuisance (sensors x columns), if asked for.
      std::vector<Eigen::MatrixXcd> dy;
      if (d_nuisance) dy.resize(g.fine_hz.size());
      for (std::size_t j = 0; j < g.fine_hz.size(); ++j) {
        const double w = 2.0 * std::numbers::pi * g.fine_hz[j];
        const aero::GeneralizedForces& a = samples->at[i][j];
        rhs = -w * w * fc;
        if (corrected && correction->on_terms) {
          if (samples->decomposition.size() <= static_cast<std::size_t>(i) || samples->decomposition[i].size() <= j)
            return FailedPrecondition("an aerodynamic correction on circulation terms needs the lifting line");
          const aero::CirculationDecomposition& dc = samples->decomposition[i][j];
          Eigen::MatrixXcd V = dc.V;
          for (Eigen::Index n = 0; n < V.cols(); ++n) V.col(n) *= correction->Factor(static_cast<int>(n), dc.k);
          Q = -q * (dc.A0 + V * dc.gamma.topRows(M).transpose());
          rhs += q * (correction->flap_loads ? Eigen::VectorXcd(dc.a0 + V * dc.gamma.row(M).transpose()) : a.a);
        } else if (corrected) {
          for (int m = 0; m < M; ++m) {
            const std::complex<double> c = correction->Factor(m, a.k);
            Q.row(m) = (-q * c) * a.A.row(m);
            rhs(m) += q * (correction->flap_loads ? c : 1.0) * a.a(m);
          }
        } else {
          Q = -q * a.A;
          rhs += q * a.a;
        }
        for (int m = 0; m < M; ++m)
          Q(m, m) += -w * w + s.Omega(m) * s.Omega(m) + std::complex<double>(0.0, 2.0 * zeta(m) * s.Omega(m) * w);
        lu.Compute(Q);
        lu.Solve(rhs, &eta);
        const std::complex<double> in = s.InputFactor(w);
        y.noalias() = Cc * eta;
        for (Eigen::Index r = 0; r < C.rows(); ++r) {
          out_factor(r) = s.OutputFactor(d.sensor_rows[r], w) * in;
          frf.g(r, static_cast<Eigen::Index>(j)) = out_factor(r) * y(r);
        }
        if (d_nuisance) {
          // Columns of d eta: frequency factors, then the correction's (Re, Im) pairs.
          lu.Inverse(&Qi);
          for (int m = 0; m < M; ++m) {
            const double phi = scaled ? omega_factors(m) : 1.0;
            const std::complex<double> dQ(2.0 * s.Omega(m) * s.Omega(m) / phi, 2.0 * zeta(m) * s.Omega(m) * w / phi);
            deta.col(m) = -Qi.col(m) * (dQ * eta(m));
          }
          if (corrected) {
            const aero::GeneralizedForces& a = samples->at[i][j];
            const bool fl = correction->flap_loads;
            const int cols = static_cast<int>(correction->c.cols());
            int col = M;
            for (int r = 0; r < static_cast<int>(correction->c.rows()); ++r) {
              Eigen::VectorXcd base;  // d eta for a unit real change of c(r, 0)
              if (correction->on_terms) {
                const aero::CirculationDecomposition& dc = samples->decomposition[i][j];
                const std::complex<double> s_r =
                    (dc.gamma.col(r).head(M).transpose() * eta)(0) + (fl ? dc.gamma(M, r) : std::complex<double>(0.0));
                base = Qi * dc.V.col(r) * (q * s_r);
              } else if (correction->c.rows() == 1) {
                const Eigen::VectorXcd flap = fl ? a.a : Eigen::VectorXcd(Eigen::VectorXcd::Zero(M));
                base = Qi * (q * (flap + a.A * eta));
              } else {
                base = Qi.col(r) * (q * ((fl ? a.a(r) : 0.0) + (a.A.row(r) * eta)(0)));
              }
              const double kk = correction->on_terms ? samples->decomposition[i][j].k : a.k;
              double p = 1.0;
              for (int jj = 0; jj < cols; ++jj, p *= kk / correction->k_ref) {
                deta.col(col++) = base * p;
                deta.col(col++) = base * std::complex<double>(0.0, p);
              }
            }
          }
          dy[j] = (out_factor.asDiagonal() * Cc) * deta;
        }
      }
      if (d_nuisance)
        for (int p : points_of_speed_[i]) {
          const DataPoint& dp = d.points[p];
          const int r = row_index[dp.sensor_row];
          const int j0 = g.first[dp.line];
          for (std::size_t m = 0; m < g.weights.size(); ++m)
            d_nuisance->row(p) += g.weights[m] * dy[j0 + static_cast<int>(m)].row(r);
        }
    } else {
      if (corrected || d_nuisance)
        return FailedPrecondition("the aerodynamic correction and its derivatives need the sampled aerodynamics of the fits");
      AEROMU_ASSIGN_OR_RETURN(frf, aeroelastic::ComputeFrf(s, d.speeds_m_s[i], g.fine_hz, d.sensor_rows));
    }
    for (int p : points_of_speed_[i]) {
      const DataPoint& dp = d.points[p];
      const int r = row_index[dp.sensor_row];
      std::complex<double> v = 0.0;
      const int j0 = g.first[dp.line];
      for (std::size_t m = 0; m < g.weights.size(); ++m) v += g.weights[m] * frf.g(r, j0 + static_cast<int>(m));
      (*out)[p] = v;
    }
  }
  return Status::Ok();
}

}  // namespace aeromu::diagnosis
