#include "core/robust/uncertainty_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace aeromu::robust {

double UncertaintyModel::AlphaAt(double k) const {
  if (alpha_table.empty()) return alpha;
  if (k <= alpha_table.front().first) return alpha_table.front().second;
  if (k >= alpha_table.back().first) return alpha_table.back().second;
  const auto hi = std::lower_bound(alpha_table.begin(), alpha_table.end(), std::make_pair(k, -1e300));
  const auto lo = hi - 1;
  const double t = (k - lo->first) / (hi->first - lo->first);
  return lo->second + t * (hi->second - lo->second);
}

UncertaintyModel UncertaintyModel::Paper(int num_modes, int num_terms) {
  UncertaintyModel u;
  const int modes = std::min(3, num_modes), terms = std::min(3, num_terms);
  for (int m = 0; m < modes; ++m)
    for (int n = 0; n < terms; ++n) u.coefficients.push_back({m, n, 1.0});
  for (int n = 0; n < terms; ++n) u.coefficients.push_back({num_modes, n, 1.0});
  return u;
}

UncertaintyModel UncertaintyModel::All(int num_modes, int num_terms) {
  UncertaintyModel u;
  for (int m = 0; m <= num_modes; ++m)
    for (int n = 0; n < num_terms; ++n) u.coefficients.push_back({m, n, 1.0});
  return u;
}

int UncertaintyModel::num_parameters() const {
  if (structure == UncertaintyStructure::kPerCoefficient) return static_cast<int>(coefficients.size());
  std::vector<int> modes;
  for (const auto& c : coefficients)
    if (std::find(modes.begin(), modes.end(), c.m) == modes.end()) modes.push_back(c.m);
  return static_cast<int>(modes.size());
}

int UncertaintyModel::ParameterOf(int c) const {
  if (structure == UncertaintyStructure::kPerCoefficient) return c;
  // Modes numbered in order of first appearance.
  std::vector<int> modes;
  for (int i = 0; i <= c; ++i)
    if (std::find(modes.begin(), modes.end(), coefficients[i].m) == modes.end())
      modes.push_back(coefficients[i].m);
  return static_cast<int>(std::find(modes.begin(), modes.end(), coefficients[c].m) - modes.begin());
}

Status UncertaintyModel::Validate(int num_modes, int num_terms) const {
  if (coefficients.empty()) return InvalidArgument("uncertainty: no coefficient selected");
  if (alpha_table.empty() && !(std::isfinite(alpha) && alpha > 0.0))
    return InvalidArgument("alpha = " + std::to_string(alpha) + ": must be > 0");
  for (std::size_t i = 0; i < alpha_table.size(); ++i) {
    const auto [k, a] = alpha_table[i];
    if (!(std::isfinite(k) && k >= 0.0 && std::isfinite(a) && a > 0.0) ||
        (i > 0 && !(k > alpha_table[i - 1].first)))
      return InvalidArgument("alpha_table[" + std::to_string(i) + "]: need k >= 0 ascending, alpha > 0");
  }
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    const auto& c = coefficients[i];
    std::ostringstream name;
    name << "uncertainty.coefficients[" << i << "] (mode " << c.m + 1 << ", term " << c.n + 1 << ")";
    if (c.m < 0 || c.m > num_modes)
      return InvalidArgument(name.str() + ": mode must be in 1.." + std::to_string(num_modes) + " or the flap");
    if (c.n < 0 || c.n >= num_terms)
      return InvalidArgument(name.str() + ": term must be in 1.." + std::to_string(num_terms));
    if (!(std::isfinite(c.weight) && c.weight > 0.0 && c.weight <= 1.0))
      return InvalidArgument(name.str() + ": weight " + std::to_string(c.weight) + " must be in (0, 1]");
    for (std::size_t j = 0; j < i; ++j)
      if (coefficients[j].m == c.m && coefficients[j].n == c.n)
        return InvalidArgument(name.str() + ": selected twice");
  }
  return Status::Ok();
}

StatusOr<UncertaintyModel> ParseUncertainty(const std::string& spec, int num_modes, int num_terms) {
  if (spec.empty() || spec == "paper") return UncertaintyModel::Paper(num_modes, num_terms);
  if (spec == "all") return UncertaintyModel::All(num_modes, num_terms);
  UncertaintyModel u;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      return InvalidArgument("--uncertain \"" + item + "\": expected MODE:TERMS, e.g. 1:1-3 or flap:1-3");
    const std::string mode = item.substr(0, colon), terms = item.substr(colon + 1);
    int m = 0;
    if (mode == "flap") {
      m = num_modes;
    } else {
      char* end = nullptr;
      const long v = std::strtol(mode.c_str(), &end, 10);
      if (mode.empty() || *end != '\0' || v < 1 || v > num_modes)
        return InvalidArgument("--uncertain \"" + item + "\": mode must be 1.." + std::to_string(num_modes) +
                               " or flap");
      m = static_cast<int>(v) - 1;
    }
    int n0 = 1, n1 = num_terms;
    if (terms != "*") {
      const auto dash = terms.find('-');
      char* end = nullptr;
      n0 = static_cast<int>(std::strtol(terms.c_str(), &end, 10));
      n1 = n0;
      if (dash != std::string::npos) n1 = static_cast<int>(std::strtol(terms.c_str() + dash + 1, &end, 10));
      if (terms.empty() || *end != '\0' || n0 < 1 || n1 < n0 || n1 > num_terms)
        return InvalidArgument("--uncertain \"" + item + "\": terms must be within 1-" + std::to_string(num_terms));
    }
    for (int n = n0; n <= n1; ++n) u.coefficients.push_back({m, n - 1, 1.0});
  }
  AEROMU_RETURN_IF_ERROR(u.Validate(num_modes, num_terms));
  return u;
}

}  // namespace aeromu::robust
