#include "client/cli/ranges.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace aeromu::cli {
namespace {

StatusOr<double> ParseNumber(const std::string& s, const std::string& name) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    return InvalidArgument(name + " = \"" + s + "\": not a finite number");
  return v;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) parts.push_back(item);
  if (!s.empty() && s.back() == sep) parts.push_back("");
  return parts;
}

}  // namespace

StatusOr<std::vector<double>> ParseRange(const std::string& text, const std::string& name,
                                         std::size_t max_points) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    const std::vector<std::string> p = Split(text, ':');
    if (p.size() != 3)
      return InvalidArgument(name + " = \"" + text + "\": expected START:STOP:STEP");
    AEROMU_ASSIGN_OR_RETURN(const double start, ParseNumber(p[0], name));
    AEROMU_ASSIGN_OR_RETURN(const double stop, ParseNumber(p[1], name));
    AEROMU_ASSIGN_OR_RETURN(const double step, ParseNumber(p[2], name));
    if (!(step > 0.0)) return InvalidArgument(name + " = \"" + text + "\": STEP must be > 0");
    if (stop < start) return InvalidArgument(name + " = \"" + text + "\": STOP must be >= START");
    const double n = std::floor((stop - start) / step + 1e-9) + 1.0;
    if (n > static_cast<double>(max_points))
      return InvalidArgument(name + " = \"" + text + "\": " + std::to_string(static_cast<long long>(n)) +
                             " points exceed the limit of " + std::to_string(max_points));
    for (long long i = 0; i < static_cast<long long>(n); ++i) out.push_back(start + static_cast<double>(i) * step);
    return out;
  }
  for (const std::string& s : Split(text, ',')) {
    AEROMU_ASSIGN_OR_RETURN(const double v, ParseNumber(s, name));
    out.push_back(v);
    if (out.size() > max_points)
      return InvalidArgument(name + ": more than " + std::to_string(max_points) + " values");
  }
  return out;
}

}  // namespace aeromu::cli
