#include "client/cli/diagnose_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "client/figures/figure.h"
#include "client/figures/figure_writer.h"

namespace aeromu::cli {

namespace fs = std::filesystem;
using figures::Figure;
using figures::Panel;
using figures::Series;

Status CheckReportDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) return InvalidArgument("--report " + dir + ": cannot create the directory");
  std::ofstream probe(fs::path(dir) / "report.md");
  if (!probe) return InvalidArgument("--report " + dir + ": cannot write report.md");
  return Status::Ok();
}

namespace {

double Db(std::complex<double> v) { return 20.0 * std::log10(std::abs(v)); }
double Deg(std::complex<double> v) { return std::arg(v) * 180.0 / std::numbers::pi; }

Figure ResidualMaps(const diagnosis::DiagnosisResult& r) {
  const auto& d = r.data;
  Figure f;
  f.title = "Normalised residual |z|^{2} of the nominal model over frequency and airspeed";
  std::set<double> lines;
  for (const auto& l : d.frequency_hz) lines.insert(l.begin(), l.end());
  const std::vector<double> x(lines.begin(), lines.end());
  for (int row : d.sensor_rows) {
    Panel p;
    p.title = "sensor " + d.sensor_names[row];
    p.x.label = "Frequency [Hz]";
    p.y.label = "Airspeed [m/s]";
    figures::HeatMap h;
    h.x = x;
    h.y = d.speeds_m_s;
    h.z.assign(x.size() * d.speeds_m_s.size(), std::nan(""));
    h.label = "|z|^{2}";
    h.log = true;
    for (std::size_t i = 0; i < d.points.size(); ++i) {
      const auto& pt = d.points[i];
      if (pt.sensor_row != row) continue;
      const auto ix = std::lower_bound(x.begin(), x.end(), d.frequency_hz[pt.speed][pt.line]) - x.begin();
      h.z[pt.speed * x.size() + ix] = std::max(1e-3, std::norm(pt.g - r.fit_before[i]) / (pt.sigma * pt.sigma));
    }
    p.heat = h;
    p.legend = figures::LegendPosition::kNone;
    f.panels.push_back(p);
  }
  return f;
}

Figure Bode(const diagnosis::DiagnosisResult& r, int speed) {
  const auto& d = r.data;
  Figure f;
  std::ostringstream t;
  t << "u = " << d.speeds_m_s[speed] << " m/s" << (d.held_out[speed] ? " (held out)" : "")
    << ": measured (markers), nominal (dashed), updated (solid)";
  f.title = t.str();
  Panel mag, ph;
  mag.x.label = ph.x.label = "Frequency [Hz]";
  mag.y.label = "|y/delta_{cmd}| [dB re 1 m/rad]";
  ph.y.label = "Phase [deg]";
  int color = 0;
  for (int row : d.sensor_rows) {
    Series sd, sb, sa, pd, pb, pa;
    sd.label = d.sensor_names[row];
    sd.line = pd.line = figures::Line::kNone;
    sd.marker = pd.marker = figures::Marker::kOpenCircle;
    sb.line = pb.line = figures::Line::kDashed;
    for (Series* s : {&sd, &sb, &sa, &pd, &pb, &pa}) s->color = color;
    for (std::size_t i = 0; i < d.points.size(); ++i) {
      const auto& pt = d.points[i];
      if (pt.speed != speed || pt.sensor_row != row) continue;
      const double fr = d.frequency_hz[speed][pt.line];
      for (Series* s : {&sd, &sb, &sa, &pd, &pb, &pa}) s->x.push_back(fr);
      sd.y.push_back(Db(pt.g));
      sb.y.push_back(Db(r.model_before[i]));
      sa.y.push_back(Db(r.model_after[i]));
      pd.y.push_back(Deg(pt.g));
      pb.y.push_back(Deg(r.model_before[i]));
      pa.y.push_back(Deg(r.model_after[i]));
    }
    for (Series* s : {&sd, &sb, &sa}) mag.series.push_back(*s);
    for (Series* s : {&pd, &pb, &pa}) ph.series.push_back(*s);
    ++color;
  }
  ph.legend = figures::LegendPosition::kNone;
  f.panels = {mag, ph};
  return f;
}

Figure Poles(const diagnosis::DiagnosisResult& r) {
  Figure f;
  f.title = "Pole migration: model p-k (line) and measured peaks (markers)";
  Panel pf, pz;
  pf.x.label = pz.x.label = "Airspeed [m/s]";
  pf.y.label = "Frequency [Hz]";
  pz.y.label = "Damping ratio";
  std::map<int, std::pair<Series, Series>> fm, zm;
  for (const auto& p : r.poles) {
    auto& a = fm[p.mode];
    auto& b = zm[p.mode];
    a.first.label = "mode " + std::to_string(p.mode);
    a.first.color = a.second.color = b.first.color = b.second.color = p.mode - 1;
    a.second.line = b.second.line = figures::Line::kNone;
    a.second.marker = b.second.marker = figures::Marker::kDiamond;
    a.first.x.push_back(p.speed_m_s);
    a.first.y.push_back(p.model_hz);
    a.second.x.push_back(p.speed_m_s);
    a.second.y.push_back(p.data_hz);
    b.first.x.push_back(p.speed_m_s);
    b.first.y.push_back(p.model_damping);
    b.second.x.push_back(p.speed_m_s);
    b.second.y.push_back(p.data_damping);
  }
  for (auto& [m, s] : fm) {
    pf.series.push_back(s.first);
    pf.series.push_back(s.second);
  }
  for (auto& [m, s] : zm) {
    pz.series.push_back(s.first);
    pz.series.push_back(s.second);
  }
  pz.legend = figures::LegendPosition::kNone;
  f.panels = {pf, pz};
  return f;
}

// The required common correction (weighted mean of g_data / g_model over the
// outputs) per speed against k and against omega.
Figure Correction(const diagnosis::DiagnosisResult& r, bool in_k) {
  const auto& d = r.data;
  Figure f;
  f.title = std::string("Required correction g_{data}/g_{model} (mean over outputs) vs ") +
            (in_k ? "reduced frequency k" : "frequency");
  Panel mag, ph;
  mag.x.label = ph.x.label = in_k ? "Reduced frequency k = omega b / u" : "Frequency [Hz]";
  mag.y.label = "|R| [dB]";
  ph.y.label = "arg R [deg]";
  std::map<std::pair<int, int>, std::pair<std::complex<double>, double>> acc;
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const auto& pt = d.points[i];
    const double w = std::norm(r.fit_before[i]) / (pt.sigma * pt.sigma);
    auto& a = acc[{pt.speed, pt.line}];
    a.first += w * pt.g / r.fit_before[i];
    a.second += w;
  }
  for (int s = 0; s < d.num_speeds(); ++s) {
    Series sm, sp;
    std::ostringstream l;
    l << d.speeds_m_s[s] << " m/s";
    sm.label = l.str();
    sm.color = sp.color = s;
    for (std::size_t line = 0; line < d.frequency_hz[s].size(); ++line) {
      const auto it = acc.find({s, static_cast<int>(line)});
      if (it == acc.end()) continue;
      const std::complex<double> R = it->second.first / it->second.second;
      const double omega = 2 * std::numbers::pi * d.frequency_hz[s][line];
      const double x = in_k ? omega * r.b_ref / d.speeds_m_s[s] : d.frequency_hz[s][line];
      sm.x.push_back(x);
      sp.x.push_back(x);
      sm.y.push_back(Db(R));
      sp.y.push_back(Deg(R));
    }
    mag.series.push_back(sm);
    ph.series.push_back(sp);
  }
  ph.legend = figures::LegendPosition::kNone;
  f.panels = {mag, ph};
  return f;
}

}  // namespace

Status WriteReport(const std::string& dir, const diagnosis::DiagnosisResult& r, const nlohmann::json& j) {
  const fs::path root(dir);
  std::vector<std::pair<std::string, Figure>> figs = {{"residual_map.svg", ResidualMaps(r)},
                                                      {"poles.svg", Poles(r)},
                                                      {"correction_vs_k.svg", Correction(r, true)},
                                                      {"correction_vs_omega.svg", Correction(r, false)}};
  for (int s = 0; s < r.data.num_speeds(); ++s) {
    std::ostringstream n;
    n << "bode_" << r.data.speeds_m_s[s] << "ms.svg";
    figs.push_back({n.str(), Bode(r, s)});
  }
  for (const auto& [name, fig] : figs) AEROMU_RETURN_IF_ERROR(figures::WriteFigure(fig, (root / name).string()));
  std::ofstream md(root / "report.md");
  md << "# Gap diagnosis: " << r.model_name << " (" << r.theory << ")\n\n";
  md << "Selected explanation: **";
  for (std::size_t i = 0; i < r.effects.size(); ++i) md << (i ? " + " : "") << r.effects[i];
  md << "**";
  if (r.partial_fix()) {
    md << "; the model is written with the best fix as a partial one:";
    for (const auto& e : r.written_effects) md << " " << e;
  }
  if (!r.confounded_with.empty()) {
    md << "; confounded with:";
    for (const auto& c : r.confounded_with) md << " " << c;
  }
  if (!r.written_parameters.empty()) {
    md << "\n\nThe written model's values (the selected fit's own):\n\n"
       << "| effect | parameter | value | 95 % interval |\n|---|---|---|---|\n";
    for (const auto& e : r.written_parameters)
      for (std::size_t k = 0; k < e.values.size(); ++k) {
        md << "| " << e.effect << " | " << e.param_names[k] << " | " << e.values[k] << " | ";
        if (k < e.intervals.size()) md << e.intervals[k].first << " – " << e.intervals[k].second;
        md << " |\n";
      }
  }
  md << "\n\n## Which\n\n| effect | probability | held-out chi2 | parameters (95 % interval) |\n|---|---|---|---|\n";
  for (const auto& c : r.candidates) {
    md << "| " << c.effect << " | " << c.probability << " | " << c.held_out_chi2 << " | ";
    for (std::size_t k = 0; k < c.param_names.size(); ++k) {
      md << c.param_names[k] << " = " << c.values[k];
      if (k < c.intervals.size()) md << " [" << c.intervals[k].first << ", " << c.intervals[k].second << "]";
      md << "; ";
    }
    md << " |\n";
  }
  if (!r.failed_fits.empty()) {
    md << "\nFits that failed (left out of the ranking):\n\n";
    for (const auto& f : r.failed_fits) md << "* " << f.hypothesis << ": " << f.error << "\n";
  }
  md << "\nEvidence for the best candidates:\n\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(3, r.candidates.size()); ++i) {
    md << "* **" << r.candidates[i].effect << "**: ";
    for (const auto& e : r.candidates[i].evidence) md << e << "; ";
    md << "\n";
  }
  md << "\n## How far (held-out speeds)\n\n| metric | before | after |\n|---|---|---|\n";
  md << "| chi2 (mean |dg|^2/sigma^2) | " << r.held_out_chi2.before << " | " << r.held_out_chi2.after << " |\n";
  md << "| magnitude error rms [dB] | " << r.magnitude_db_rms.before << " | " << r.magnitude_db_rms.after << " |\n";
  md << "| phase error rms [deg] | " << r.phase_deg_rms.before << " | " << r.phase_deg_rms.after << " |\n";
  md << "| 1 - FRAC | " << r.one_minus_frac.before << " | " << r.one_minus_frac.after << " |\n";
  if (r.flutter_before.found && r.flutter_after.found)
    md << "| flutter speed [m/s] | " << r.flutter_before.speed_m_s << " | " << r.flutter_after.speed_m_s << " |\n"
       << "| flutter frequency [Hz] | " << r.flutter_before.frequency_hz << " | " << r.flutter_after.frequency_hz << " |\n";
  if (r.alpha_required)
    md << "| alpha_required (Eq. (13)) | " << r.alpha_required->before << " | " << r.alpha_required->after << " |\n";
  if (r.measured_flutter)
    md << "\nMeasured flutter point: " << r.measured_flutter->speed_m_s << " m/s, " << r.measured_flutter->frequency_hz
       << " Hz.\n";
  const auto& s = r.signatures;
  md << "\n## Where\n\nSignatures of the required correction R = g_data / g_model: collapse in k "
     << s.k_collapse << ", in omega " << s.omega_collapse << "; common output factor " << s.common_output_factor
     << "; phase slope as a delay " << s.phase_linear_in_f_s * 1e3 << " ms; |R| rms " << s.magnitude_db_rms
     << " dB, arg R rms " << s.phase_deg_rms << " deg.\n\n";
  md << "![residual map](residual_map.svg)\n\n![poles](poles.svg)\n\n![correction vs k](correction_vs_k.svg)\n\n"
     << "![correction vs omega](correction_vs_omega.svg)\n\n";
  for (std::size_t i = 4; i < figs.size(); ++i) md << "![" << figs[i].first << "](" << figs[i].first << ")\n\n";
  md << "Cells with the largest chi2:\n\n| speed [m/s] | sensor | band [Hz] | chi2 | FRAC |\n|---|---|---|---|---|\n";
  std::vector<diagnosis::Cell> cells = r.cells;
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.chi2 > b.chi2; });
  for (std::size_t i = 0; i < std::min<std::size_t>(10, cells.size()); ++i)
    md << "| " << cells[i].speed_m_s << " | " << r.data.sensor_names[cells[i].sensor_row] << " | " << cells[i].f_lo_hz
       << "-" << cells[i].f_hi_hz << " | " << cells[i].chi2 << " | " << cells[i].frac << " |\n";
  if (!r.mu_val_groups.groups.empty()) {
    md << "\nmu_val per uncertainty-block group (Eq. (13), nominal model, " << r.mu_val_groups.points
       << " points: each speed x sensor x band's worst): the alpha one group alone needs; the smallest is where the "
          "aerodynamic model can absorb the gap, and none modest means the gap is not aerodynamic.\n\n"
          "| group | coefficients | alpha_required | critical point |\n|---|---|---|---|\n";
    for (const auto& g : r.mu_val_groups.groups) {
      md << "| " << g.group << " | " << g.uncertainty << " | " << g.alpha_required << " | ";
      if (!g.error.empty()) md << g.error;
      else if (g.critical_sensor_row >= 0)
        md << g.critical_speed_m_s << " m/s, " << g.critical_frequency_hz << " Hz, "
           << r.data.sensor_names[g.critical_sensor_row];
      md << " |\n";
    }
  }
  std::ofstream(root / "diagnosis.json") << j.dump(2) << "\n";
  if (!md) return Status(StatusCode::kInternal, "--report " + dir + ": writing report.md failed");
  return Status::Ok();
}

}  // namespace aeromu::cli
