#include "core/io/model_file.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "core/io/toml_table_reader.h"

namespace aeromu::io {
namespace {

using structure::Flap;
using structure::MountedStore;
using structure::PointMass;
using structure::Sensor;
using structure::Station;

using toml_reader::Fmt;
using toml_reader::ReadArray;
using toml_reader::SubTable;
using toml_reader::TableReader;

Status ReadStation(const toml::table& t, const std::string& path, Station* s) {
  TableReader r(t, path);
  AEROMU_RETURN_IF_ERROR(r.Number("y", &s->y, true));
  AEROMU_RETURN_IF_ERROR(r.Number("chord", &s->chord, true));
  AEROMU_RETURN_IF_ERROR(r.Number("elastic_axis", &s->elastic_axis, true));
  AEROMU_RETURN_IF_ERROR(r.Number("mass_axis", &s->mass_axis, true));
  AEROMU_RETURN_IF_ERROR(r.Number("mass", &s->mass, true));
  AEROMU_RETURN_IF_ERROR(r.Number("inertia", &s->inertia, true));
  AEROMU_RETURN_IF_ERROR(r.Number("EI", &s->EI, true));
  AEROMU_RETURN_IF_ERROR(r.Number("GJ", &s->GJ, true));
  return r.NoUnknownKeys();
}

Status ReadPointMass(const toml::table& t, const std::string& path, PointMass* p) {
  TableReader r(t, path);
  AEROMU_RETURN_IF_ERROR(r.Number("y", &p->y, true));
  AEROMU_RETURN_IF_ERROR(r.Number("x", &p->x, true));
  AEROMU_RETURN_IF_ERROR(r.Number("mass", &p->mass, true));
  AEROMU_RETURN_IF_ERROR(r.Number("inertia", &p->inertia, false));
  return r.NoUnknownKeys();
}

Status ReadMountedStore(const toml::table& t, const std::string& path, MountedStore* m) {
  TableReader r(t, path);
  AEROMU_RETURN_IF_ERROR(r.Number("y", &m->y, true));
  AEROMU_RETURN_IF_ERROR(r.Number("x", &m->x, true));
  AEROMU_RETURN_IF_ERROR(r.Number("mass", &m->mass, true));
  AEROMU_RETURN_IF_ERROR(r.Number("mount_frequency_hz", &m->mount_frequency_hz, true));
  AEROMU_RETURN_IF_ERROR(r.Number("mount_damping_ratio", &m->mount_damping_ratio, false));
  return r.NoUnknownKeys();
}

Status ReadSensor(const toml::table& t, const std::string& path, Sensor* s) {
  TableReader r(t, path);
  AEROMU_RETURN_IF_ERROR(r.String("name", &s->name, true));
  AEROMU_RETURN_IF_ERROR(r.Number("y", &s->y, true));
  AEROMU_RETURN_IF_ERROR(r.Number("x", &s->x, true));
  AEROMU_RETURN_IF_ERROR(r.Number("delay_s", &s->delay_s, false));
  AEROMU_RETURN_IF_ERROR(r.Number("delay_spread_s", &s->delay_spread_s, false));
  return r.NoUnknownKeys();
}

Status ReadActuator(const toml::table& t, aeroelastic::FlapActuator* a) {
  TableReader r(t, "actuator");
  AEROMU_RETURN_IF_ERROR(r.OptionalNumber("natural_frequency_hz", &a->natural_frequency_hz));
  std::optional<double> zeta;
  AEROMU_RETURN_IF_ERROR(r.OptionalNumber("damping_ratio", &zeta));
  if (a->natural_frequency_hz.has_value() != zeta.has_value())
    return InvalidArgument(std::string("actuator.") + (zeta ? "natural_frequency_hz" : "damping_ratio") +
                           ": missing; a second-order servo needs both natural_frequency_hz and damping_ratio");
  a->damping_ratio = zeta.value_or(0.0);
  AEROMU_RETURN_IF_ERROR(r.Number("delay_s", &a->delay_s, false));
  AEROMU_RETURN_IF_ERROR(r.NoUnknownKeys());
  return a->Validate();
}

Status ReadFlap(const toml::table& t, Flap* f) {
  TableReader r(t, "flap");
  AEROMU_RETURN_IF_ERROR(r.Number("y_start", &f->y_start, true));
  AEROMU_RETURN_IF_ERROR(r.Number("y_end", &f->y_end, true));
  AEROMU_RETURN_IF_ERROR(r.Number("hinge", &f->hinge, true));
  AEROMU_RETURN_IF_ERROR(r.Number("mass", &f->mass, false));
  AEROMU_RETURN_IF_ERROR(r.OptionalNumber("mass_axis", &f->mass_axis));
  AEROMU_RETURN_IF_ERROR(r.OptionalNumber("inertia", &f->inertia));
  AEROMU_RETURN_IF_ERROR(r.Number("effectiveness", &f->effectiveness, false));
  AEROMU_RETURN_IF_ERROR(r.Number("effectiveness_lag", &f->effectiveness_lag, false));
  return r.NoUnknownKeys();
}

}  // namespace

StatusOr<aeroelastic::WingModel> ParseModel(const std::string& toml_text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": TOML syntax error: " << e.description();
    return InvalidArgument(os.str());
  }

  aeroelastic::WingModel model;
  TableReader top(root, "");
  AEROMU_RETURN_IF_ERROR(top.String("name", &model.name, false));
  top.Known("structure");
  top.Known("flap");
  top.Known("sensors");
  top.Known("aero");
  top.Known("actuator");
  AEROMU_RETURN_IF_ERROR(top.NoUnknownKeys());

  Status error;
  const toml::table* st = SubTable(root, "structure", &error);
  AEROMU_RETURN_IF_ERROR(error);
  if (!st) return InvalidArgument("structure: missing required table [structure]");
  structure::WingStructure& w = model.structure;
  {
    TableReader r(*st, "structure");
    AEROMU_RETURN_IF_ERROR(r.Number("semispan", &w.semispan, true));
    AEROMU_RETURN_IF_ERROR(r.Integer("elements", &w.elements, false));
    AEROMU_RETURN_IF_ERROR(r.Integer("modes", &w.modes, false));
    AEROMU_RETURN_IF_ERROR(r.NumberList("modal_damping", &w.modal_damping));
    AEROMU_RETURN_IF_ERROR(r.OptionalNumber("root_bending_stiffness", &w.root_bending_stiffness));
    AEROMU_RETURN_IF_ERROR(r.OptionalNumber("root_torsion_stiffness", &w.root_torsion_stiffness));
    r.Known("stations");
    r.Known("point_masses");
    r.Known("mounted_stores");
    AEROMU_RETURN_IF_ERROR(r.NoUnknownKeys());
  }
  AEROMU_RETURN_IF_ERROR(ReadArray(*st, "structure", "stations", &w.stations, ReadStation));
  if (w.stations.size() < 2)
    return InvalidArgument("structure.stations: " + std::to_string(w.stations.size()) +
                           " given, at least 2 [[structure.stations]] are required");
  AEROMU_RETURN_IF_ERROR(ReadArray(*st, "structure", "point_masses", &w.point_masses, ReadPointMass));
  AEROMU_RETURN_IF_ERROR(ReadArray(*st, "structure", "mounted_stores", &w.mounted_stores, ReadMountedStore));

  if (const toml::table* ft = SubTable(root, "flap", &error)) {
    Flap flap;
    AEROMU_RETURN_IF_ERROR(ReadFlap(*ft, &flap));
    w.flap = flap;
  }
  AEROMU_RETURN_IF_ERROR(error);
  AEROMU_RETURN_IF_ERROR(ReadArray(root, "", "sensors", &w.sensors, ReadSensor));

  if (const toml::table* at = SubTable(root, "aero", &error)) {
    TableReader r(*at, "aero");
    std::string theory = aero::TheoryName(model.aero.theory);
    AEROMU_RETURN_IF_ERROR(r.String("theory", &theory, false));
    AEROMU_ASSIGN_OR_RETURN(model.aero.theory, aero::ParseTheory(theory));
    AEROMU_RETURN_IF_ERROR(r.Number("density", &model.aero.density, false));
    AEROMU_RETURN_IF_ERROR(r.OptionalNumber("reference_semichord", &model.aero.reference_semichord));
    AEROMU_RETURN_IF_ERROR(r.Integer("terms", &model.aero.terms, false));
    AEROMU_RETURN_IF_ERROR(r.Number("k_max", &model.aero.k_max, false));
    AEROMU_RETURN_IF_ERROR(r.Integer("k_points", &model.aero.k_points, false));
    std::string kernel = "oscillating";
    AEROMU_RETURN_IF_ERROR(r.String("wake_kernel", &kernel, false));
    if (kernel == "oscillating") {
      model.aero.kernel = aero::WakeKernel::kOscillatingTrailing;
    } else if (kernel == "pseudo-steady") {
      model.aero.kernel = aero::WakeKernel::kPseudoSteady;
    } else {
      return InvalidArgument("aero.wake_kernel = \"" + kernel +
                             "\": must be \"oscillating\" or \"pseudo-steady\"");
    }
    AEROMU_RETURN_IF_ERROR(r.Number("end_plate_height", &model.aero.end_plate_height_m, false));
    AEROMU_RETURN_IF_ERROR(r.Number("blockage", &model.aero.blockage, false));
    AEROMU_RETURN_IF_ERROR(r.Integer("panels_chordwise", &model.aero.panels_chordwise, false));
    AEROMU_RETURN_IF_ERROR(r.Integer("panels_spanwise", &model.aero.panels_spanwise, false));
    std::string spacing = "uniform";
    AEROMU_RETURN_IF_ERROR(r.String("chordwise_spacing", &spacing, false));
    if (spacing != "uniform" && spacing != "cosine")
      return InvalidArgument("aero.chordwise_spacing = \"" + spacing + "\": must be \"uniform\" or \"cosine\"");
    model.aero.cosine_chordwise = spacing == "cosine";
    std::string spanwise = "uniform";
    AEROMU_RETURN_IF_ERROR(r.String("spanwise_spacing", &spanwise, false));
    if (spanwise != "uniform" && spanwise != "cosine")
      return InvalidArgument("aero.spanwise_spacing = \"" + spanwise + "\": must be \"uniform\" or \"cosine\"");
    model.aero.cosine_spanwise = spanwise == "cosine";
    r.Known("induced_apparent_mass");
    if (const toml::node* n = at->get("induced_apparent_mass")) {
      if (!n->is_boolean()) return InvalidArgument("aero.induced_apparent_mass: must be true or false");
      model.aero.induced_apparent_mass = *n->value<bool>();
    }
    AEROMU_RETURN_IF_ERROR(r.NoUnknownKeys());
  }
  AEROMU_RETURN_IF_ERROR(error);

  if (const toml::table* act = SubTable(root, "actuator", &error)) {
    aeroelastic::FlapActuator a;
    AEROMU_RETURN_IF_ERROR(ReadActuator(*act, &a));
    model.actuator = a;
  }
  AEROMU_RETURN_IF_ERROR(error);

  AEROMU_RETURN_IF_ERROR(model.structure.Validate());
  AEROMU_RETURN_IF_ERROR(model.aero.Validate());
  return model;
}

StatusOr<std::string> ReadTextFile(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InvalidArgument(path + ": cannot open file");
  // Read in pieces up to the bound, so that /dev/zero or a runaway file ends
  // with an error instead of all the memory.
  std::string text;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      return InvalidArgument(path + ": larger than " + std::to_string(max_bytes >> 20) +
                             " MiB, the limit for this kind of file");
  }
  if (in.bad()) return InvalidArgument(path + ": read error");
  return text;
}

StatusOr<aeroelastic::WingModel> ReadModelFile(const std::string& path) {
  AEROMU_ASSIGN_OR_RETURN(const std::string text, ReadTextFile(path, kMaxModelFileBytes));
  return ParseModel(text, path);
}

std::string ModelContentHash(const aeroelastic::WingModel& m) {
  // Canonical text of every value (17 significant digits), then FNV-1a 64.
  std::ostringstream os;
  const auto& w = m.structure;
  // The physical effects beyond the paper's model enter only when present, so
  // that a model without them keeps its hash (and its cached tables).
  os << "s" << Fmt(w.semispan) << "|" << w.elements << "|" << w.modes << "|";
  for (std::size_t j = 0; j < w.modal_damping.size(); ++j) os << (j ? "," : "") << Fmt(w.modal_damping[j]);
  if (w.root_bending_stiffness) os << "|kb" << Fmt(*w.root_bending_stiffness);
  if (w.root_torsion_stiffness) os << "|kt" << Fmt(*w.root_torsion_stiffness);
  for (const auto& s : w.stations)
    os << "|st" << Fmt(s.y) << "," << Fmt(s.chord) << "," << Fmt(s.elastic_axis) << ","
       << Fmt(s.mass_axis) << "," << Fmt(s.mass) << "," << Fmt(s.inertia) << "," << Fmt(s.EI)
       << "," << Fmt(s.GJ);
  for (const auto& p : w.point_masses)
    os << "|pm" << Fmt(p.y) << "," << Fmt(p.x) << "," << Fmt(p.mass) << "," << Fmt(p.inertia);
  for (const auto& p : w.mounted_stores)
    os << "|ms" << Fmt(p.y) << "," << Fmt(p.x) << "," << Fmt(p.mass) << "," << Fmt(p.mount_frequency_hz) << ","
       << Fmt(p.mount_damping_ratio);
  if (w.flap) {
    const auto& f = *w.flap;
    os << "|fl" << Fmt(f.y_start) << "," << Fmt(f.y_end) << "," << Fmt(f.hinge) << ","
       << Fmt(f.mass) << "," << (f.mass_axis ? Fmt(*f.mass_axis) : "-") << ","
       << (f.inertia ? Fmt(*f.inertia) : "-");
    if (f.effectiveness != 1.0 || f.effectiveness_lag != 0.0)
      os << ",eta" << Fmt(f.effectiveness) << "," << Fmt(f.effectiveness_lag);
  }
  for (const auto& s : w.sensors) {
    os << "|se" << s.name << "," << Fmt(s.y) << "," << Fmt(s.x);
    if (s.delay_s != 0.0) os << ",tau" << Fmt(s.delay_s);
    if (s.delay_spread_s != 0.0) os << ",spread" << Fmt(s.delay_spread_s);
  }
  const auto& a = m.aero;
  os << "|ae" << aero::TheoryName(a.theory) << "," << Fmt(a.density) << ","
     << (a.reference_semichord ? Fmt(*a.reference_semichord) : "-") << "," << a.terms << ","
     << Fmt(a.k_max) << "," << a.k_points << "," << static_cast<int>(a.kernel) << ","
     << a.induced_apparent_mass << "," << a.panels_chordwise << "," << a.panels_spanwise << ","
     << a.cosine_chordwise;
  if (a.cosine_spanwise) os << ",ssc";
  if (a.end_plate_height_m != 0.0) os << ",ep" << Fmt(a.end_plate_height_m);
  if (a.blockage != 0.0) os << ",bl" << Fmt(a.blockage);
  if (m.actuator)
    os << "|ac" << (m.actuator->natural_frequency_hz ? Fmt(*m.actuator->natural_frequency_hz) : "-") << ","
       << Fmt(m.actuator->damping_ratio) << "," << Fmt(m.actuator->delay_s);
  const std::string s = os.str();
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace aeromu::io
