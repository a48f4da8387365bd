#include "core/diagnosis/mu_localisation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/diagnosis/where.h"

namespace aeromu::diagnosis {

std::vector<UncertaintyGroup> UncertaintyGroups(const aeroelastic::AeroelasticSystem& system, int num_terms) {
  const int M = system.num_modes();
  const bool per_coefficient = static_cast<bool>(system.decomposition);
  const int terms = per_coefficient ? std::max(1, std::min(3, num_terms)) : 1;
  const auto structure = per_coefficient ? robust::UncertaintyStructure::kPerCoefficient
                                         : robust::UncertaintyStructure::kModalParticipation;
  const std::string term_spec = terms == 1 ? "1" : "1-" + std::to_string(terms);
  std::vector<UncertaintyGroup> groups;
  UncertaintyGroup all;
  all.group = "all";
  all.model.structure = structure;
  for (int m = 0; m <= M; ++m) {
    UncertaintyGroup g;
    const std::string mode = m == M ? "flap" : std::to_string(m + 1);
    g.group = m == M ? "flap" : "mode " + mode;
    g.uncertainty = mode + ":" + term_spec;
    g.model.structure = structure;
    for (int n = 0; n < terms; ++n) g.model.coefficients.push_back({m, n, 1.0});
    all.model.coefficients.insert(all.model.coefficients.end(), g.model.coefficients.begin(),
                                  g.model.coefficients.end());
    all.uncertainty += (all.uncertainty.empty() ? "" : ",") + g.uncertainty;
    groups.push_back(std::move(g));
  }
  groups.push_back(std::move(all));
  return groups;
}

std::vector<robust::MeasuredFrf> LocalisationPoints(const DataSet& d, const std::vector<std::complex<double>>& exact,
                                                    const std::vector<std::complex<double>>& windowed,
                                                    int per_cell) {
  const std::vector<double> edges = BandEdges(d);
  // (speed, row, band) -> (|z|^2, i)
  std::map<std::tuple<int, int, int>, std::vector<std::pair<double, std::size_t>>> cells;
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const DataPoint& p = d.points[i];
    if (!(p.sigma > 0.0)) continue;
    const double f = d.frequency_hz[p.speed][p.line];
    const auto band = std::upper_bound(edges.begin(), edges.end(), f) - edges.begin();
    cells[{p.speed, p.sensor_row, static_cast<int>(band)}].push_back(
        {std::norm(p.g - windowed[i]) / (p.sigma * p.sigma), i});
  }
  std::vector<robust::MeasuredFrf> out;
  for (auto& [key, v] : cells) {
    const std::size_t n = std::min<std::size_t>(std::max(per_cell, 0), v.size());
    std::partial_sort(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n), v.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t i = v[j].second;
      const DataPoint& p = d.points[i];
      // At an antiresonance of the windowed model the bias ratio is meaningless: the data as they are.
      const bool ratio_ok = std::abs(windowed[i]) > 1e-9 * std::abs(exact[i]) && std::abs(windowed[i]) > 0.0;
      const std::complex<double> g = ratio_ok ? p.g * exact[i] / windowed[i] : p.g;
      out.push_back({d.speeds_m_s[p.speed], d.frequency_hz[p.speed][p.line], p.sensor_row, g, p.coherence});
    }
  }
  return out;
}

robust::MuValOptions LocalisationOptions(int averages, int candidate_points) {
  robust::MuValOptions mo;
  if (averages > 0) {
    mo.noise.model = robust::NoiseModel::kCoherence;
    mo.noise.averages = averages;
    mo.num_points_total = candidate_points;
  }
  return mo;
}

MuValGroup TestGroup(const aeroelastic::AeroelasticSystem& system, const UncertaintyGroup& group,
                     const std::vector<robust::MeasuredFrf>& points, const robust::MuValOptions& options) {
  MuValGroup out;
  out.group = group.group;
  out.uncertainty = group.uncertainty;
  if (points.empty()) {
    out.error = "no measured point";
    return out;
  }
  const StatusOr<robust::MuValResult> r = robust::ComputeMuVal(system, group.model, points, options);
  if (!r.ok()) {
    out.error = std::string(r.status().message());
    return out;
  }
  out.alpha_required = r->alpha_required;
  out.alpha_required_lower_bound = r->alpha_required_lower_bound;
  if (r->critical_point >= 0 && r->critical_point < static_cast<int>(points.size())) {
    const robust::MeasuredFrf& c = points[static_cast<std::size_t>(r->critical_point)];
    out.critical_speed_m_s = c.speed_m_s;
    out.critical_frequency_hz = c.frequency_hz;
    out.critical_sensor_row = c.sensor_row;
  }
  return out;
}

}  // namespace aeromu::diagnosis
