#include "jobs/diagnose_document.h"

#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "core/io/model_file.h"
#include "core/io/model_writer.h"

namespace aeromu::jobs {

namespace {

using nlohmann::json;
using diagnosis::DiagnosisResult;
using diagnosis::FitResult;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json FlutterJson(const diagnosis::FlutterPoint& p) {
  if (!p.found) return json(nullptr);
  return {{"speed_m_s", p.speed_m_s}, {"frequency_hz", p.frequency_hz}};
}


// ---- exact numbers ---------------------------------------------------------------

json X(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

// A malformed document: the field that is wrong.
struct Bad {
  std::string field;
};

double GetX(const json& j, const std::string& field) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw Bad{field + ": not a number"};
}

const json& At(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw Bad{where + "." + key + ": missing"};
  return j[key];
}
double D(const json& j, const char* key, const std::string& where) { return GetX(At(j, key, where), where + "." + key); }
int I(const json& j, const char* key, const std::string& where) {
  const json& v = At(j, key, where);
  if (!v.is_number_integer()) throw Bad{where + "." + key + ": not an integer"};
  return v.get<int>();
}
bool B(const json& j, const char* key, const std::string& where) {
  const json& v = At(j, key, where);
  if (!v.is_boolean()) throw Bad{where + "." + key + ": not a boolean"};
  return v.get<bool>();
}
std::string S(const json& j, const char* key, const std::string& where) {
  const json& v = At(j, key, where);
  if (!v.is_string()) throw Bad{where + "." + key + ": not a string"};
  return v.get<std::string>();
}
const json& A(const json& j, const char* key, const std::string& where) {
  const json& v = At(j, key, where);
  if (!v.is_array()) throw Bad{where + "." + key + ": not a list"};
  return v;
}
std::string Item(const std::string& where, const char* key, std::size_t i) {
  return where + "." + key + "[" + std::to_string(i) + "]";
}

json Doubles(const std::vector<double>& v) {
  json out = json::array();
  for (double x : v) out.push_back(X(x));
  return out;
}
std::vector<double> GetDoubles(const json& j, const char* key, const std::string& where) {
  std::vector<double> out;
  const json& a = A(j, key, where);
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(GetX(a[i], Item(where, key, i)));
  return out;
}
std::vector<std::string> GetStrings(const json& j, const char* key, const std::string& where) {
  std::vector<std::string> out;
  const json& a = A(j, key, where);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_string()) throw Bad{Item(where, key, i) + ": not a string"};
    out.push_back(a[i].get<std::string>());
  }
  return out;
}

// Complex values as two lists, the real and the imaginary parts.
json Complexes(const std::vector<std::complex<double>>& v) {
  json re = json::array(), im = json::array();
  for (const auto& z : v) {
    re.push_back(X(z.real()));
    im.push_back(X(z.imag()));
  }
  return {{"re", std::move(re)}, {"im", std::move(im)}};
}
std::vector<std::complex<double>> GetComplexes(const json& j, const char* key, const std::string& where) {
  const json& c = At(j, key, where);
  const std::string w = where + "." + key;
  const std::vector<double> re = GetDoubles(c, "re", w), im = GetDoubles(c, "im", w);
  if (re.size() != im.size()) throw Bad{w + ": re and im differ in length"};
  std::vector<std::complex<double>> out(re.size());
  for (std::size_t i = 0; i < re.size(); ++i) out[i] = {re[i], im[i]};
  return out;
}

json Pairs(const std::vector<std::pair<double, double>>& v) {
  json out = json::array();
  for (const auto& [a, b] : v) out.push_back({X(a), X(b)});
  return out;
}
std::vector<std::pair<double, double>> GetPairs(const json& a, const std::string& where) {
  if (!a.is_array()) throw Bad{where + ": not a list"};
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    if (!a[i].is_array() || a[i].size() != 2) throw Bad{w + ": not a pair"};
    out.emplace_back(GetX(a[i][0], w), GetX(a[i][1], w));
  }
  return out;
}

// An effect's fitted values as the detail carries them (a candidate's, a written effect's).
void GetFittedValues(const json& c, const std::string& where, std::vector<std::string>* names,
                     std::vector<double>* values, std::vector<std::pair<double, double>>* intervals) {
  *names = GetStrings(c, "param_names", where);
  *values = GetDoubles(c, "values", where);
  *intervals = GetPairs(At(c, "intervals", where), where + ".intervals");
  if (values->size() != names->size()) throw Bad{where + ".values: one per parameter name"};
}

json BeforeAfterJson(const diagnosis::BeforeAfter& b) { return {X(b.before), X(b.after)}; }
diagnosis::BeforeAfter GetBeforeAfter(const json& j, const char* key, const std::string& where) {
  const std::vector<double> v = GetDoubles(j, key, where);
  if (v.size() != 2) throw Bad{where + "." + key + ": not [before, after]"};
  return {v[0], v[1]};
}

json FlutterPointJson(const diagnosis::FlutterPoint& p) {
  return {{"found", p.found}, {"speed_m_s", X(p.speed_m_s)}, {"frequency_hz", X(p.frequency_hz)}, {"error", p.error}};
}
diagnosis::FlutterPoint GetFlutterPoint(const json& j, const std::string& w) {
  // An older server's document has no error.
  return {B(j, "found", w), D(j, "speed_m_s", w), D(j, "frequency_hz", w),
          j.contains("error") ? S(j, "error", w) : std::string()};
}

// ---- the result's detail ---------------------------------------------------------

json Detail(const DiagnosisResult& r) {
  json d;
  d["model_name"] = r.model_name;
  d["theory"] = r.theory;
  d["b_ref"] = X(r.b_ref);
  json cells = json::array();
  for (const auto& c : r.cells)
    cells.push_back({{"speed_m_s", X(c.speed_m_s)}, {"sensor_row", c.sensor_row}, {"f_lo_hz", X(c.f_lo_hz)},
                     {"f_hi_hz", X(c.f_hi_hz)}, {"chi2", X(c.chi2)}, {"frac", X(c.frac)}, {"points", c.points}});
  d["cells"] = std::move(cells);
  json poles = json::array();
  for (const auto& p : r.poles)
    poles.push_back({{"speed_m_s", X(p.speed_m_s)}, {"mode", p.mode}, {"model_hz", X(p.model_hz)},
                     {"model_damping", X(p.model_damping)}, {"data_hz", X(p.data_hz)},
                     {"data_damping", X(p.data_damping)}, {"fit_model_hz", X(p.fit_model_hz)},
                     {"fit_model_damping", X(p.fit_model_damping)}});
  d["poles"] = std::move(poles);
  const auto& s = r.signatures;
  d["signatures"] = {{"k_collapse", X(s.k_collapse)},
                     {"omega_collapse", X(s.omega_collapse)},
                     {"common_output_factor", X(s.common_output_factor)},
                     {"phase_linear_in_f_s", X(s.phase_linear_in_f_s)},
                     {"magnitude_db_rms", X(s.magnitude_db_rms)},
                     {"phase_deg_rms", X(s.phase_deg_rms)}};
  json groups = json::array();
  for (const auto& g : r.mu_val_groups.groups)
    groups.push_back({{"group", g.group}, {"uncertainty", g.uncertainty}, {"alpha_required", X(g.alpha_required)},
                      {"alpha_required_lower_bound", X(g.alpha_required_lower_bound)},
                      {"critical_speed_m_s", X(g.critical_speed_m_s)},
                      {"critical_frequency_hz", X(g.critical_frequency_hz)},
                      {"critical_sensor_row", g.critical_sensor_row}, {"error", g.error}});
  d["mu_val_groups"] = {{"points", r.mu_val_groups.points}, {"groups", std::move(groups)}};
  json cand = json::array();
  for (const auto& c : r.candidates)
    cand.push_back({{"effect", c.effect}, {"probability", X(c.probability)}, {"param_names", c.param_names},
                    {"values", Doubles(c.values)}, {"intervals", Pairs(c.intervals)},
                    {"held_out_chi2", X(c.held_out_chi2)}, {"fit_chi2_eff", X(c.fit_chi2_eff)},
                    {"score", X(c.score)}, {"converged", c.converged}, {"evidence", c.evidence}});
  d["candidates"] = std::move(cand);
  json hyp = json::array();
  for (const auto& h : r.hypotheses)
    hyp.push_back({{"name", h.name}, {"score", X(h.score)}, {"probability", X(h.probability)},
                   {"chi2_eff_per_point", X(h.chi2_eff_per_point)}, {"held_out_chi2", X(h.held_out_chi2)},
                   {"params", h.params}, {"look_elsewhere", X(h.look_elsewhere)},
                   {"flutter_evidence", X(h.flutter_evidence)}, {"flutter_speed_m_s", X(h.flutter_speed_m_s)}});
  d["hypotheses"] = std::move(hyp);
  d["effects"] = r.effects;
  d["confounded_with"] = r.confounded_with;
  d["written_effects"] = r.written_effects;
  json wp = json::array();
  for (const auto& e : r.written_parameters)
    wp.push_back({{"effect", e.effect}, {"param_names", e.param_names}, {"values", Doubles(e.values)},
                  {"intervals", Pairs(e.intervals)}});
  d["written_parameters"] = std::move(wp);
  d["failed_fits"] = FailedFitsJson(r.failed_fits);
  d["updated_model_toml"] = io::WriteModel(r.updated_model);
  d["held_out_chi2"] = BeforeAfterJson(r.held_out_chi2);
  d["magnitude_db_rms"] = BeforeAfterJson(r.magnitude_db_rms);
  d["phase_deg_rms"] = BeforeAfterJson(r.phase_deg_rms);
  d["one_minus_frac"] = BeforeAfterJson(r.one_minus_frac);
  d["held_out_chi2_windowed"] = BeforeAfterJson(r.held_out_chi2_windowed);
  d["flutter_before"] = FlutterPointJson(r.flutter_before);
  d["flutter_after"] = FlutterPointJson(r.flutter_after);
  d["measured_flutter"] = nullptr;
  if (r.measured_flutter)
    d["measured_flutter"] = {{"speed_m_s", X(r.measured_flutter->speed_m_s)},
                             {"frequency_hz", X(r.measured_flutter->frequency_hz)},
                             {"kind", r.measured_flutter->kind}};
  d["alpha_required"] = nullptr;
  if (r.alpha_required) d["alpha_required"] = BeforeAfterJson(*r.alpha_required);
  d["model_before"] = Complexes(r.model_before);
  d["model_after"] = Complexes(r.model_after);
  d["fit_before"] = Complexes(r.fit_before);
  d["fit_after"] = Complexes(r.fit_after);
  return d;
}

// Absent in documents of builds that dropped failed fits: read as none.
std::vector<diagnosis::FailedFit> GetFailedFits(const json& d, const char* key, const std::string& w) {
  std::vector<diagnosis::FailedFit> out;
  if (!d.contains(key)) return out;
  const json& a = A(d, key, w);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string fw = Item(w, key, i);
    out.push_back({S(a[i], "effects", fw), S(a[i], "error", fw)});
  }
  return out;
}

DiagnosisResult ReadDetail(const json& d, diagnosis::DataSet data) {
  const std::string w = "detail";
  DiagnosisResult r;
  r.data = std::move(data);
  r.model_name = S(d, "model_name", w);
  r.theory = S(d, "theory", w);
  r.b_ref = D(d, "b_ref", w);
  const json& cells = A(d, "cells", w);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string cw = Item(w, "cells", i);
    const json& c = cells[i];
    diagnosis::Cell cell{D(c, "speed_m_s", cw), I(c, "sensor_row", cw), D(c, "f_lo_hz", cw), D(c, "f_hi_hz", cw),
                         D(c, "chi2", cw),      D(c, "frac", cw),       I(c, "points", cw)};
    if (cell.sensor_row < 0 || cell.sensor_row >= static_cast<int>(r.data.sensor_names.size()))
      throw Bad{cw + ".sensor_row: not a sensor of the data set"};
    r.cells.push_back(cell);
  }
  const json& poles = A(d, "poles", w);
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const std::string pw = Item(w, "poles", i);
    const json& p = poles[i];
    r.poles.push_back({D(p, "speed_m_s", pw), I(p, "mode", pw), D(p, "model_hz", pw), D(p, "model_damping", pw),
                       D(p, "data_hz", pw), D(p, "data_damping", pw), D(p, "fit_model_hz", pw),
                       D(p, "fit_model_damping", pw)});
  }
  const json& s = At(d, "signatures", w);
  const std::string sw = w + ".signatures";
  r.signatures = {D(s, "k_collapse", sw),          D(s, "omega_collapse", sw), D(s, "common_output_factor", sw),
                  D(s, "phase_linear_in_f_s", sw), D(s, "magnitude_db_rms", sw), D(s, "phase_deg_rms", sw)};
  // Absent in documents of builds before the localisation: none.
  if (d.contains("mu_val_groups")) {
    const json& mg = At(d, "mu_val_groups", w);
    const std::string mw = w + ".mu_val_groups";
    r.mu_val_groups.points = I(mg, "points", mw);
    const json& groups = A(mg, "groups", mw);
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const std::string gw = Item(mw, "groups", i);
      const json& g = groups[i];
      diagnosis::MuValGroup x;
      x.group = S(g, "group", gw);
      x.uncertainty = S(g, "uncertainty", gw);
      x.alpha_required = D(g, "alpha_required", gw);
      x.alpha_required_lower_bound = D(g, "alpha_required_lower_bound", gw);
      x.critical_speed_m_s = D(g, "critical_speed_m_s", gw);
      x.critical_frequency_hz = D(g, "critical_frequency_hz", gw);
      x.critical_sensor_row = I(g, "critical_sensor_row", gw);
      if (x.critical_sensor_row < -1 || x.critical_sensor_row >= static_cast<int>(r.data.sensor_names.size()))
        throw Bad{gw + ".critical_sensor_row: not a sensor of the data set"};
      x.error = S(g, "error", gw);
      r.mu_val_groups.groups.push_back(std::move(x));
    }
  }
  const json& cand = A(d, "candidates", w);
  for (std::size_t i = 0; i < cand.size(); ++i) {
    const std::string cw = Item(w, "candidates", i);
    const json& c = cand[i];
    diagnosis::CandidateResult x;
    x.effect = S(c, "effect", cw);
    x.probability = D(c, "probability", cw);
    GetFittedValues(c, cw, &x.param_names, &x.values, &x.intervals);
    x.held_out_chi2 = D(c, "held_out_chi2", cw);
    x.fit_chi2_eff = D(c, "fit_chi2_eff", cw);
    x.score = D(c, "score", cw);
    x.converged = B(c, "converged", cw);
    x.evidence = GetStrings(c, "evidence", cw);
    r.candidates.push_back(std::move(x));
  }
  const json& hyp = A(d, "hypotheses", w);
  for (std::size_t i = 0; i < hyp.size(); ++i) {
    const std::string hw = Item(w, "hypotheses", i);
    const json& h = hyp[i];
    r.hypotheses.push_back({S(h, "name", hw), D(h, "score", hw), D(h, "probability", hw),
                            D(h, "chi2_eff_per_point", hw), D(h, "held_out_chi2", hw), I(h, "params", hw),
                            D(h, "look_elsewhere", hw), D(h, "flutter_evidence", hw), D(h, "flutter_speed_m_s", hw)});
  }
  r.effects = GetStrings(d, "effects", w);
  r.confounded_with = GetStrings(d, "confounded_with", w);
  // An older server's document: its written model carried the selected effects only.
  if (d.contains("written_effects"))
    r.written_effects = GetStrings(d, "written_effects", w);
  else if (r.effects != std::vector<std::string>{"none"} && r.effects != std::vector<std::string>{"unexplained"})
    r.written_effects = r.effects;
  if (d.contains("written_parameters")) {  // an older server's document has none
    const json& wp = A(d, "written_parameters", w);
    for (std::size_t i = 0; i < wp.size(); ++i) {
      const std::string ew = Item(w, "written_parameters", i);
      diagnosis::WrittenEffect e{S(wp[i], "effect", ew), {}, {}, {}};
      GetFittedValues(wp[i], ew, &e.param_names, &e.values, &e.intervals);
      r.written_parameters.push_back(std::move(e));
    }
  }
  r.failed_fits = GetFailedFits(d, "failed_fits", w);
  StatusOr<aeroelastic::WingModel> m = io::ParseModel(S(d, "updated_model_toml", w), "diagnosis result");
  if (!m.ok()) throw Bad{w + ".updated_model_toml: " + m.status().message()};
  r.updated_model = std::move(m).value();
  r.held_out_chi2 = GetBeforeAfter(d, "held_out_chi2", w);
  r.magnitude_db_rms = GetBeforeAfter(d, "magnitude_db_rms", w);
  r.phase_deg_rms = GetBeforeAfter(d, "phase_deg_rms", w);
  r.one_minus_frac = GetBeforeAfter(d, "one_minus_frac", w);
  r.held_out_chi2_windowed = GetBeforeAfter(d, "held_out_chi2_windowed", w);
  r.flutter_before = GetFlutterPoint(At(d, "flutter_before", w), w + ".flutter_before");
  r.flutter_after = GetFlutterPoint(At(d, "flutter_after", w), w + ".flutter_after");
  const json& mf = At(d, "measured_flutter", w);
  if (!mf.is_null())
    r.measured_flutter = diagnosis::MeasuredFlutter{D(mf, "speed_m_s", w + ".measured_flutter"),
                                                    D(mf, "frequency_hz", w + ".measured_flutter"),
                                                    S(mf, "kind", w + ".measured_flutter")};
  if (!At(d, "alpha_required", w).is_null()) r.alpha_required = GetBeforeAfter(d, "alpha_required", w);
  r.model_before = GetComplexes(d, "model_before", w);
  r.model_after = GetComplexes(d, "model_after", w);
  r.fit_before = GetComplexes(d, "fit_before", w);
  r.fit_after = GetComplexes(d, "fit_after", w);
  const std::size_t n = r.data.points.size();
  for (const auto* v : {&r.model_before, &r.model_after, &r.fit_before, &r.fit_after})
    if (v->size() != n) throw Bad{w + ": an FRF with " + std::to_string(v->size()) + " points, the data set has " +
                                  std::to_string(n)};
  return r;
}

// Reads with `read`, turning a malformed document into kInvalidArgument.
template <typename F>
auto Reading(const char* what, F&& read) -> StatusOr<decltype(read())> {
  try {
    return read();
  } catch (const Bad& b) {
    return InvalidArgument(std::string(what) + ": " + b.field);
  } catch (const json::exception& e) {
    return InvalidArgument(std::string(what) + ": " + e.what());
  }
}

// {name: value} and {name: [lo, hi]}, as the printed JSON gives an effect's fitted values.
std::pair<json, json> ParamsAndIntervals(const std::vector<std::string>& names, const std::vector<double>& values,
                                         const std::vector<std::pair<double, double>>& intervals) {
  json params = json::object(), iv = json::object();
  for (std::size_t k = 0; k < names.size(); ++k) {
    params[names[k]] = values[k];
    if (k < intervals.size()) iv[names[k]] = {intervals[k].first, intervals[k].second};
  }
  return {params, iv};
}

}  // namespace

json DiagnosisJson(const diagnosis::DiagnosisResult& r) {
  const auto& d = r.data;
  json j;
  j["model"] = r.model_name;
  j["theory"] = r.theory;
  j["noise"] = {{"source", d.noise_source}, {"averages", d.averages}};
  json speeds = json::array(), hold = json::array();
  for (int i = 0; i < d.num_speeds(); ++i) (d.held_out[i] ? hold : speeds).push_back(d.speeds_m_s[i]);
  j["training_speeds_m_s"] = speeds;
  j["holdout_speeds_m_s"] = hold;
  json cells = json::array();
  for (const auto& c : r.cells)
    cells.push_back({{"speed_m_s", c.speed_m_s}, {"sensor", d.sensor_names[c.sensor_row]}, {"f_lo_hz", c.f_lo_hz},
                     {"f_hi_hz", c.f_hi_hz}, {"chi2", Num(c.chi2)}, {"frac", Num(c.frac)}, {"points", c.points}});
  json poles = json::array();
  for (const auto& p : r.poles)
    poles.push_back({{"speed_m_s", p.speed_m_s}, {"mode", p.mode}, {"model_hz", Num(p.model_hz)},
                     {"data_hz", Num(p.data_hz)}, {"model_damping", Num(p.model_damping)},
                     {"data_damping", Num(p.data_damping)}, {"model_peak_hz", Num(p.fit_model_hz)},
                     {"model_peak_damping", Num(p.fit_model_damping)}});
  const auto& s = r.signatures;
  json groups = json::array();
  for (const auto& g : r.mu_val_groups.groups) {
    json x = {{"group", g.group}, {"uncertainty", g.uncertainty}, {"alpha_required", Num(g.alpha_required)},
              {"alpha_required_lower_bound", Num(g.alpha_required_lower_bound)}};
    if (g.critical_sensor_row >= 0)
      x["critical"] = {{"speed_m_s", g.critical_speed_m_s}, {"frequency_hz", g.critical_frequency_hz},
                       {"sensor", d.sensor_names[g.critical_sensor_row]}};
    if (!g.error.empty()) x["error"] = g.error;
    groups.push_back(std::move(x));
  }
  j["where"] = {{"cells", cells},
                {"poles", poles},
                {"mu_val_groups", {{"points", r.mu_val_groups.points}, {"groups", groups}}},
                {"signatures",
                 {{"k_collapse", s.k_collapse},
                  {"omega_collapse", s.omega_collapse},
                  {"common_output_factor", s.common_output_factor},
                  {"phase_linear_in_f_s", s.phase_linear_in_f_s},
                  {"magnitude_db_rms", s.magnitude_db_rms},
                  {"phase_deg_rms", s.phase_deg_rms}}}};
  json cand = json::array();
  for (const auto& c : r.candidates) {
    const auto [params, iv] = ParamsAndIntervals(c.param_names, c.values, c.intervals);
    cand.push_back({{"effect", c.effect}, {"probability", c.probability}, {"params", params}, {"intervals", iv},
                    {"held_out_chi2", Num(c.held_out_chi2)}, {"fit_chi2_eff", Num(c.fit_chi2_eff)},
                    {"score", Num(c.score)}, {"converged", c.converged}, {"evidence", c.evidence}});
  }
  j["candidates"] = cand;
  json hyp = json::array();
  for (const auto& h : r.hypotheses) {
    hyp.push_back({{"effects", h.name}, {"score", Num(h.score)}, {"probability", h.probability},
                   {"chi2_eff_per_point", Num(h.chi2_eff_per_point)}, {"held_out_chi2", Num(h.held_out_chi2)},
                   {"params", h.params}, {"look_elsewhere", Num(h.look_elsewhere)}});
    if (r.measured_flutter) {
      hyp.back()["flutter_evidence"] = Num(h.flutter_evidence);
      hyp.back()["flutter_speed_m_s"] = Num(h.flutter_speed_m_s);
    }
  }
  j["hypotheses"] = hyp;
  j["diagnosis"] = {{"effects", r.effects}, {"confounded_with", r.confounded_with},
                    {"written_effects", r.written_effects}};
  // The written effects' values from the selected fit (a pair's own), as candidates' are.
  json wparams = json::object(), wintervals = json::object();
  for (const auto& e : r.written_parameters)
    std::tie(wparams[e.effect], wintervals[e.effect]) = ParamsAndIntervals(e.param_names, e.values, e.intervals);
  j["diagnosis"]["params"] = std::move(wparams);
  j["diagnosis"]["intervals"] = std::move(wintervals);
  j["failed_fits"] = FailedFitsJson(r.failed_fits);
  json sh;
  sh["held_out_chi2"] = {{"before", Num(r.held_out_chi2.before)}, {"after", Num(r.held_out_chi2.after)}};
  sh["held_out_chi2_windowed"] = {{"before", Num(r.held_out_chi2_windowed.before)},
                                  {"after", Num(r.held_out_chi2_windowed.after)}};
  sh["magnitude_db_rms"] = {{"before", Num(r.magnitude_db_rms.before)}, {"after", Num(r.magnitude_db_rms.after)}};
  sh["phase_deg_rms"] = {{"before", Num(r.phase_deg_rms.before)}, {"after", Num(r.phase_deg_rms.after)}};
  sh["one_minus_frac"] = {{"before", Num(r.one_minus_frac.before)}, {"after", Num(r.one_minus_frac.after)}};
  sh["flutter"] = {{"before", FlutterJson(r.flutter_before)}, {"after", FlutterJson(r.flutter_after)}};
  // null above is "no flutter in range" unless the model or its p-k failed: then why.
  for (const auto& [key, p] : {std::pair{"before", &r.flutter_before}, std::pair{"after", &r.flutter_after}})
    if (!p->error.empty()) sh["flutter"]["errors"][key] = p->error;
  if (r.measured_flutter) {
    const auto& m = *r.measured_flutter;
    sh["flutter"]["measured"] = {{"speed_m_s", m.speed_m_s}, {"frequency_hz", m.frequency_hz}, {"kind", m.kind}};
    auto err = [&](const diagnosis::FlutterPoint& p) {
      return p.found ? json((p.speed_m_s - m.speed_m_s) / m.speed_m_s) : json(nullptr);
    };
    sh["flutter"]["relative_speed_error"] = {{"before", err(r.flutter_before)}, {"after", err(r.flutter_after)}};
  }
  if (r.alpha_required)
    sh["alpha_required"] = {{"before", Num(r.alpha_required->before)}, {"after", Num(r.alpha_required->after)}};
  else
    sh["alpha_required"] = nullptr;
  j["shrinkage"] = sh;
  return j;
}

json DiagnosisDocument(const DiagnosisResult& r) {
  json j = DiagnosisJson(r);
  j[kDiagnosisDetailKey] = Detail(r);
  return j;
}

StatusOr<DiagnosisResult> ReadDiagnosisDocument(const json& doc, diagnosis::DataSet data) {
  return Reading("diagnose result", [&] { return ReadDetail(At(doc, kDiagnosisDetailKey, "result"), std::move(data)); });
}

json FitJson(const FitResult& f) {
  json j;
  json effects = json::array();
  for (diagnosis::Effect e : f.hypothesis.effects) effects.push_back(diagnosis::EffectName(e));
  j["effects"] = std::move(effects);
  json values = json::array(), intervals = json::array();
  for (const auto& v : f.values) values.push_back(Doubles(v));
  for (const auto& v : f.intervals) intervals.push_back(Pairs(v));
  j["values"] = std::move(values);
  j["intervals"] = std::move(intervals);
  j["omega_factors"] = Doubles(std::vector<double>(f.omega_factors.data(), f.omega_factors.data() + f.omega_factors.size()));
  const diagnosis::AeroCorrection& c = f.aero_correction;
  std::vector<std::complex<double>> cv(c.c.data(), c.c.data() + c.c.size());  // column-major
  j["aero_correction"] = {{"rows", c.c.rows()},      {"cols", c.c.cols()},           {"c", Complexes(cv)},
                          {"k_ref", X(c.k_ref)},     {"on_terms", c.on_terms},       {"flap_loads", c.flap_loads}};
  j["chi2_train"] = X(f.chi2_train);
  j["chi2_holdout"] = X(f.chi2_holdout);
  j["prior_cost"] = X(f.prior_cost);
  j["n_train"] = f.n_train;
  j["n_holdout"] = f.n_holdout;
  j["n_params"] = f.n_params;
  j["evaluations"] = f.evaluations;
  j["converged"] = f.converged;
  j["prediction"] = Complexes(f.prediction);
  return j;
}

StatusOr<FitResult> ReadFit(const json& j) {
  return Reading("diagnose fit", [&] {
    const std::string w = "fit";
    FitResult f;
    for (const std::string& name : GetStrings(j, "effects", w)) {
      StatusOr<diagnosis::Effect> e = diagnosis::ParseEffect(name);
      if (!e.ok()) throw Bad{w + ".effects: \"" + name + "\" is not an effect"};
      f.hypothesis.effects.push_back(*e);
    }
    const json& values = A(j, "values", w);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!values[i].is_array()) throw Bad{Item(w, "values", i) + ": not a list"};
      std::vector<double> v;
      for (const json& x : values[i]) v.push_back(GetX(x, Item(w, "values", i)));
      f.values.push_back(std::move(v));
    }
    const json& intervals = A(j, "intervals", w);
    for (std::size_t i = 0; i < intervals.size(); ++i) f.intervals.push_back(GetPairs(intervals[i], Item(w, "intervals", i)));
    const std::vector<double> omega = GetDoubles(j, "omega_factors", w);
    f.omega_factors = Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size()));
    const json& c = At(j, "aero_correction", w);
    const std::string cw = w + ".aero_correction";
    const int rows = I(c, "rows", cw), cols = I(c, "cols", cw);
    const std::vector<std::complex<double>> cv = GetComplexes(c, "c", cw);
    if (rows < 0 || cols < 0 || cv.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
      throw Bad{cw + ": rows x cols values expected"};
    f.aero_correction.c = Eigen::Map<const Eigen::MatrixXcd>(cv.data(), rows, cols);
    f.aero_correction.k_ref = D(c, "k_ref", cw);
    f.aero_correction.on_terms = B(c, "on_terms", cw);
    f.aero_correction.flap_loads = B(c, "flap_loads", cw);
    f.chi2_train = D(j, "chi2_train", w);
    f.chi2_holdout = D(j, "chi2_holdout", w);
    f.prior_cost = D(j, "prior_cost", w);
    f.n_train = I(j, "n_train", w);
    f.n_holdout = I(j, "n_holdout", w);
    f.n_params = I(j, "n_params", w);
    f.evaluations = I(j, "evaluations", w);
    f.converged = B(j, "converged", w);
    f.prediction = GetComplexes(j, "prediction", w);
    return f;
  });
}

json FailedFitsJson(const std::vector<diagnosis::FailedFit>& failed) {
  json a = json::array();
  for (const auto& f : failed) a.push_back({{"effects", f.hypothesis}, {"error", f.error}});
  return a;
}

StatusOr<std::vector<diagnosis::FailedFit>> ReadFailedFits(const json& doc, const char* key) {
  return Reading("diagnose", [&] { return GetFailedFits(doc, key, "document"); });
}

}  // namespace aeromu::jobs
