#include "core/io/model_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace aeromu::io {
namespace {

// Shortest text that reads back to the same double (up to 17 digits), always a
// TOML float or integer (the reader takes both for numbers).
std::string Num(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// TOML basic string: quotes, backslash and control characters escaped.
std::string Str(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

const char* KernelName(aero::WakeKernel k) {
  return k == aero::WakeKernel::kPseudoSteady ? "pseudo-steady" : "oscillating";
}

}  // namespace

std::string WriteModel(const aeroelastic::WingModel& m, const std::string& header) {
  std::ostringstream os;
  if (!header.empty()) {
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) os << "# " << line << "\n";
  }
  os << "name = " << Str(m.name) << "\n";

  const structure::WingStructure& w = m.structure;
  os << "\n[structure]\n";
  os << "semispan = " << Num(w.semispan) << "\n";
  os << "elements = " << w.elements << "\n";
  os << "modes = " << w.modes << "\n";
  if (w.modal_damping.size() == 1) {
    os << "modal_damping = " << Num(w.modal_damping.front()) << "\n";
  } else if (!w.modal_damping.empty()) {
    os << "modal_damping = [";
    for (std::size_t j = 0; j < w.modal_damping.size(); ++j) os << (j ? ", " : "") << Num(w.modal_damping[j]);
    os << "]\n";
  }  // empty: zero damping, the key's absence reads back as [0]
  if (w.root_bending_stiffness) os << "root_bending_stiffness = " << Num(*w.root_bending_stiffness) << "\n";
  if (w.root_torsion_stiffness) os << "root_torsion_stiffness = " << Num(*w.root_torsion_stiffness) << "\n";
  for (const structure::Station& s : w.stations) {
    os << "\n[[structure.stations]]\n"
       << "y = " << Num(s.y) << "\nchord = " << Num(s.chord) << "\nelastic_axis = " << Num(s.elastic_axis)
       << "\nmass_axis = " << Num(s.mass_axis) << "\nmass = " << Num(s.mass) << "\ninertia = " << Num(s.inertia)
       << "\nEI = " << Num(s.EI) << "\nGJ = " << Num(s.GJ) << "\n";
  }
  for (const structure::PointMass& p : w.point_masses) {
    os << "\n[[structure.point_masses]]\n"
       << "y = " << Num(p.y) << "\nx = " << Num(p.x) << "\nmass = " << Num(p.mass) << "\ninertia = " << Num(p.inertia)
       << "\n";
  }
  for (const structure::MountedStore& p : w.mounted_stores) {
    os << "\n[[structure.mounted_stores]]\n"
       << "y = " << Num(p.y) << "\nx = " << Num(p.x) << "\nmass = " << Num(p.mass)
       << "\nmount_frequency_hz = " << Num(p.mount_frequency_hz)
       << "\nmount_damping_ratio = " << Num(p.mount_damping_ratio) << "\n";
  }
  if (w.flap) {
    const structure::Flap& f = *w.flap;
    os << "\n[flap]\n"
       << "y_start = " << Num(f.y_start) << "\ny_end = " << Num(f.y_end) << "\nhinge = " << Num(f.hinge)
       << "\nmass = " << Num(f.mass) << "\n";
    if (f.mass_axis) os << "mass_axis = " << Num(*f.mass_axis) << "\n";
    if (f.inertia) os << "inertia = " << Num(*f.inertia) << "\n";
    os << "effectiveness = " << Num(f.effectiveness) << "\neffectiveness_lag = " << Num(f.effectiveness_lag)
       << "\n";
  }
  for (const structure::Sensor& s : w.sensors) {
    os << "\n[[sensors]]\n"
       << "name = " << Str(s.name) << "\ny = " << Num(s.y) << "\nx = " << Num(s.x) << "\ndelay_s = "
       << Num(s.delay_s) << "\n";
    if (s.delay_spread_s != 0.0) os << "delay_spread_s = " << Num(s.delay_spread_s) << "\n";
  }
  if (m.actuator) {
    const aeroelastic::FlapActuator& a = *m.actuator;
    os << "\n[actuator]\n";
    if (a.natural_frequency_hz)
      os << "natural_frequency_hz = " << Num(*a.natural_frequency_hz) << "\ndamping_ratio = "
         << Num(a.damping_ratio) << "\n";
    os << "delay_s = " << Num(a.delay_s) << "\n";
  }

  const aero::AeroSettings& a = m.aero;
  os << "\n[aero]\n"
     << "theory = " << Str(aero::TheoryName(a.theory)) << "\ndensity = " << Num(a.density) << "\n";
  if (a.reference_semichord) os << "reference_semichord = " << Num(*a.reference_semichord) << "\n";
  os << "terms = " << a.terms << "\nk_max = " << Num(a.k_max) << "\nk_points = " << a.k_points
     << "\nwake_kernel = " << Str(KernelName(a.kernel))
     << "\ninduced_apparent_mass = " << (a.induced_apparent_mass ? "true" : "false")
     << "\nend_plate_height = " << Num(a.end_plate_height_m) << "\nblockage = " << Num(a.blockage)
     << "\npanels_chordwise = " << a.panels_chordwise << "\npanels_spanwise = " << a.panels_spanwise
     << "\nchordwise_spacing = " << Str(a.cosine_chordwise ? "cosine" : "uniform")
     << "\nspanwise_spacing = " << Str(a.cosine_spanwise ? "cosine" : "uniform") << "\n";
  return os.str();
}

Status WriteModelFile(const aeroelastic::WingModel& model, const std::string& path, const std::string& header) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return InvalidArgument(path + ": cannot open for writing");
  out << WriteModel(model, header);
  out.flush();
  if (!out) return InvalidArgument(path + ": write error");
  return Status::Ok();
}

}  // namespace aeromu::io
