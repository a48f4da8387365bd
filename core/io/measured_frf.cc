#include "core/io/measured_frf.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace aeromu::io {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) f.push_back(Trim(item));
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

}  // namespace

StatusOr<std::vector<MeasuredFrfRow>> ParseMeasuredFrf(const std::string& csv, const std::string& source) {
  std::stringstream in(csv);
  std::string line;
  int line_no = 0;
  std::vector<MeasuredFrfRow> rows;
  const char* names[] = {"speed_m_s", "frequency_hz", "sensor", "re", "im"};
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = SplitCsv(t);
    const std::string where = source + ":" + std::to_string(line_no);
    if (!header) {
      if (f.size() != 5)
        return InvalidArgument(where + ": header must be speed_m_s,frequency_hz,sensor,re,im");
      for (int c = 0; c < 5; ++c)
        if (f[c] != names[c])
          return InvalidArgument(where + ": header column " + std::to_string(c + 1) + " is \"" + f[c] +
                                 "\", expected \"" + names[c] + "\"");
      header = true;
      continue;
    }
    if (f.size() != 5)
      return InvalidArgument(where + ": " + std::to_string(f.size()) + " columns, expected 5");
    MeasuredFrfRow r;
    double* targets[] = {&r.speed_m_s, &r.frequency_hz, nullptr, &r.re, &r.im};
    for (int c = 0; c < 5; ++c) {
      if (c == 2) {
        if (f[c].empty()) return InvalidArgument(where + ": sensor is empty");
        r.sensor = f[c];
        continue;
      }
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f[c].c_str(), &end);
      if (f[c].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        return InvalidArgument(where + ": " + names[c] + " = \"" + f[c] + "\": not a finite number");
      *targets[c] = v;
    }
    if (!(r.speed_m_s > 0.0)) return InvalidArgument(where + ": speed_m_s = " + f[0] + ": must be > 0");
    if (!(r.frequency_hz > 0.0)) return InvalidArgument(where + ": frequency_hz = " + f[1] + ": must be > 0");
    rows.push_back(std::move(r));
  }
  if (!header) return InvalidArgument(source + ": empty file (no header line)");
  if (rows.empty()) return InvalidArgument(source + ": no data rows");
  return rows;
}

std::string FormatMeasuredFrf(const std::vector<MeasuredFrfRow>& rows) {
  std::string out = "speed_m_s,frequency_hz,sensor,re,im\n";
  char buf[160];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,", r.speed_m_s, r.frequency_hz);
    out += buf;
    out += r.sensor;
    std::snprintf(buf, sizeof buf, ",%.17g,%.17g\n", r.re, r.im);
    out += buf;
  }
  return out;
}

}  // namespace aeromu::io
