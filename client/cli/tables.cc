#include "client/cli/tables.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace aeromu::cli {
namespace {

std::string F(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string I(const char* fmt, int v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

void PrintTable(jobs::JobKind kind, const nlohmann::json& r, std::ostream& os) {
  using jobs::JobKind;
  if (r.contains("model")) os << "model: " << r["model"].get<std::string>() << "\n";
  if (r.contains("theory")) os << "theory: " << r["theory"].get<std::string>() << "\n";
  switch (kind) {
    case JobKind::kModes:
      os << "mode  frequency [Hz]  omega [rad/s]\n";
      for (const auto& m : r["modes"])
        os << I("%4d", m["index"].get<int>()) << F("  %14.5f", m["frequency_hz"].get<double>())
           << F("  %13.4f", m["omega_rad_s"].get<double>()) << "\n";
      break;
    case JobKind::kFlutter: {
      if (r["flutter"].empty()) os << "no crossing of Re p = 0 in the speed range\n";
      else os << "speed [m/s]  frequency [Hz]  branch  kind\n";
      for (const auto& c : r["flutter"])
        os << F("%11.4f", c["speed_m_s"].get<double>()) << F("  %14.4f", c["frequency_hz"].get<double>())
           << I("  %6d", c["branch"].get<int>()) << "  " << c["kind"].get<std::string>()
           << (c["divergence"].get<bool>() ? " (divergence)" : "") << "\n";
      if (r["divergence_speed_m_s"].is_number())
        os << "static divergence: " << F("%.4f", r["divergence_speed_m_s"].get<double>()) << " m/s\n";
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
          os << F("  %-11.4f", p["frequency_hz"].get<double>()) << F("  %-18.6e", std::hypot(re, im))
             << F("  %9.3f", std::atan2(im, re) * 180.0 / std::numbers::pi) << "\n";
        }
      }
      break;
    default:
      os << r.dump(2) << "\n";
  }
}

}  // namespace aeromu::cli
