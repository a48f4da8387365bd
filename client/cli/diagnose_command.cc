#include "client/cli/diagnose_command.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "client/cli/diagnose_report.h"
#include "core/common/decimal.h"
#include "core/diagnosis/diagnose.h"
#include "core/io/measured_frf.h"
#include "core/io/model_file.h"
#include "core/io/model_writer.h"

namespace aeromu::cli {

namespace {

using nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

StatusOr<std::vector<double>> ParseSpeeds(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x) || x <= 0.0)
      return InvalidArgument("--holdout \"" + text + "\": \"" + item + "\" is not a speed > 0 [m/s]");
    v.push_back(x);
  }
  return v;
}

StatusOr<diagnosis::MeasuredFlutter> ReadFlutter(const std::string& path) {
  AEROMU_ASSIGN_OR_RETURN(const std::string text, io::ReadTextFile(path));
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return InvalidArgument("--flutter " + path + ": not a JSON object");
  if (!j.contains("flutter") || !j["flutter"].is_array() || j["flutter"].empty())
    return InvalidArgument("--flutter " + path + ": needs a non-empty list \"flutter\"");
  const json& f = j["flutter"][0];
  if (!f.is_object() || !f.contains("speed_m_s") || !f["speed_m_s"].is_number() || !f.contains("frequency_hz") ||
      !f["frequency_hz"].is_number())
    return InvalidArgument("--flutter " + path + ": flutter[0] needs numbers \"speed_m_s\" and \"frequency_hz\"");
  diagnosis::MeasuredFlutter m;
  m.speed_m_s = f["speed_m_s"].get<double>();
  m.frequency_hz = f["frequency_hz"].get<double>();
  if (!(m.speed_m_s > 0.0 && std::isfinite(m.speed_m_s)) || !(m.frequency_hz > 0.0 && std::isfinite(m.frequency_hz)))
    return InvalidArgument("--flutter " + path + ": flutter[0] speed_m_s and frequency_hz must be > 0");
  if (f.contains("kind") && f["kind"].is_string()) m.kind = f["kind"].get<std::string>();
  return m;
}

json FlutterJson(const diagnosis::FlutterPoint& p) {
  if (!p.found) return json(nullptr);
  return {{"speed_m_s", p.speed_m_s}, {"frequency_hz", p.frequency_hz}};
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
  j["where"] = {{"cells", cells},
                {"poles", poles},
                {"signatures",
                 {{"k_collapse", s.k_collapse},
                  {"omega_collapse", s.omega_collapse},
                  {"common_output_factor", s.common_output_factor},
                  {"phase_linear_in_f_s", s.phase_linear_in_f_s},
                  {"magnitude_db_rms", s.magnitude_db_rms},
                  {"phase_deg_rms", s.phase_deg_rms}}}};
  json cand = json::array();
  for (const auto& c : r.candidates) {
    json params = json::object(), iv = json::object();
    for (std::size_t k = 0; k < c.param_names.size(); ++k) {
      params[c.param_names[k]] = c.values[k];
      if (k < c.intervals.size()) iv[c.param_names[k]] = {c.intervals[k].first, c.intervals[k].second};
    }
    cand.push_back({{"effect", c.effect}, {"probability", c.probability}, {"params", params}, {"intervals", iv},
                    {"held_out_chi2", Num(c.held_out_chi2)}, {"fit_chi2_eff", Num(c.fit_chi2_eff)},
                    {"score", Num(c.score)}, {"converged", c.converged}, {"evidence", c.evidence}});
  }
  j["candidates"] = cand;
  json hyp = json::array();
  for (const auto& h : r.hypotheses)
    hyp.push_back({{"effects", h.name}, {"score", Num(h.score)}, {"probability", h.probability},
                   {"chi2_eff_per_point", Num(h.chi2_eff_per_point)}, {"held_out_chi2", Num(h.held_out_chi2)},
                   {"params", h.params}});
  j["hypotheses"] = hyp;
  j["diagnosis"] = {{"effects", r.effects}, {"confounded_with", r.confounded_with}};
  json sh;
  sh["held_out_chi2"] = {{"before", Num(r.held_out_chi2.before)}, {"after", Num(r.held_out_chi2.after)}};
  sh["held_out_chi2_windowed"] = {{"before", Num(r.held_out_chi2_windowed.before)},
                                  {"after", Num(r.held_out_chi2_windowed.after)}};
  sh["magnitude_db_rms"] = {{"before", Num(r.magnitude_db_rms.before)}, {"after", Num(r.magnitude_db_rms.after)}};
  sh["phase_deg_rms"] = {{"before", Num(r.phase_deg_rms.before)}, {"after", Num(r.phase_deg_rms.after)}};
  sh["one_minus_frac"] = {{"before", Num(r.one_minus_frac.before)}, {"after", Num(r.one_minus_frac.after)}};
  sh["flutter"] = {{"before", FlutterJson(r.flutter_before)}, {"after", FlutterJson(r.flutter_after)}};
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

Status RunDiagnose(const DiagnoseArgs& a, std::ostream& out, std::ostream& err) {
  AEROMU_ASSIGN_OR_RETURN(aeroelastic::WingModel model, io::ReadModelFile(a.model));
  AEROMU_ASSIGN_OR_RETURN(const std::string csv, io::ReadTextFile(a.data));
  AEROMU_ASSIGN_OR_RETURN(const std::vector<io::MeasuredFrfRow> rows, io::ParseMeasuredFrf(csv, a.data));
  diagnosis::DiagnosisOptions o;
  if (!a.theory.empty()) {
    AEROMU_ASSIGN_OR_RETURN(const aero::Theory t, aero::ParseTheory(a.theory));
    o.forward.theory = t;
  }
  if (a.window == "none") {
    o.forward.hann_window = false;
  } else if (a.window != "hann") {
    return InvalidArgument("--window \"" + a.window + "\": must be hann or none");
  }
  if (a.aero_correction == "none") {
    o.fit.aero_correction = diagnosis::AeroCorrectionForm::kNone;
  } else if (a.aero_correction == "common") {
    o.fit.aero_correction = diagnosis::AeroCorrectionForm::kCommon;
  } else if (a.aero_correction == "per-mode") {
    o.fit.aero_correction = diagnosis::AeroCorrectionForm::kPerMode;
  } else if (a.aero_correction == "per-term") {
    o.fit.aero_correction = diagnosis::AeroCorrectionForm::kPerTerm;
  } else {
    return InvalidArgument("--aero-correction \"" + a.aero_correction +
                           "\": must be none, common, per-mode or per-term");
  }
  o.fit.aero_correction_degree = a.aero_correction_degree;
  o.fit.aero_correction_flap_loads = !a.aero_correction_motion_only;
  o.data.averages = a.averages;
  if (a.averages == 0) {
    o.data.averages = 1;
    err << "aeromu: warning: no --averages: the noise is taken from the coherence of a single average\n";
  }
  if (!a.holdout.empty()) {
    AEROMU_ASSIGN_OR_RETURN(o.data.holdout_speeds_m_s, ParseSpeeds(a.holdout));
  }
  if (!a.flutter.empty()) {
    AEROMU_ASSIGN_OR_RETURN(o.measured_flutter, ReadFlutter(a.flutter));
  }
  if (!a.report.empty()) AEROMU_RETURN_IF_ERROR(CheckReportDir(a.report));
  const int threads = std::max(1, a.threads);
  o.parallel_for = [threads](int n, const std::function<void(int)>& body) {
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < std::min(threads, n); ++t)
      pool.emplace_back([&] {
        for (int i; (i = next++) < n;) body(i);
      });
    for (auto& th : pool) th.join();
  };
  AEROMU_ASSIGN_OR_RETURN(const diagnosis::DiagnosisResult r, diagnosis::Diagnose(model, rows, o, a.data));
  const json j = DiagnosisJson(r);
  if (!a.write_model.empty()) {
    std::string header = "Written by aeromu diagnose: " + a.model + " plus";
    for (const auto& e : r.effects) header += " " + e;
    header += " (data " + a.data + ")";
    AEROMU_RETURN_IF_ERROR(io::WriteModelFile(r.updated_model, a.write_model, header));
  }
  if (!a.report.empty()) AEROMU_RETURN_IF_ERROR(WriteReport(a.report, r, j));
  if (a.json) {
    out << j.dump() << std::endl;
  } else {
    out << "model: " << r.model_name << " (" << r.theory << ")\n";
    out << "diagnosis:";
    for (const auto& e : r.effects) out << " " << e;
    out << "\n\n effect               probability  held-out chi2\n";
    for (const auto& c : r.candidates) {
      char line[128];
      std::snprintf(line, sizeof line, " %-20s %11.3f  %13.3g\n", c.effect.c_str(), c.probability, c.held_out_chi2);
      out << line;
    }
    out << "\nheld-out chi2: " << r.held_out_chi2.before << " -> " << r.held_out_chi2.after << "\n";
    if (r.flutter_before.found && r.flutter_after.found)
      out << "flutter: " << r.flutter_before.speed_m_s << " m/s -> " << r.flutter_after.speed_m_s << " m/s\n";
  }
  return Status::Ok();
}

}  // namespace aeromu::cli
