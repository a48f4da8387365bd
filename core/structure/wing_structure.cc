// Section interpolation and input validation of the wing description
// (docs/model-format.md).
#include "core/structure/wing_structure.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/common/format.h"
#include "core/structure/assembly.h"

namespace aeromu::structure {
namespace {

std::string FormatValue(double v) { return FormatNumber(v); }

// "structure.stations[2].EI = -1: must be > 0"
Status Bad(const std::string& key, double value, const std::string& why) { return InvalidValue(key, value, why); }

Status RequireFinite(const std::string& key, double v) {
  return std::isfinite(v) ? Status::Ok() : Bad(key, v, "must be a finite number");
}

Status RequirePositive(const std::string& key, double v) {
  AEROMU_RETURN_IF_ERROR(RequireFinite(key, v));
  return v > 0.0 ? Status::Ok() : Bad(key, v, "must be > 0");
}

Status RequireNonNegative(const std::string& key, double v) {
  AEROMU_RETURN_IF_ERROR(RequireFinite(key, v));
  return v >= 0.0 ? Status::Ok() : Bad(key, v, "must be >= 0");
}

Status RequireFraction(const std::string& key, double v) {
  AEROMU_RETURN_IF_ERROR(RequireFinite(key, v));
  return (v >= 0.0 && v <= 1.0) ? Status::Ok() : Bad(key, v, "must be in [0, 1] (fraction of chord)");
}

Status RequireInSpan(const std::string& key, double v, double semispan) {
  AEROMU_RETURN_IF_ERROR(RequireFinite(key, v));
  return (v >= 0.0 && v <= semispan)
             ? Status::Ok()
             : Bad(key, v, "must be within the span [0, " + FormatValue(semispan) + "]");
}

Status ValidateStation(const Station& s, int i) {
  const std::string p = "structure.stations[" + std::to_string(i) + "].";
  AEROMU_RETURN_IF_ERROR(RequireFinite(p + "y", s.y));
  AEROMU_RETURN_IF_ERROR(RequirePositive(p + "chord", s.chord));
  AEROMU_RETURN_IF_ERROR(RequireFraction(p + "elastic_axis", s.elastic_axis));
  AEROMU_RETURN_IF_ERROR(RequireFraction(p + "mass_axis", s.mass_axis));
  AEROMU_RETURN_IF_ERROR(RequirePositive(p + "mass", s.mass));
  AEROMU_RETURN_IF_ERROR(RequirePositive(p + "inertia", s.inertia));
  AEROMU_RETURN_IF_ERROR(RequirePositive(p + "EI", s.EI));
  AEROMU_RETURN_IF_ERROR(RequirePositive(p + "GJ", s.GJ));
  return Status::Ok();
}

}  // namespace

// Linear interpolation between the bracketing stations (model-format.md:
// "properties vary linearly between stations"); constant outside.
Station WingStructure::SectionAt(double y) const {
  if (stations.empty()) return Station{};
  if (y <= stations.front().y) return stations.front();
  if (y >= stations.back().y) return stations.back();
  const auto hi = std::upper_bound(stations.begin(), stations.end(), y,
                                   [](double v, const Station& s) { return v < s.y; });
  const Station& b = *hi;
  const Station& a = *(hi - 1);
  const double t = (y - a.y) / (b.y - a.y);
  auto lerp = [t](double u, double v) { return u + t * (v - u); };
  Station s;
  s.y = y;
  s.chord = lerp(a.chord, b.chord);
  s.elastic_axis = lerp(a.elastic_axis, b.elastic_axis);
  s.mass_axis = lerp(a.mass_axis, b.mass_axis);
  s.mass = lerp(a.mass, b.mass);
  s.inertia = lerp(a.inertia, b.inertia);
  s.EI = lerp(a.EI, b.EI);
  s.GJ = lerp(a.GJ, b.GJ);
  return s;
}

double WingStructure::ModalDamping(int j) const {
  if (modal_damping.empty()) return 0.0;
  return modal_damping[std::min<std::size_t>(static_cast<std::size_t>(std::max(j, 0)), modal_damping.size() - 1)];
}

Status WingStructure::Validate() const {
  AEROMU_RETURN_IF_ERROR(RequirePositive("structure.semispan", semispan));
  // The beam stiffness matrix's condition number grows like elements^4: beyond
  // ~2000 elements the lowest modes lose digits (KTH wing, mode 1: 0.87737 Hz at
  // 1000 elements, 0.87775 at 2000, 0.8596 at 10000), long after the mesh has
  // converged (docs/reliability.md).
  if (elements < 1 || elements > kMaxElements)
    return Bad("structure.elements", elements,
               "must be in [1, " + std::to_string(kMaxElements) +
                   "] (finer beam meshes lose accuracy to round-off, and 200 elements already converge)");
  const int dofs = DofMapFor(*this, elements).size();
  if (modes < 1 || modes > std::min(dofs, kMaxModes)) {
    return Bad("structure.modes", modes,
               "must be in [1, " + std::to_string(std::min(dofs, kMaxModes)) + "] (free DOFs " +
                   std::to_string(dofs) + ", at most " + std::to_string(kMaxModes) + " modes)");
  }
  if (modal_damping.size() > static_cast<std::size_t>(KeptModes())) {
    return Bad("structure.modal_damping", static_cast<double>(modal_damping.size()),
               "values given for " + std::to_string(KeptModes()) +
                   " modes (structure.modes, plus one per mounted store): at most one per mode");
  }
  for (std::size_t j = 0; j < modal_damping.size(); ++j) {
    const std::string key = modal_damping.size() == 1 ? std::string("structure.modal_damping")
                                                      : "structure.modal_damping[" + std::to_string(j) + "]";
    AEROMU_RETURN_IF_ERROR(RequireFinite(key, modal_damping[j]));
    if (modal_damping[j] < 0.0 || modal_damping[j] >= 1.0) return Bad(key, modal_damping[j], "must be in [0, 1)");
  }
  if (root_bending_stiffness)
    AEROMU_RETURN_IF_ERROR(RequirePositive("structure.root_bending_stiffness", *root_bending_stiffness));
  if (root_torsion_stiffness)
    AEROMU_RETURN_IF_ERROR(RequirePositive("structure.root_torsion_stiffness", *root_torsion_stiffness));

  if (stations.size() < 2) {
    return Bad("structure.stations", static_cast<double>(stations.size()),
               "at least 2 stations are needed (root and tip)");
  }
  for (int i = 0; i < static_cast<int>(stations.size()); ++i) {
    AEROMU_RETURN_IF_ERROR(ValidateStation(stations[i], i));
    if (i > 0 && !(stations[i].y > stations[i - 1].y)) {
      return Bad("structure.stations[" + std::to_string(i) + "].y", stations[i].y,
                 "stations must be in ascending y");
    }
  }
  // The ends must coincide with root and tip; allow round-off of a decimal file.
  const double tol = 1e-9 * semispan;
  if (std::abs(stations.front().y) > tol) {
    return Bad("structure.stations[0].y", stations.front().y, "the first station must be at the root, y = 0");
  }
  if (std::abs(stations.back().y - semispan) > tol) {
    return Bad("structure.stations[" + std::to_string(stations.size() - 1) + "].y", stations.back().y,
               "the last station must be at the tip, y = semispan = " + FormatValue(semispan));
  }

  // The section's mass matrix about the elastic axis, [[m, -m d], [-m d, I]]
  // with d the centre of mass aft of the axis, is positive definite only if
  // I > m d^2 (parallel axes: I = I_cg + m d^2). Properties interpolate
  // linearly between stations, d and m d^2 do not, so check along each bay.
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const int samples = i + 1 < stations.size() ? 16 : 0;
    for (int t = 0; t <= samples; ++t) {
      const double y = i + 1 < stations.size()
                           ? stations[i].y + (stations[i + 1].y - stations[i].y) * t / samples
                           : stations[i].y;
      const Station c = SectionAt(y);
      const double d = (c.mass_axis - c.elastic_axis) * c.chord;
      if (!(c.inertia > c.mass * d * d)) {
        const std::string where =
            t == 0 || samples == 0 ? "structure.stations[" + std::to_string(i) + "]"
            : t == samples         ? "structure.stations[" + std::to_string(i + 1) + "]"
                                   : "structure.stations[" + std::to_string(i) + ".." + std::to_string(i + 1) +
                                         "] at y = " + FormatValue(y) + " m";
        return InvalidArgument(where + ": inertia about the elastic axis " + FormatValue(c.inertia) +
                               " kg m^2/m is below mass * d^2 = " + FormatValue(c.mass * d * d) +
                               " (centre of mass " + FormatValue(d) +
                               " m aft of the elastic axis): the section's mass matrix is not positive "
                               "definite; inertia must include m d^2");
      }
    }
  }

  for (int i = 0; i < static_cast<int>(point_masses.size()); ++i) {
    const PointMass& pm = point_masses[i];
    const std::string p = "structure.point_masses[" + std::to_string(i) + "].";
    AEROMU_RETURN_IF_ERROR(RequireInSpan(p + "y", pm.y, semispan));
    AEROMU_RETURN_IF_ERROR(RequireFinite(p + "x", pm.x));
    AEROMU_RETURN_IF_ERROR(RequireNonNegative(p + "mass", pm.mass));
    AEROMU_RETURN_IF_ERROR(RequireNonNegative(p + "inertia", pm.inertia));
  }

  for (int i = 0; i < static_cast<int>(mounted_stores.size()); ++i) {
    const MountedStore& ms = mounted_stores[i];
    const std::string p = "structure.mounted_stores[" + std::to_string(i) + "].";
    AEROMU_RETURN_IF_ERROR(RequireInSpan(p + "y", ms.y, semispan));
    AEROMU_RETURN_IF_ERROR(RequireFinite(p + "x", ms.x));
    AEROMU_RETURN_IF_ERROR(RequirePositive(p + "mass", ms.mass));
    AEROMU_RETURN_IF_ERROR(RequirePositive(p + "mount_frequency_hz", ms.mount_frequency_hz));
    if (ms.mount_frequency_hz > 1e5)
      return Bad(p + "mount_frequency_hz", ms.mount_frequency_hz, "must be in (0, 1e5] Hz");
    AEROMU_RETURN_IF_ERROR(RequireFinite(p + "mount_damping_ratio", ms.mount_damping_ratio));
    if (ms.mount_damping_ratio < 0.0 || ms.mount_damping_ratio > 1.0)
      return Bad(p + "mount_damping_ratio", ms.mount_damping_ratio, "must be in [0, 1]");
  }

  if (flap) {
    const Flap& f = *flap;
    AEROMU_RETURN_IF_ERROR(RequireInSpan("flap.y_start", f.y_start, semispan));
    AEROMU_RETURN_IF_ERROR(RequireInSpan("flap.y_end", f.y_end, semispan));
    if (!(f.y_start < f.y_end)) {
      return Bad("flap.y_end", f.y_end, "must be > flap.y_start = " + FormatValue(f.y_start));
    }
    AEROMU_RETURN_IF_ERROR(RequireFraction("flap.hinge", f.hinge));
    AEROMU_RETURN_IF_ERROR(RequireNonNegative("flap.mass", f.mass));
    if (f.mass_axis) AEROMU_RETURN_IF_ERROR(RequireFraction("flap.mass_axis", *f.mass_axis));
    if (f.inertia) AEROMU_RETURN_IF_ERROR(RequireNonNegative("flap.inertia", *f.inertia));
    AEROMU_RETURN_IF_ERROR(RequireFinite("flap.effectiveness", f.effectiveness));
    if (f.effectiveness < 0.0 || f.effectiveness > 2.0)
      return Bad("flap.effectiveness", f.effectiveness, "must be in [0, 2] (1 = Theodorsen's flap)");
    AEROMU_RETURN_IF_ERROR(RequireFinite("flap.effectiveness_lag", f.effectiveness_lag));
    if (f.effectiveness_lag < 0.0 || f.effectiveness_lag > 100.0)
      return Bad("flap.effectiveness_lag", f.effectiveness_lag, "must be in [0, 100] flap chords");
  }

  std::set<std::string> names;
  for (int i = 0; i < static_cast<int>(sensors.size()); ++i) {
    const Sensor& s = sensors[i];
    const std::string p = "sensors[" + std::to_string(i) + "].";
    if (s.name.empty()) return InvalidArgument(p + "name is empty: every sensor needs a name");
    if (!names.insert(s.name).second) {
      return InvalidArgument(p + "name = \"" + s.name + "\": sensor names must be unique");
    }
    AEROMU_RETURN_IF_ERROR(RequireInSpan(p + "y", s.y, semispan));
    AEROMU_RETURN_IF_ERROR(RequireFinite(p + "x", s.x));
    // A sensor reads the section's deflection at a point of the wing: on its chord.
    const double chord = SectionAt(s.y).chord;
    if (!(s.x >= -1e-9 * chord && s.x <= chord * (1.0 + 1e-9)))
      return Bad(p + "x", s.x, "must be on the chord at y = " + FormatValue(s.y) + ": 0 <= x <= " + FormatValue(chord) + " m");
    AEROMU_RETURN_IF_ERROR(RequireFinite(p + "delay_s", s.delay_s));
    if (s.delay_s < 0.0 || s.delay_s > 10.0) return Bad(p + "delay_s", s.delay_s, "must be in [0, 10] s");
    AEROMU_RETURN_IF_ERROR(RequireFinite(p + "delay_spread_s", s.delay_spread_s));
    if (s.delay_spread_s < 0.0 || s.delay_spread_s > 1.0)
      return Bad(p + "delay_spread_s", s.delay_spread_s, "must be in [0, 1] s");
  }
  return Status::Ok();
}

}  // namespace aeromu::structure
