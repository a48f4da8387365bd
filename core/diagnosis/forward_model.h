// The diagnoser's forward model: the nominal wing model plus candidate effects,
// evaluated at the lines of a measured data set the way a Welch H1 estimate
// sees it. With Hann-windowed segments of length T = 1/df (df = line spacing),
// E[H1](f) = int H(nu) |W(f - nu)|^2 dnu / int |W|^2 for a flat input spectrum
// (Bendat & Piersol, Random Data, Sec. 11.1: the spectral window's bias), which
// matters at the lightly damped peaks; the main lobe |nu T| < 2 is integrated
// on an oversampled grid.
#pragma once

#include <complex>
#include <memory>
#include <optional>
#include <vector>

#include "core/aeroelastic/aeroelastic_system.h"
#include "core/aeroelastic/wing_model.h"
#include "core/aeroelastic/wing_system.h"
#include "core/diagnosis/candidate_effects.h"
#include "core/diagnosis/measured_data.h"

namespace aeromu::diagnosis {

/// A set of effects added to the nominal model; empty = `none`.
struct Hypothesis {
  std::vector<Effect> effects;
  std::string Name() const;  ///< "none", "actuator", "actuator+sensor_delay"
};

struct ForwardOptions {
  /// The diagnosis's aerodynamics, overriding the model's aero.theory (nullopt: the
  /// model's). Default: the doublet-lattice lifting surface, the best flow model the
  /// core has, so that a lifting line's or a strip theory's own error against the
  /// real flow (tip loss, lift slope, flap lift) is not taken for an effect; the
  /// written model carries it (ForwardModel::nominal). docs/diagnosis.md.
  std::optional<aero::Theory> theory = aero::Theory::kDlm;
  bool hann_window = true;             ///< Model the H1 estimate's Hann spectral window.
  int oversample = 2;                  ///< Grid points per line spacing inside the window.
  /// The fits' aerodynamic table: this many points up to the data's largest k
  /// (the models' own tables also reach the p-k start k; docs/diagnosis.md).
  int fit_k_points = 10;
  /// Also sample the lifting line's Eqs. (6)-(7) decomposition (for a correction on terms).
  bool sample_decomposition = false;
  /// Also build the nominal model on its own table (the model's k points, down to the
  /// p-k start): WHERE, the flutter points and the before/after figures need it; the
  /// candidate fits alone (a server's chunk) do not.
  bool nominal_table = true;
  /// Spreads the builds of the models' own tables (the nominal model's and those of the
  /// flutter points: ForwardModel::Build; a fit's rebuilds run on the fit's worker).
  /// It is called from inside DiagnosisOptions::parallel_for's bodies, so it must
  /// allow nesting. Empty: serial.
  aero::ParallelFor table_parallel_for;
};

/// A smooth-in-k correction of the nominal aerodynamics, a nuisance inside every
/// hypothesis (the role of the paper's gamma-uncertainty, Eq. (8)), with factors
///   f_r(k) = 1 + sum_j c(r, j) (k / k_ref)^j,
/// so that the nominal theory's own error against the real flow (lifting line vs a
/// lifting surface: lift slope, tip loss, lift deficiency) is not blamed on an effect.
/// On terms (lifting line), r = n: every circulation coefficient gamma_mn of
/// Eqs. (6)-(7) times f_n(k), a correction of the spanwise circulation's shape.
/// On modes, r = m: the generalised force on mode m, row m of A (and of a with
/// flap_loads) of Eq. (1), times f_m(k) (one common row: r = 0 for all). Without
/// flap_loads the flap's own loads are left to the flap-effectiveness candidate.
struct AeroCorrection {
  Eigen::MatrixXcd c;   ///< rows (1, M or N) x (degree + 1); empty = no correction.
  double k_ref = 1.0;
  bool on_terms = false;
  bool flap_loads = true;
  bool empty() const { return c.size() == 0; }
  /// The factor on row r at reduced frequency k.
  std::complex<double> Factor(int r, double k) const;
};

/// The aerodynamics of one system sampled at every frequency a Predict evaluates
/// (per speed, per grid point): they depend on the table and the blockage only,
/// so fits that change damping, servo, latency or frequencies reuse them.
struct AeroSamples {
  std::vector<std::vector<aero::GeneralizedForces>> at;
  /// The same points' Eqs. (6)-(7) decomposition (lifting line; empty otherwise).
  std::vector<std::vector<aero::CirculationDecomposition>> decomposition;
};

class ForwardModel {
 public:
  static StatusOr<ForwardModel> Create(const aeroelastic::WingModel& nominal, const DataSet& data,
                                       const ForwardOptions& options = {});

  const aeroelastic::WingModel& nominal() const { return nominal_; }
  /// The nominal model on its own table; only with ForwardOptions::nominal_table.
  const aeroelastic::WingSystem& nominal_system() const { return *base_; }
  bool has_nominal_system() const { return base_ != nullptr; }
  const aeroelastic::AeroelasticSystem& fit_nominal_system() const { return *fit_base_; }
  const DataSet& data() const { return *data_; }

  /// The nominal model with the hypothesis's effects (values per effect in SpecFor order).
  StatusOr<aeroelastic::WingModel> ModelWith(const Hypothesis& h, const std::vector<std::vector<double>>& values) const;
  /// Its aeroelastic system for the fits (FitBuild): the nominal one modified in
  /// place where no effect changes the modes or the aerodynamic table, a build otherwise.
  StatusOr<aeroelastic::AeroelasticSystem> SystemWith(const Hypothesis& h,
                                                      const std::vector<std::vector<double>>& values) const;
  /// The full build of `model` with the options of this data set; `min_speed_m_s` below the
  /// data's lowest speed extends its table to that speed (a flutter sweep that starts lower).
  StatusOr<aeroelastic::WingSystem> Build(const aeroelastic::WingModel& model, double min_speed_m_s = 0.0) const;
  /// The fits' build: the same model on a table that covers only the data's k range.
  /// `lattice_fixed`: the fit keeps the lattice (no plate height in it), so the
  /// DLM's per-DOF solve is cached across its steps (dlm::DlmOptions::dof_basis).
  StatusOr<aeroelastic::AeroelasticSystem> FitBuild(const aeroelastic::WingModel& model,
                                                    bool lattice_fixed = true) const;

  /// Predicted measurement at every data point of the speeds with use_speed[i]
  /// (others left as they are); `omega_factors` (empty = 1) scale the in-vacuum
  /// frequencies (the GVT-tolerance nuisance of the fits). window = false: the
  /// model's FRF at the lines themselves, as `aeromu frf` gives it.
  Status Predict(const aeroelastic::AeroelasticSystem& system, const Eigen::VectorXd& omega_factors,
                 const std::vector<bool>& use_speed, std::vector<std::complex<double>>* out,
                 bool window = true, const AeroSamples* samples = nullptr,
                 const AeroCorrection* correction = nullptr, Eigen::MatrixXcd* d_nuisance = nullptr) const;
  /// With `d_nuisance` (sampled aerodynamics only): also the derivatives of every
  /// prediction (rows: data points of the used speeds) with respect to the fits'
  /// nuisance, columns [frequency factor of mode 0..M-1, then Re c(r, j), Im c(r, j)
  /// of the correction, r-major], from the factorised Q: d eta = Q^{-1} (d rhs - dQ eta).
  /// k_ref of the fits' aerodynamic correction: the data's largest reduced frequency.
  double correction_k_ref() const { return fit_k_max_; }
  /// The aerodynamics of `system` at the windowed grid of the speeds with use_speed[i].
  StatusOr<AeroSamples> Sample(const aeroelastic::AeroelasticSystem& system, const std::vector<bool>& use_speed) const;
  /// Samples of the fits' nominal system at every speed.
  const AeroSamples& fit_nominal_samples() const { return *fit_samples_; }
  /// N of the nominal lifting line's circulation series (0: no decomposition).
  int circulation_terms() const;
  /// The hypothesis keeps the nominal aerodynamics (no rebuild, no blockage).
  bool KeepsAerodynamics(const Hypothesis& h) const;

 private:
  struct SpeedGrid {
    std::vector<double> fine_hz;   ///< Where the model is evaluated.
    std::vector<int> first;        ///< Per line: index of its first window point in fine_hz.
    std::vector<double> weights;   ///< Window weights (sum 1), the same for every line.
  };
  aeroelastic::WingModel nominal_;
  const DataSet* data_ = nullptr;
  ForwardOptions options_;
  aeroelastic::WingSystemOptions build_options_;
  std::shared_ptr<const aeroelastic::WingSystem> base_;
  std::shared_ptr<const aeroelastic::AeroelasticSystem> fit_base_;
  double fit_k_max_ = 0.0;
  std::shared_ptr<const AeroSamples> fit_samples_;
  std::vector<SpeedGrid> grids_;
  std::vector<std::vector<int>> points_of_speed_;
};

}  // namespace aeromu::diagnosis
