// The candidate effects of the diagnosis: each is a physical parameter set of the
// model format ("Physical effects beyond the paper's model"), with the physical
// range its fit is bounded to. ApplyEffect writes the values into a model, so
// the fitted hypothesis is exactly what `--write-model` writes.
#pragma once

#include <string>
#include <vector>

#include "core/aeroelastic/wing_model.h"
#include "core/common/status.h"

namespace aeromu::diagnosis {

enum class Effect {
  kEndPlates,
  kFlapEffectiveness,
  kActuator,
  kSensorDelay,
  kStructuralDamping,
  kAddedMass,
  kRootFlexibility,
  kWallBlockage,
  kMountedStore,
};

/// Contract names: "end_plates", "flap_effectiveness", "actuator", "sensor_delay",
/// "structural_damping", "added_mass", "root_flexibility", "wall_blockage", "mounted_store".
const char* EffectName(Effect e);
StatusOr<Effect> ParseEffect(const std::string& name);
const std::vector<Effect>& AllEffects();

/// One fitted parameter: a physical value in [lo, hi]; `log` fits ln(value).
struct ParamSpec {
  std::string name;  ///< e.g. "natural_frequency_hz"
  double lo = 0.0, hi = 0.0, start = 0.0;
  bool log = false;
  /// Where the effect vanishes or is weakest in range (the nominal model's value):
  /// one of the fit's starts, so that a hypothesis never starts worse than `none`.
  double null_value = 0.0;
  /// The upper end of the starting scan when it is below `hi` (0 = `hi`): past it the
  /// effect has vanished for the wing's modes and a scan point there is wasted.
  double scan_hi = 0.0;
};

struct EffectSpec {
  Effect effect;
  std::vector<ParamSpec> params;
  /// Modes or the aerodynamic table change with the parameters (a rebuild per
  /// evaluation); otherwise the nominal system is modified in place.
  bool rebuilds = false;
  /// The in-vacuum modes change with the parameters (mass, springs, a store): the fit
  /// also starts from the nominal nuisance, and a pair with it is fitted with its own
  /// start scan when the best single leaves the data unexplained (diagnose.h).
  bool moves_modes = false;
  /// The physical signature the evidence text quotes.
  std::string signature;
  /// Every parameter's null value, in order: the effect at its weakest (a pair's partner starts there).
  std::vector<double> NullValues() const {
    std::vector<double> v;
    for (const ParamSpec& p : params) v.push_back(p.null_value);
    return v;
  }
};

/// The parameters of `e` for `model` (ranges scale with its span and chord, the root
/// springs with the root's EI/L and GJ/L; the damping has one value per mode).
EffectSpec SpecFor(Effect e, const aeroelastic::WingModel& model);

/// The CPU time of the effect's single fit relative to the root springs' fit, as
/// measured on the benchmark's data set (BM_DiagnoseCandidate, docs/benchmarks.md):
/// what the candidates' scheduling balances. A plate changes the lattice's geometry
/// at every evaluation; mass and springs re-solve the modes.
double RelativeFitCost(Effect e);

/// The indices of `effects`, costliest fit first (RelativeFitCost; ties in their order):
/// the order the fits are handed to workers, so that the workers end together.
std::vector<std::size_t> CostliestFirst(const std::vector<Effect>& effects);

/// Effects whose FRF signatures contain each other's, so that their pair cannot be
/// identified from flap-to-sensor FRFs: a delay common to every output is the servo's
/// own delay (e^{-i w tau} on every FRF, input or output side). Pairing the best single
/// with its twin only splits one delay in two, so the pair's partner skips it.
bool FrfTwins(Effect a, Effect b);

/// Writes the effect's physical values (in SpecFor order) into `model`.
Status ApplyEffect(Effect e, const std::vector<double>& values, aeroelastic::WingModel* model);

}  // namespace aeromu::diagnosis
