// The structural description of a slender cantilever wing, as read from a model
// file (docs/model-format.md). SI units: m, kg, s, N, rad.
// Chordwise positions are fractions of the local chord aft of the leading edge
// unless the field says metres.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/status.h"

namespace aeromu::structure {

/// Section properties at one spanwise station; linear between stations.
struct Station {
  double y = 0.0;             ///< Spanwise position [m], root at 0.
  double chord = 0.0;         ///< [m]
  double elastic_axis = 0.0;  ///< Fraction of chord aft of the leading edge.
  double mass_axis = 0.0;     ///< Section centre of mass, fraction of chord.
  double mass = 0.0;          ///< [kg/m], includes the flap's mass.
  double inertia = 0.0;       ///< Torsional mass moment about the elastic axis [kg m^2/m].
  double EI = 0.0;            ///< Bending stiffness [N m^2].
  double GJ = 0.0;            ///< Torsional stiffness [N m^2].
};

/// A concentrated mass (hinge fitting, servo, marker).
struct PointMass {
  double y = 0.0;        ///< [m]
  double x = 0.0;        ///< [m] aft of the local leading edge.
  double mass = 0.0;     ///< [kg]
  double inertia = 0.0;  ///< Pitch inertia about its own centre [kg m^2].
};

/// A store on a compliant mount (pod, instrument box, ballast on a pylon): a rigid
/// mass that moves out of plane on its own DOF z_s, held by a spring and a damper
/// to the wing section at (y, x), m z_s'' + c (z_s' - z_a') + k (z_s - z_a) = 0 with
/// z_a = w(y) - (x - x_ea) theta(y), k = m (2 pi f_m)^2, c = 2 zeta_m m (2 pi f_m).
/// It adds one DOF and one mode; a mount as stiff as the wing is a point mass.
struct MountedStore {
  double y = 0.0;     ///< [m]
  double x = 0.0;     ///< [m] aft of the local leading edge (the mount point).
  double mass = 0.0;  ///< [kg]
  double mount_frequency_hz = 0.0;   ///< f_m [Hz]: the store's frequency on its mount if the wing were rigid.
  double mount_damping_ratio = 0.0;  ///< zeta_m of that store-on-mount oscillator.
};

/// Trailing-edge flap. Its mass is already inside Station::mass; these fields
/// only locate it, so that the flap rotation gives the inertial term f of Eq. (1).
struct Flap {
  double y_start = 0.0;  ///< [m]
  double y_end = 0.0;    ///< [m]
  double hinge = 0.0;    ///< Hinge line, fraction of chord.
  double mass = 0.0;     ///< Flap mass per span [kg/m].
  std::optional<double> mass_axis;  ///< Flap centre of mass, fraction of chord (default: flap mid-chord).
  std::optional<double> inertia;    ///< Flap pitch inertia about its own c.m. [kg m^2/m]
                                    ///< (default: uniform plate, mass (flap chord)^2 / 12).
  /// Flap effectiveness eta (an aerodynamic parameter kept with the flap it
  /// belongs to): the circulatory lift of the flap's flow turning is multiplied
  /// by eta(k) = 1 - (1 - eta) exp(-i omega tau), tau = effectiveness_lag c_f / u
  /// (docs/physical-effects.md). 1 and 0 give Theodorsen's flap.
  double effectiveness = 1.0;
  double effectiveness_lag = 0.0;   ///< Convective lag of the lift loss [flap chords].
};

/// A sensor reads the out-of-plane deflection z [m] of the wing section at a point
/// (rigid chordwise section: z = w - (x - x_ea) theta; the flap's rotation is not added).
struct Sensor {
  std::string name;
  double y = 0.0;  ///< [m]
  double x = 0.0;  ///< [m] aft of the local leading edge.
  double delay_s = 0.0;  ///< Output latency tau [s]: the reading is y exp(-i omega tau).
  /// Spread of the latency [s]: tau uniform over [tau - D/2, tau + D/2] within a record
  /// (exposure time, clock drift over the record), so the reading is also times
  /// sinc(omega D / 2) = sin(omega D / 2) / (omega D / 2).
  double delay_spread_s = 0.0;
};

/// Cantilever wing, clamped at y = 0 unless root springs hold its slope/twist.
struct WingStructure {
  double semispan = 0.0;        ///< L [m]
  static constexpr int kMaxElements = 2000;  ///< Upper bound of `elements` (round-off, see Validate).
  static constexpr int kMaxModes = 200;      ///< Upper bound of `modes`.
  int elements = 20;            ///< Beam finite elements along the span.
  int modes = 6;                ///< In-vacuum modes kept, M in Eq. (1), plus one per mounted store.
  /// Modal damping ratios zeta_j of Eq. (1), per mode in ascending frequency;
  /// a shorter list repeats its last value, an empty one is zero damping.
  std::vector<double> modal_damping = {0.0};
  /// Rotational spring on the root slope w'(0) [N m/rad]; absent = clamped.
  std::optional<double> root_bending_stiffness;
  /// Rotational spring on the root twist theta(0) [N m/rad]; absent = clamped.
  std::optional<double> root_torsion_stiffness;
  std::vector<Station> stations;
  std::vector<PointMass> point_masses;
  std::vector<MountedStore> mounted_stores;
  std::optional<Flap> flap;
  std::vector<Sensor> sensors;

  /// Section properties at y, linearly interpolated between stations.
  Station SectionAt(double y) const;

  /// zeta of mode j (0-based): modal_damping[j], or its last value beyond its end.
  double ModalDamping(int j) const;

  /// The modes ComputeModalModel keeps: `modes` plus one per mounted store, so that
  /// a store's own mode does not push a wing mode out of the set.
  int KeptModes() const { return modes + static_cast<int>(mounted_stores.size()); }

  /// Checks ranges and ordering; the message names the key (e.g.
  /// "structure.stations[2].EI = -1: must be > 0").
  Status Validate() const;
};

}  // namespace aeromu::structure
