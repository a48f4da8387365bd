#include "client/cli/tables.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace aeromu::cli {
namespace {

std::string F(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A JSON number, or "inf" where the result held a non-finite value (JSON null,
// e.g. alpha_required when no perturbation explains a point), in the same width.
std::string F(const char* fmt, const nlohmann::json& v) {
  if (v.is_number()) return F(fmt, v.get<double>());
  // "  %14.5f" -> "  %14s": keep text, flags and width; drop precision and type.
  char text_fmt[64];
  std::size_t n = 0;
  const char* c = fmt;
  while (*c && *c != '%' && n < 40) text_fmt[n++] = *c++;
  if (*c == '%') text_fmt[n++] = *c++;
  while (*c && std::strchr("-+ #0123456789", *c) && n < 60) text_fmt[n++] = *c++;
  while (*c && std::strchr(".0123456789", *c)) ++c;
  if (*c) ++c;  // the conversion letter
  text_fmt[n++] = 's';
  text_fmt[n] = '\0';
  char buf[96];
  std::snprintf(buf, sizeof buf, text_fmt, "inf");
  return std::string(buf) + c;
}

std::string I(const char* fmt, int v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string G(double v) { return F("%.5g", v); }
std::string G(const nlohmann::json& v) { return F("%.5g", v); }


// alpha (a constant or alpha(k)), the coefficients and the theory of a robust result.
void PrintUncertainty(const nlohmann::json& u, std::ostream& os) {
  os << "uncertainty: ";
  if (u.contains("alpha_table")) {
    const auto& t = u["alpha_table"];
    os << "alpha(k) table of " << t["k"].size() << " nodes (k " << G(t["k"].front().get<double>()) << ".."
       << G(t["k"].back().get<double>()) << ", alpha up to " << G(u["alpha"]) << ")";
  } else {
    os << "alpha = " << G(u["alpha"]);
  }
  bool unit = true;
  for (const auto& c : u["coefficients"]) unit = unit && c["weight"].get<double>() == 1.0;
  os << ", " << u["coefficients"].size() << " uncertain coefficients (" << u["structure"].get<std::string>()
     << (unit ? ", w_mn = 1" : ", weighted") << "), theory " << u["theory"].get<std::string>() << ", realisation "
     << u["realisation"].get<std::string>() << "\n";
  if (u.contains("validated_model_hash"))
    os << "uncertainty validated on model " << u["validated_model_hash"].get<std::string>() << "\n";
}

std::string ModeName(const nlohmann::json& mode) {
  return mode.is_string() ? mode.get<std::string>() : "mode " + std::to_string(mode.get<int>());
}

void PrintMuval(const nlohmann::json& r, std::ostream& os) {
  const auto& v = r["validation"];
  const bool noisy = v["noise"] != "none";
  if (noisy)
    os << "noise block: coherence model, N = " << v["averages"].get<int>() << " averages, confidence "
       << G(v["confidence"]) << " for all " << v["points"].get<std::uint64_t>()
       << " points together (each point's bound at probability " << F("%.6g", v["point_probability"])
       << ")\n";
  else
    os << "noise block: none (the data taken as exact, Eq. (13))\n";
  if (v["band_hz"].is_array())
    os << "band: " << G(v["band_hz"][0]) << " to " << G(v["band_hz"][1]) << " Hz\n";
  // The points that need the most uncertainty first.
  std::vector<std::pair<double, int>> order;
  const auto& pts = r["points"];
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const auto& a = pts[i]["alpha_required"];
    order.push_back({a.is_number() ? -a.get<double>() : -1e300, i});
  }
  std::stable_sort(order.begin(), order.end());
  const int shown = std::min<int>(10, static_cast<int>(order.size()));
  os << "point  speed [m/s]  f [Hz]   sensor  k        mu_val lower   upper   alpha req.";
  if (noisy) os << "  no noise    gamma^2  |noise|/bound";
  os << "   (" << shown << " largest of " << order.size() << ")\n";
  for (int q = 0; q < shown; ++q) {
    const auto& p = pts[order[q].second];
    os << I("%5d", order[q].second) << F("  %11.3f", p["speed_m_s"])
       << F("  %7.3f", p["frequency_hz"]) << "  " << p["sensor"].get<std::string>()
       << F("  %7.4f", p["k"]) << "  " << F("%12.5g", p["lower"]) << "  " << F("%9.5g", p["upper"])
       << "  " << F("%10.5g", p["alpha_required"]);
    if (noisy) {
      const auto& n = p["validating_noise"];
      const double bound = p["noise_bound"].is_number() ? p["noise_bound"].get<double>() : 0.0;
      const double frac = bound > 0.0 ? std::hypot(n[0].get<double>(), n[1].get<double>()) / bound : 0.0;
      os << "  " << F("%9.5g", p["alpha_required_noise_free"]) << F("  %7.4f", p["coherence"])
         << F("  %8.3f", frac) << (p["noise_explains"].get<bool>() ? " (noise alone)" : "");
    }
    os << "\n";
  }
  if (r["min_mu_val"].is_number())
    os << "min mu_val = " << G(r["min_mu_val"]) << "\n";
  if (noisy) {
    os << "alpha required without the noise block: " << G(r["alpha_required_noise_free"]) << "\n";
    os << "alpha required with the noise block:    " << G(r["alpha_required"]) << " (no alpha below "
       << G(r["alpha_required_lower_bound"]) << " validates all points; " << r["points_noise_explains"].get<int>()
       << " points explained by the noise alone)\n";
  } else {
    os << "alpha required = " << G(r["alpha_required"]) << " (no alpha below " << G(r["alpha_required_lower_bound"])
       << " validates all points)\n";
  }
  if (r.contains("critical_point")) {
    const auto& p = pts[r["critical_point"].get<int>()];
    os << "set by point " << r["critical_point"].get<int>() << " (" << G(p["speed_m_s"]) << " m/s, "
       << G(p["frequency_hz"]) << " Hz, " << p["sensor"].get<std::string>() << ", k = "
       << G(p["k"]) << "): validating perturbation, aerodynamic part alpha = "
       << G(p["alpha_required"]);
    if (noisy) {
      const auto& n = p["validating_noise"];
      os << ", noise part |n| = " << G(std::hypot(n[0].get<double>(), n[1].get<double>())) << " m/rad of its bound "
         << G(p["noise_bound"]) << " m/rad";
    }
    os << "\n";
  }
  if (r["alpha_envelope"].is_object()) {
    const auto& e = r["alpha_envelope"];
    os << "alpha(k), upper envelope over speeds and sensors (" << e["intervals"].get<int>() << " intervals):\n  k     ";
    for (const auto& k : e["k"]) os << F(" %8.4f", k);
    os << "\n  alpha ";
    for (const auto& a : e["alpha"]) os << F(" %8.4f", a);
    os << "\n";
  }
  if (r.contains("weights")) {
    const auto& w = r["weights"];
    os << "estimated weights w_mn (" << w["grouping"].get<std::string>() << " groups):\n"
       << "  group              upper limit  lower limit  separated  w\n";
    for (const auto& g : w["groups"]) {
      std::string name = ModeName(g["mode"]);
      if (g["term"].is_number()) name += " term " + std::to_string(g["term"].get<int>());
      os << "  " << name << std::string(name.size() < 19 ? 19 - name.size() : 1, ' ') << F("%11.4g", g["upper_limit"])
         << "  " << F("%11.4g", g["lower_limit"]) << "  " << (g["separated"].get<bool>() ? "yes      " : "no       ")
         << F("  %.4g", g["weight"]) << "\n";
    }
    for (const auto& i : w["intervals"])
      os << "  fit over k " << G(i["k_lo"]) << ".." << G(i["k_hi"]) << ": "
         << i["points"].get<int>() << " points, chi2 " << G(i["chi2"]) << ", Birge ratio " << G(i["birge"])
         << " (above 1: a misfit the selected coefficients cannot represent widens the limits)\n";
    os << "  " << w["statement"].get<std::string>() << "\n";
  }
  if (r["validated_uncertainty"].is_object()) {
    const auto& u = r["validated_uncertainty"];
    os << "validated uncertainty: alpha = " << G(u["alpha"]);
    if (u.contains("alpha_table")) os << ", or alpha(k) from the " << u["alpha_table"]["k"].size() << "-node table";
    os << " (--write-uncertainty writes it)\n";
  } else if (r.contains("validated_uncertainty_note")) {
    os << "validated uncertainty: none, " << r["validated_uncertainty_note"].get<std::string>() << "\n";
  }
}

}  // namespace

void PrintTable(jobs::JobKind kind, const nlohmann::json& r, std::ostream& os) {
  using jobs::JobKind;
  if (r.contains("model")) os << "model: " << r["model"].get<std::string>() << "\n";
  if (r.contains("theory")) os << "theory: " << r["theory"].get<std::string>() << "\n";
  if (r.contains("uncertainty") && r["uncertainty"].is_object() && r["uncertainty"].value("method_independent", false))
    os << "uncertainty: " << r["uncertainty"]["note"].get<std::string>() << "\n";
  switch (kind) {
    case JobKind::kModes:
      os << "mode  frequency [Hz]  omega [rad/s]\n";
      for (const auto& m : r["modes"])
        os << I("%4d", m["index"].get<int>()) << F("  %14.5f", m["frequency_hz"])
           << F("  %13.4f", m["omega_rad_s"]) << "\n";
      break;
    case JobKind::kFlutter: {
      if (r["flutter"].empty()) os << "no crossing of Re p = 0 in the speed range\n";
      else os << "speed [m/s]  frequency [Hz]  branch  kind\n";
      for (const auto& c : r["flutter"])
        os << F("%11.4f", c["speed_m_s"]) << F("  %14.4f", c["frequency_hz"])
           << I("  %6d", c["branch"].get<int>()) << "  " << c["kind"].get<std::string>()
           << (c["divergence"].get<bool>() ? " (divergence)" : "") << "\n";
      if (r["divergence_speed_m_s"].is_number())
        os << "static divergence: " << F("%.4f", r["divergence_speed_m_s"]) << " m/s\n";
      const auto& s = r["summary"];
      os << "p-k: " << s["eigen_solves"] << " eigen solves, " << s["step_refinements"]
         << " step refinements, " << s["unconverged_points"] << " unconverged points, "
         << s["reassignments"] << " re-assignments\n";
      break;
    }
    case JobKind::kFrf:
      os << "speed: " << r["speed_m_s"].get<double>() << " m/s\n";
      for (const auto& s : r["sensors"]) {
        os << "sensor " << s["name"].get<std::string>()
           << "\n  f [Hz]       |y/delta| [m/rad]   phase [deg]\n";
        for (const auto& p : s["points"]) {
          const double re = p["re"].get<double>(), im = p["im"].get<double>();
          os << F("  %-11.4f", p["frequency_hz"]) << F("  %-18.6e", std::hypot(re, im))
             << F("  %9.3f", std::atan2(im, re) * 180.0 / std::numbers::pi) << "\n";
        }
      }
      break;
    case JobKind::kDiagnose:  // its own table: client/cli/diagnose_command.cc
      break;
    case JobKind::kMu:
      os << "mu upper bound " << F("%.6g", r["upper"]) << ", lower bound "
         << F("%.6g", r["lower"]) << "\n";
      break;
    case JobKind::kMuval:
      PrintUncertainty(r["uncertainty"], os);
      PrintMuval(r, os);
      break;
    case JobKind::kRobust: {
      PrintUncertainty(r["uncertainty"], os);
      auto speed = [&](const char* key) {
        return r[key].is_number() ? F("%.4f m/s", r[key]) : std::string("none in range");
      };
      // A bound already >= 1 at the first speed: the robust speed lies below the range (below_range).
      const nlohmann::json first = r["sweep"].empty() ? nlohmann::json::object() : r["sweep"].front();
      auto robust = [&](const char* key, const char* bound) {
        const bool at_least_one = first.contains(bound) && (first[bound].is_null() ||  // null: an infinite bound
                                                            first[bound].get<double>() >= 1.0);
        if (r[key].is_number() || !at_least_one)
          return speed(key);
        return "below the range (sup mu_RS >= 1 already at " + G(first["speed_m_s"]) + " m/s)";
      };
      os << "nominal flutter speed:                " << speed("nominal_flutter_speed_m_s") << "\n";
      os << "robust flutter speed (mu upper bound): " << robust("robust_flutter_speed_m_s", "upper");
      if (r["frequency_hz"].is_number()) os << F(" at %.4f Hz", r["frequency_hz"]);
      os << "\nrobust flutter speed (mu lower bound): " << robust("robust_flutter_speed_lower_bound_m_s", "lower")
         << "\n";
      os << r["mu_evaluations"].get<int>() << " mu evaluations\n";
      break;
    }
    case JobKind::kMurs:
      PrintUncertainty(r["uncertainty"], os);
      os << "speed [m/s]  f [Hz]   mu_RS upper   lower\n";
      for (const auto& p : r["points"])
        os << F("%11.3f", p["speed_m_s"]) << F("  %7.3f", p["frequency_hz"])
           << F("  %11.5g", p["upper"]) << F("  %9.5g", p["lower"]) << "\n";
      break;
    default:
      os << r.dump(2) << "\n";
  }
}

}  // namespace aeromu::cli
