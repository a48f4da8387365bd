#include "client/cli/diagnose_command.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "client/cli/diagnose_report.h"
#include "core/common/decimal.h"
#include "core/diagnosis/diagnose.h"
#include "core/io/measured_frf.h"
#include "jobs/diagnose_document.h"
#include "jobs/diagnose_jobs.h"
#include "jobs/run_job.h"
#include "core/io/model_file.h"
#include "core/io/model_writer.h"

namespace aeromu::cli {

namespace {

using nlohmann::json;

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

}  // namespace

// Comma list of effect names for --candidates (the job names a wrong one).
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

Status RunDiagnose(const DiagnoseArgs& a, std::ostream& out, std::ostream& err) {
  jobs::JobRequest req;
  req.kind = jobs::JobKind::kDiagnose;
  AEROMU_ASSIGN_OR_RETURN(req.model_toml, io::ReadTextFile(a.model, io::kMaxModelFileBytes));
  req.model_source = a.model;
  AEROMU_ASSIGN_OR_RETURN(const std::string csv, io::ReadTextFile(a.data));
  AEROMU_ASSIGN_OR_RETURN(req.measured, io::ParseMeasuredFrf(csv, a.data));
  jobs::DiagnosisSpec& d = req.diagnosis;
  d.data_source = a.data;
  if (!a.theory.empty()) {
    AEROMU_ASSIGN_OR_RETURN(const aero::Theory t, aero::ParseTheory(a.theory));
    req.theory = t;
  }
  if (a.window == "none") {
    d.hann_window = false;
  } else if (a.window != "hann") {
    return InvalidArgument("--window \"" + a.window + "\": must be hann or none");
  }
  if (a.aero_correction != "none" && a.aero_correction != "common" && a.aero_correction != "per-mode" &&
      a.aero_correction != "per-term")
    return InvalidArgument("--aero-correction \"" + a.aero_correction +
                           "\": must be none, common, per-mode or per-term");
  d.aero_correction = a.aero_correction;
  d.aero_correction_degree = a.aero_correction_degree;
  d.aero_correction_motion_only = a.aero_correction_motion_only;
  d.averages = a.averages;
  if (a.averages == 0) {
    d.averages = 1;
    err << "aeromu: warning: no --averages: the noise is taken from the coherence of a single average\n";
  }
  if (!a.holdout.empty()) {
    AEROMU_ASSIGN_OR_RETURN(d.holdout_speeds_m_s, ParseSpeeds(a.holdout));
  }
  if (!a.candidates.empty()) {
    d.candidates = SplitList(a.candidates);
    for (const std::string& name : d.candidates)
      if (!diagnosis::ParseEffect(name).ok()) {
        std::string all;
        for (diagnosis::Effect e : diagnosis::AllEffects()) all += (all.empty() ? "" : ", ") + std::string(diagnosis::EffectName(e));
        return InvalidArgument("--candidates \"" + a.candidates + "\": \"" + name + "\" is not an effect (" + all + ")");
      }
  }
  if (!a.flutter.empty()) {
    AEROMU_ASSIGN_OR_RETURN(const diagnosis::MeasuredFlutter m, ReadFlutter(a.flutter));
    d.measured_flutter_speed_m_s = m.speed_m_s;
    d.measured_flutter_frequency_hz = m.frequency_hz;
    d.measured_flutter_kind = m.kind;
    d.flutter_speed_sigma = a.flutter_sigma;
  }
  if (!a.report.empty()) AEROMU_RETURN_IF_ERROR(CheckReportDir(a.report));
  WhereArgs where = a.where;
  where.embedded_threads = std::max(1, a.threads);
  AEROMU_ASSIGN_OR_RETURN(const json doc, SubmitAndWait(req, where, "diagnose"));
  // The result's detail gives the DiagnosisResult (the model written, the report's FRFs).
  AEROMU_ASSIGN_OR_RETURN(const diagnosis::DiagnosisResult r, jobs::DiagnosisResultOf(req, doc));
  const json j = jobs::PrintedDiagnosis(doc);
  if (!a.write_model.empty()) {
    std::string header = "Written by aeromu diagnose: " + a.model + " plus";
    for (const auto& e : r.written_effects) header += " " + e;
    if (r.written_effects.empty()) header += " no effect";
    if (r.partial_fix())
      header += "; the data are unexplained, this is a partial fix";
    else if (r.effects == std::vector<std::string>{"unexplained"})
      header += "; the data are unexplained";
    header += " (data " + a.data + ")";
    AEROMU_RETURN_IF_ERROR(io::WriteModelFile(r.updated_model, a.write_model, header));
  }
  if (!a.report.empty()) AEROMU_RETURN_IF_ERROR(WriteReport(a.report, r, j));
  if (a.json) {
    std::string text;
    AEROMU_RETURN_IF_ERROR(jobs::PrintDocument(j, &text));
    out << text << std::endl;
  } else {
    out << "model: " << r.model_name << " (" << r.theory << ")\n";
    out << "diagnosis:";
    for (const auto& e : r.effects) out << " " << e;
    if (r.partial_fix()) {
      out << " (model written with the partial fix";
      for (const auto& e : r.written_effects) out << " " << e;
      out << ")";
    }
    out << "\n";
    for (const auto& e : r.written_parameters) {
      out << " written " << e.effect << ":";
      for (std::size_t k = 0; k < e.values.size(); ++k) out << " " << e.param_names[k] << " = " << e.values[k];
      out << "\n";
    }
    out << "\n effect               probability  held-out chi2\n";
    for (const auto& c : r.candidates) {
      char line[128];
      std::snprintf(line, sizeof line, " %-20s %11.3f  %13.3g\n", c.effect.c_str(), c.probability, c.held_out_chi2);
      out << line;
    }
    for (const auto& f : r.failed_fits) out << " fit failed: " << f.hypothesis << ": " << f.error << "\n";
    out << "\nheld-out chi2: " << r.held_out_chi2.before << " -> " << r.held_out_chi2.after << "\n";
    if (r.flutter_before.found && r.flutter_after.found)
      out << "flutter: " << r.flutter_before.speed_m_s << " m/s -> " << r.flutter_after.speed_m_s << " m/s\n";
    if (!r.flutter_before.error.empty()) out << "flutter before failed: " << r.flutter_before.error << "\n";
    if (!r.flutter_after.error.empty()) out << "flutter after failed: " << r.flutter_after.error << "\n";
  }
  return Status::Ok();
}

}  // namespace aeromu::cli
