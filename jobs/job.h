// The job contract: what a client asks for (JobRequest) and what it gets back
// (JobResult, a JSON document in the CLI's --json format). One typed vocabulary
// for the CLI, the client library, the wire (idl/wire maps it to the IDL field
// by field), the job kinds and the server, so a result does not depend on where
// its job ran. Theories, uncertainty structures and LFT realisations are the
// numerical core's own enums: a new value there plus its IDL literal is all a
// new one needs here. docs/jobs.md says how to add a field or a job kind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "core/aero/aero_settings.h"
#include "core/common/status.h"
#include "core/io/measured_frf.h"
#include "core/robust/lft.h"
#include "core/robust/measurement_noise.h"
#include "core/robust/uncertainty_model.h"
#include "core/robust/weight_estimation.h"

namespace aeromu::jobs {

/// The computations; the order is the IDL's JobKind (idl/aeromu.idl).
enum class JobKind { kModes, kFrf, kFlutter, kMuval, kMurs, kRobust, kMu, kDiagnose };
inline constexpr JobKind kLastJobKind = JobKind::kDiagnose;

/// "modes", "frf", ...: the CLI subcommands, also used in logs and messages.
const char* JobKindName(JobKind kind);

/// One row of a measured FRF file: y/delta in m/rad at (speed, frequency, sensor).
using MeasuredPoint = io::MeasuredFrfRow;

/// A run of uncertain circulation coefficients gamma_mn of Eq. (8) on one mode:
/// Fourier terms first_term..last_term, each with the weight w_mn = `weight`.
struct CoefficientRange {
  static constexpr int kFlap = 0;      ///< `mode` of the flap (the paper's mode M+1).
  static constexpr int kLastTerm = 0;  ///< `last_term`: through the model's last term N.
  int mode = 1;                        ///< 1-based vibration mode, or kFlap.
  int first_term = 1;                  ///< 1-based Fourier term.
  int last_term = kLastTerm;           ///< 1-based, inclusive, or kLastTerm.
  double weight = 1.0;                 ///< w_mn in (0, 1].
  friend bool operator==(const CoefficientRange&, const CoefficientRange&) = default;
};

/// Which gamma_mn are uncertain.
enum class CoefficientSet {
  kPaper,   ///< The paper's choice: the first three terms of the first three modes and of the flap, w = 1.
  kAll,     ///< Every coefficient of every mode and of the flap, w = 1.
  kListed,  ///< The ranges of UncertaintySpec::coefficients.
};

/// The gamma-uncertainty of Eq. (8) and how mu sees it (muval, murs, robust).
struct UncertaintySpec {
  CoefficientSet set = CoefficientSet::kPaper;
  std::vector<CoefficientRange> coefficients;  ///< Used when set == kListed.
  /// Unset: the theory's default, per-coefficient on the lifting line, the
  /// method-independent modal participation for the other theories.
  std::optional<robust::UncertaintyStructure> structure;
  double alpha = 1.0;  ///< Norm alpha of Eq. (8), > 0 (with alpha_table: its largest value, for display).
  robust::LftRealisation realisation = robust::LftRealisation::kMinimal;
  /// alpha(k) as (k, alpha) nodes, k = omega b / u ascending >= 0, alpha > 0,
  /// linear in between and constant beyond the ends; empty = the constant alpha.
  std::vector<std::pair<double, double>> alpha_table;
  /// A validated uncertainty's model (io::ModelContentHash): the job refuses
  /// another model. "" = any model.
  std::string validated_model_hash;
  friend bool operator==(const UncertaintySpec&, const UncertaintySpec&) = default;
};

/// muval: the measurement-noise block and what the validated uncertainty is
/// made of (core/robust/validated_uncertainty.h, docs/robust.md).
struct ValidationSpec {
  robust::NoiseModel noise = robust::NoiseModel::kNone;  ///< kNone: the paper's test of Eq. (13).
  int averages = 0;          ///< N of the H1 estimates (the coherence model), 1..kMaxAverages.
  double confidence = 0.95;  ///< C in (0, 1), for all points together (Bonferroni).
  /// Keep the points with band_min_hz <= f <= band_max_hz; band_max_hz = 0: no band.
  double band_min_hz = 0.0;
  double band_max_hz = 0.0;
  int alpha_intervals = 8;   ///< k intervals of the alpha(k) envelope, 0..kMaxAlphaIntervals (0: constant alpha).
  bool estimate_weights = false;  ///< w_mn from the data (needs the coherence model), then validated.
  robust::WeightGrouping weight_grouping = robust::WeightGrouping::kCoefficient;
  /// The points the simultaneous confidence is shared over: the whole job's
  /// selected points, set by SplitJob on every chunk. 0 = this request's own.
  std::uint64_t points_total = 0;
  friend bool operator==(const ValidationSpec&, const ValidationSpec&) = default;
};

/// "none" | "coherence": the CLI's --noise words and the results' names.
const char* NoiseModelName(robust::NoiseModel model);
StatusOr<robust::NoiseModel> ParseNoiseModel(std::string_view name);
/// "coefficient" | "mode": the CLI's --weight-groups words and the results' names.
const char* WeightGroupingName(robust::WeightGrouping grouping);
StatusOr<robust::WeightGrouping> ParseWeightGrouping(std::string_view name);

/// The values of `v` alone (ranges, the band, weights only with the coherence
/// model); messages name the field and the value.
Status CheckValidation(const ValidationSpec& v);
/// The alpha_table of `u`: at most kMaxAlphaNodes finite nodes, k >= 0 ascending, alpha > 0.
Status CheckAlphaTable(const UncertaintySpec& u);

/// The CLI's --uncertain text into `spec->set` and `spec->coefficients`:
/// "paper", "all", or a comma list of MODE:TERMS with MODE a 1-based mode or
/// "flap" and TERMS "2", "1-3" or "*" (e.g. "1:1-3,flap:1-3"). Errors name the item.
Status ParseCoefficients(std::string_view text, UncertaintySpec* spec);

/// "per-coefficient" | "modal-participation": the CLI's --structure words and the results' names.
const char* StructureName(robust::UncertaintyStructure structure);
StatusOr<robust::UncertaintyStructure> ParseStructure(std::string_view name);
/// "minimal" | "paper": the CLI's --realisation words and the results' names.
const char* RealisationName(robust::LftRealisation realisation);
StatusOr<robust::LftRealisation> ParseRealisation(std::string_view name);

/// diagnose: the sim-to-real gap diagnosis of the measured points
/// (core/diagnosis/diagnose.h, docs/diagnosis.md). Names, not the core's enums,
/// so that the wire carries the CLI's words and the kind names a bad one.
struct DiagnosisSpec {
  int averages = 1;  ///< Welch averages behind the coherence, 1..kMaxAverages.
  std::vector<double> holdout_speeds_m_s;  ///< Kept out of every fit [m/s].
  /// Effect names (diagnosis::EffectName), each once; empty = every effect.
  std::vector<std::string> candidates;
  bool hann_window = true;  ///< Model the H1 estimate's Hann window (false: the lines themselves).
  std::string aero_correction = "per-mode";  ///< none | common | per-mode | per-term.
  int aero_correction_degree = 1;            ///< 0..3.
  bool aero_correction_motion_only = false;  ///< Not on the flap's own loads.
  /// A measured flutter point quoted beside the before/after ones.
  std::optional<double> measured_flutter_speed_m_s;
  double measured_flutter_frequency_hz = 0.0;
  std::string measured_flutter_kind = "onset";
  /// Relative 1-sigma of the flutter evidence (diagnosis::DiagnosisOptions::flutter_speed_sigma),
  /// 0..1; 0: the measured point is quoted only.
  double flutter_speed_sigma = 0.015;
  int alpha_points = 24;  ///< Held-out points for alpha_required, 0..kMaxAlphaPoints (0: skip it).
  std::string data_source = "data";  ///< The data file's name in error messages.
  /// A chunk of a split diagnosis: the document of the `none` fit and the
  /// candidates' fits, which the client merges and concludes (jobs::Conclude).
  bool fits_only = false;
  friend bool operator==(const DiagnosisSpec&, const DiagnosisSpec&) = default;
};

struct JobRequest {
  JobKind kind = JobKind::kModes;
  std::string model_toml;              ///< The model document (TOML); for kMu the matrix JSON.
  std::string model_source = "model";  ///< Its name in error messages (the file path).
  std::string model_hash;              ///< The client's content hash of model_toml; "" = not given.
  std::optional<aero::Theory> theory;  ///< Overrides the model's aero.theory.
  std::vector<double> speeds_m_s;      ///< frf (one), flutter, murs, robust; diagnose: its p-k (empty = default).
  std::vector<double> frequencies_hz;  ///< frf, murs.
  std::vector<std::string> sensors;    ///< frf, muval; empty = all.
  std::vector<MeasuredPoint> measured;  ///< muval, diagnose.
  UncertaintySpec uncertainty;         ///< muval, murs, robust.
  ValidationSpec validation;           ///< muval.
  DiagnosisSpec diagnosis;             ///< diagnose.
  /// The sweep envelope the aerodynamic table is sized for: SplitJob gives every
  /// chunk of a sweep its whole job's lowest speed and highest frequency, so all
  /// chunks build the same table and their merge has the whole job's bits.
  /// 0 = from this request's own points; when given, it must cover them.
  double envelope_min_speed_m_s = 0.0;
  double envelope_max_frequency_hz = 0.0;
};

/// Hears how many of a running job's points (SweepPoints counting) are done.
using PointProgress = std::function<void(std::uint64_t points_done)>;

struct JobResult {
  Status status;
  std::string json;  ///< The contract JSON on success.
};

/// Upper bounds that protect a server from hostile requests.
inline constexpr std::size_t kMaxSpeeds = 100000;
inline constexpr std::size_t kMaxFrequencies = 1000000;
inline constexpr std::size_t kMaxModelBytes = 4u << 20;
inline constexpr std::size_t kMaxAlphaNodes = 1024;
inline constexpr int kMaxAlphaIntervals = 1000;
inline constexpr int kMaxAverages = 1000000;
inline constexpr int kMaxAlphaPoints = 100000;
/// The aerodynamics are incompressible: beyond the speed of sound at sea level
/// (340 m/s) they mean nothing, and the p-k would chase overflowing q.
inline constexpr double kMaxSpeedMs = 340.0;
/// Far above any slender wing's modes; keeps reduced frequencies and tables bounded.
inline constexpr double kMaxFrequencyHz = 1e4;

}  // namespace aeromu::jobs
