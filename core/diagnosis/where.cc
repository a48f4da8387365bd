#include "core/diagnosis/where.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/aeroelastic/pk_method.h"

namespace aeromu::diagnosis {

std::vector<double> BandEdges(const DataSet& data) {
  double lo = 1e300, hi = 0.0;
  for (const auto& f : data.frequency_hz) {
    lo = std::min(lo, f.front());
    hi = std::max(hi, f.back());
  }
  std::vector<double> e = {lo};
  for (double x : {2.0, 4.0, 6.0, 8.0, 11.0, 15.0, 20.0, 30.0, 50.0, 80.0, 120.0, 200.0, 300.0, 500.0})
    if (x > lo * 1.05 && x < hi * 0.95) e.push_back(x);
  e.push_back(hi * (1.0 + 1e-9));
  return e;
}

std::vector<Cell> ResidualCells(const DataSet& d, const std::vector<std::complex<double>>& m,
                                const std::vector<double>& edges) {
  const int nb = static_cast<int>(edges.size()) - 1;
  std::map<std::tuple<int, int, int>, std::array<double, 5>> acc;  // chi2, cross re, cross im, |d|^2, |m|^2
  std::map<std::tuple<int, int, int>, int> count;
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const DataPoint& p = d.points[i];
    const double f = d.frequency_hz[p.speed][p.line];
    const int b = static_cast<int>(std::upper_bound(edges.begin(), edges.end(), f) - edges.begin()) - 1;
    if (b < 0 || b >= nb) continue;
    auto& a = acc[{p.speed, p.sensor_row, b}];
    a[0] += std::norm(p.g - m[i]) / (p.sigma * p.sigma);
    const std::complex<double> c = std::conj(p.g) * m[i];
    a[1] += c.real();
    a[2] += c.imag();
    a[3] += std::norm(p.g);
    a[4] += std::norm(m[i]);
    ++count[{p.speed, p.sensor_row, b}];
  }
  std::vector<Cell> cells;
  for (const auto& [key, a] : acc) {
    const auto [s, row, b] = key;
    Cell c;
    c.speed_m_s = d.speeds_m_s[s];
    c.sensor_row = row;
    c.f_lo_hz = edges[b];
    c.f_hi_hz = edges[b + 1];
    c.points = count[key];
    c.chi2 = a[0] / c.points;
    c.frac = (a[1] * a[1] + a[2] * a[2]) / std::max(a[3] * a[4], 1e-300);
    cells.push_back(c);
  }
  return cells;
}

namespace {

// Peak of y over lines within [f_lo, f_hi] (interior, parabolic in log y), and
// its half-power damping; false when there is no interior maximum.
bool PickPeak(const std::vector<double>& f, const std::vector<double>& y, double f_lo, double f_hi, double* fp,
              double* zeta) {
  int best = -1;
  for (int i = 1; i + 1 < static_cast<int>(f.size()); ++i)
    if (f[i] >= f_lo && f[i] <= f_hi && y[i] >= y[i - 1] && y[i] >= y[i + 1] && (best < 0 || y[i] > y[best])) best = i;
  if (best < 0) return false;
  const double a = std::log(y[best - 1]), b = std::log(y[best]), c = std::log(y[best + 1]);
  const double den = a - 2 * b + c;
  const double off = den < 0 ? 0.5 * (a - c) / den : 0.0;
  *fp = f[best] + off * (f[best + 1] - f[best - 1]) / 2.0;
  const double half = 0.5 * y[best];
  int l = best, r = best;
  while (l > 0 && y[l] > half) --l;
  while (r + 1 < static_cast<int>(f.size()) && y[r] > half) ++r;
  if (y[l] > half || y[r] > half) return false;
  auto cross = [&](int i, int j) { return f[i] + (half - y[i]) * (f[j] - f[i]) / (y[j] - y[i]); };
  const double f1 = cross(l, l + 1), f2 = cross(r - 1, r);
  *zeta = (f2 - f1) / (2.0 * *fp);
  return true;
}

}  // namespace

std::vector<PoleComparison> ComparePoles(const DataSet& d, const std::vector<std::complex<double>>& m,
                                         const aeroelastic::AeroelasticSystem& system) {
  std::vector<PoleComparison> out;
  auto pk = aeroelastic::SolvePk(system, d.speeds_m_s);
  if (!pk.ok()) return out;
  for (int s = 0; s < d.num_speeds(); ++s) {
    const auto& f = d.frequency_hz[s];
    std::vector<double> yd(f.size(), 0.0), ym(f.size(), 0.0);
    for (std::size_t i = 0; i < d.points.size(); ++i) {
      const DataPoint& p = d.points[i];
      if (p.speed != s) continue;
      yd[p.line] += std::norm(p.g);
      ym[p.line] += std::norm(m[i]);
    }
    for (const auto& br : pk->branches) {
      const auto& pt = br.points[s];
      const double fm = std::abs(pt.p.imag()) / (2 * std::numbers::pi);
      if (fm < f.front() || fm > f.back()) continue;
      PoleComparison c;
      c.speed_m_s = d.speeds_m_s[s];
      c.mode = br.branch;
      c.model_hz = fm;
      c.model_damping = -pt.p.real() / std::abs(pt.p);
      double fp = 0, z = 0;
      c.data_hz = c.data_damping = c.fit_model_hz = c.fit_model_damping = std::nan("");
      if (PickPeak(f, yd, 0.88 * fm, 1.12 * fm, &fp, &z)) {
        c.data_hz = fp;
        c.data_damping = z;
      }
      if (PickPeak(f, ym, 0.88 * fm, 1.12 * fm, &fp, &z)) {
        c.fit_model_hz = fp;
        c.fit_model_damping = z;
      }
      out.push_back(c);
    }
  }
  return out;
}

Signatures ComputeSignatures(const DataSet& d, const std::vector<std::complex<double>>& m, double b_ref) {
  Signatures s;
  // Required correction R = g_d / g_m per point, weight = 1 / var(R).
  struct Pt {
    int speed, line, row;
    std::complex<double> R;
    double w, omega, k;
  };
  std::vector<Pt> pts;
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const DataPoint& p = d.points[i];
    if (std::abs(m[i]) <= 0.0 || p.sigma <= 0.0) continue;
    const double omega = 2 * std::numbers::pi * d.frequency_hz[p.speed][p.line];
    pts.push_back({p.speed, p.line, p.sensor_row, p.g / m[i], std::norm(m[i]) / (p.sigma * p.sigma), omega,
                   omega * b_ref / d.speeds_m_s[p.speed]});
  }
  if (pts.empty()) return s;
  double total = 0.0, wsum = 0.0, db2 = 0.0, ph2 = 0.0;
  for (const Pt& p : pts) {
    total += p.w * std::norm(p.R - 1.0);
    wsum += p.w;
    db2 += p.w * std::pow(20 * std::log10(std::abs(p.R)), 2);
    ph2 += p.w * std::pow(std::arg(p.R) * 180 / std::numbers::pi, 2);
  }
  s.magnitude_db_rms = std::sqrt(db2 / wsum);
  s.phase_deg_rms = std::sqrt(ph2 / wsum);
  if (total <= 0.0) return s;
  // One common factor per (speed, line): weighted mean of R over the outputs.
  std::map<std::pair<int, int>, std::pair<std::complex<double>, double>> common;
  for (const Pt& p : pts) {
    auto& c = common[{p.speed, p.line}];
    c.first += p.w * p.R;
    c.second += p.w;
  }
  double res_common = 0.0;
  for (const Pt& p : pts) {
    const auto& c = common[{p.speed, p.line}];
    res_common += p.w * std::norm(p.R - c.first / c.second);
  }
  s.common_output_factor = std::clamp(1.0 - res_common / total, 0.0, 1.0);
  // Collapse: per output, a binned function of omega (or of k) shared by all speeds.
  auto collapse = [&](bool in_k) {
    double lo = 1e300, hi = 0.0;
    for (const Pt& p : pts) {
      const double x = std::log(in_k ? p.k : p.omega);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    const int bins = 60;
    std::map<std::pair<int, int>, std::pair<std::complex<double>, double>> acc;
    auto bin = [&](const Pt& p) {
      const double x = std::log(in_k ? p.k : p.omega);
      return std::min(bins - 1, static_cast<int>((x - lo) / std::max(hi - lo, 1e-12) * bins));
    };
    for (const Pt& p : pts) {
      auto& a = acc[{p.row, bin(p)}];
      a.first += p.w * p.R;
      a.second += p.w;
    }
    double res = 0.0;
    for (const Pt& p : pts) {
      const auto& a = acc[{p.row, bin(p)}];
      res += p.w * std::norm(p.R - a.first / a.second);
    }
    return std::clamp(1.0 - res / total, 0.0, 1.0);
  };
  s.k_collapse = collapse(true);
  s.omega_collapse = collapse(false);
  // Phase of the common factor against -omega tau (points with |phase| < pi/2).
  double num = 0.0, den = 0.0;
  for (const auto& [key, c] : common) {
    const std::complex<double> f = c.first / c.second;
    const double ph = std::arg(f);
    if (std::abs(ph) > std::numbers::pi / 2) continue;
    const double omega = 2 * std::numbers::pi * d.frequency_hz[key.first][key.second];
    num += c.second * omega * ph;
    den += c.second * omega * omega;
  }
  s.phase_linear_in_f_s = den > 0.0 ? -num / den : 0.0;
  return s;
}

}  // namespace aeromu::diagnosis
