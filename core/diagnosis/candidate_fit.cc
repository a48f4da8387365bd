#include "core/diagnosis/candidate_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>

#include "core/diagnosis/hypothesis_problem.h"

namespace aeromu::diagnosis {

std::vector<double> EffectiveSigma(const DataSet& data, double eps) {
  std::vector<double> s(data.points.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const DataPoint& p = data.points[i];
    s[i] = std::sqrt(p.sigma * p.sigma + eps * eps * std::norm(p.g));
    if (!(s[i] > 0.0)) s[i] = std::numeric_limits<double>::min();
  }
  return s;
}

using internal::Clamp;
using internal::FdCost;
using internal::HypothesisProblem;
using internal::Layout;

StatusOr<FitResult> FitHypothesis(const ForwardModel& fm, const Hypothesis& h, const FitOptions& o) {
  HypothesisProblem prob(fm, h, o);
  const Layout& L = prob.layout();
  std::vector<double> lo, hi;
  prob.Bounds(&lo, &hi);
  // Starts: the spec's values (or the caller's), then a scan of each effect's first parameter.
  std::vector<double> x0 = prob.Point(o.start, o.start_omega_factors, o.start_correction);
  const bool warm = prob.WarmCorrection(o.start_correction);
  x0 = Clamp(x0, lo, hi);
  // The best start from x0 and the null effect, then a scan of the first parameter,
  // where the effect's size lives. The root springs are scanned together (a compliant
  // clamp softens bending and torsion alike) or, in the `thorough` pass (once per fit,
  // on the nominal nuisance), over a grid of both:
  // a soft root reorders the modes and the cost is then multimodal in the torsion
  // spring (s77/c028: chi2_eff 230 from the diagonal scan, 2.5 from the grid). An added
  // mass is scanned over mass x span station (its place decides which modes move).
  using Start = std::pair<std::vector<double>, double>;  // a point and its cost
  auto best_start = [&](const std::vector<double>& from0, bool thorough, double* best_cost,
                        std::vector<Start>* alternatives) {
    std::vector<double> best = from0;
    *best_cost = prob.Cost(from0.data());
    auto cost_at = [&](const std::vector<double>& x) {
      const double c = prob.Cost(x.data());
      if (c < *best_cost) {
        *best_cost = c;
        best = x;
      }
      return c;
    };
    {
      std::vector<double> xn = from0;  // every effect at its null
      int k = 0;
      for (const EffectSpec& s : L.specs)
        for (const ParamSpec& p : s.params) xn[k++] = p.log ? std::log(p.null_value) : p.null_value;
      cost_at(Clamp(xn, lo, hi));
      // A pair also starts from each of its effects alone (the others at their null), so
      // that it never starts worse than its better single: the other single's values may
      // have absorbed the first's effect (s78/c038: a servo at chi2_eff 23, the root
      // springs' single at 339, their pair from both singles' values ended at 194).
      if (L.specs.size() > 1) {
        k = 0;
        for (const EffectSpec& s : L.specs) {
          std::vector<double> xe = xn;
          const int n = static_cast<int>(s.params.size());
          std::copy(from0.begin() + k, from0.begin() + k + n, xe.begin() + k);
          cost_at(Clamp(xe, lo, hi));
          k += n;
        }
      }
    }
    // With a scanned effect the further starts are fitted on their own (below), not
    // scanned from.
    if (o.scan_effect < 0) {
      for (const FitOptions::Start& st : o.extra_starts)
        cost_at(Clamp(prob.Point(st.values, st.omega_factors, st.correction), lo, hi));
      if (!o.start.empty()) return best;
    }
    int k = 0;
    for (std::size_t e = 0; e < L.specs.size(); ++e) {
      const EffectSpec& s = L.specs[e];
      if (o.scan_effect >= 0 && static_cast<int>(e) != o.scan_effect) {
        k += static_cast<int>(s.params.size());
        continue;
      }
      const std::vector<double> from = best;
      // The i-th of n points of parameter j's scan range, inside its bounds.
      auto at = [&](int j, int i, int n) {
        const ParamSpec& p = s.params[j - k];
        const double top = p.scan_hi > 0.0 ? std::min(hi[j], p.log ? std::log(p.scan_hi) : p.scan_hi) : hi[j];
        return lo[j] + (top - lo[j]) * (i + 0.5) / n;
      };
      if (s.effect == Effect::kRootFlexibility && thorough) {
        const int n = std::max(2, o.root_scan_points);
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            std::vector<double> x = from;
            x[k] = at(k, i, n);
            x[k + 1] = at(k + 1, j, n);
            cost_at(x);
          }
      } else if (s.effect == Effect::kMountedStore) {
        // Mount frequency x mass x chord station: the store's mode beside each of the
        // wing's modes in turn, a light and a heavy store, at 1/6, 1/2 and 5/6 of the
        // chord (the sign and size of its torsion coupling: at mid-chord alone the scan
        // missed stores at 0.18 c and 0.76 c, s77/c016 and c026; at 1/4 and 3/4 alone it
        // missed s78s/c035 and c004, at 0.56 c and 0.59 c).
        const int n = std::max(2, o.store_scan_points);
        constexpr int kStations = 3;
        std::vector<double> side[kStations];
        std::vector<double> side_cost(kStations, std::numeric_limits<double>::infinity());
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < 2; ++j)
            for (int m = 0; m < kStations; ++m) {
              std::vector<double> x = from;
              x[k] = at(k, i, n);
              x[k + 1] = at(k + 1, 1 + 2 * j, 4);
              x[k + 4] = at(k + 4, m, kStations);
              const double c = cost_at(x);
              if (c < side_cost[m]) {
                side_cost[m] = c;
                side[m] = std::move(x);
              }
            }
        // On the nominal nuisance, the best start at each other station is fitted too:
        // the cheapest scan point need not lie in the store's basin (test
        // Diagnose.PairsALatencyWithTheStoreItHides: the store behind a latency, its pair
        // at chi2_eff 4.0 without it in the store's single, 0.69 with it). Once per fit,
        // as the root's grid; not in a pair's scan of its partner, which also starts from
        // that single's values (on the benchmark's data they doubled the conclusion's time).
        if (thorough && o.scan_effect < 0)
          for (int m = 0; m < kStations; ++m)
            if (std::isfinite(side_cost[m]) && side[m] != best) alternatives->push_back({side[m], side_cost[m]});
      } else {
        const int scan = s.rebuilds ? (s.effect == Effect::kRootFlexibility ? 7 : 3) : 9;
        for (int i = 0; i < scan; ++i) {
          std::vector<double> x = from;
          x[k] = at(k, i, scan);
          if (s.effect == Effect::kRootFlexibility) x[k + 1] = at(k + 1, i, scan);
          if (s.effect == Effect::kAddedMass) {
            for (int j = 0; j < 3; ++j) {
              x[k + 1] = at(k + 1, j, 3);
              cost_at(x);
            }
          } else {
            cost_at(x);
          }
        }
      }
      k += static_cast<int>(s.params.size());
    }
    return best;
  };
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  bool rebuilds = false, moves_modes = false;
  for (const EffectSpec& s : L.specs) {
    rebuilds = rebuilds || s.rebuilds;
    moves_modes = moves_modes || s.moves_modes;
  }
  so.max_num_iterations = rebuilds ? o.max_iterations_rebuild : o.max_iterations;
  so.function_tolerance = 1e-7;
  so.parameter_tolerance = 1e-8;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  struct Solved {
    std::vector<double> x;
    double cost = std::numeric_limits<double>::infinity();
    bool converged = false;
  };
  auto solve = [&](const std::vector<double>& start, double start_cost) {
    Solved r{start, start_cost, false};
    if (!std::isfinite(start_cost)) return r;
    ceres::Problem problem;
    std::vector<double> x = start;
    problem.AddResidualBlock(new FdCost(prob, lo, hi), nullptr, x.data());
    for (int k = 0; k < L.size(); ++k) {
      problem.SetParameterLowerBound(x.data(), k, lo[k]);
      problem.SetParameterUpperBound(x.data(), k, hi[k]);
    }
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    r.converged = summary.termination_type == ceres::CONVERGENCE;
    if (summary.final_cost <= start_cost) {
      r.x = x;
      r.cost = summary.final_cost;
    }
    return r;
  };
  double start_cost = 0.0;
  const bool warm_nuisance = warm || prob.WarmFactors(o.start_omega_factors);
  std::vector<Start> alternatives;
  const std::vector<double> start = best_start(x0, !(moves_modes && warm_nuisance), &start_cost, &alternatives);
  Solved fit = solve(start, start_cost);
  auto solve_alternatives = [&](std::vector<Start>* alt) {
    for (const Start& a : *alt) {
      Solved r = solve(a.first, a.second);
      if (r.cost < fit.cost) fit = std::move(r);
    }
    alt->clear();
  };
  solve_alternatives(&alternatives);
  // A scanned effect's further starts, fitted from the best of them: scanned from there,
  // the partner of a pair would be sought on a nuisance that has absorbed part of it
  // (test Diagnose.PairsALatencyWithTheStoreItHides, a store behind an 18 ms latency as in
  // s78s/c010: the store's scan on the latency's nuisance ended at chi2_eff 73, on the
  // nominal one at 0.69).
  if (o.scan_effect >= 0 && !o.extra_starts.empty()) {
    std::vector<double> xe;
    double ce = std::numeric_limits<double>::infinity();
    for (const FitOptions::Start& st : o.extra_starts) {
      std::vector<double> x = Clamp(prob.Point(st.values, st.omega_factors, st.correction), lo, hi);
      const double c = prob.Cost(x.data());
      if (c < ce) {
        ce = c;
        xe = std::move(x);
      }
    }
    Solved e = solve(xe, ce);
    if (e.cost < fit.cost) fit = std::move(e);
  }
  // Effects that move the modes also start from the nominal nuisance (factors 1, no
  // correction): the `none` fit's per-mode correction belongs to the nominal modes and
  // has absorbed part of the effect, a basin the fit could not leave (a compliant root
  // on the lattice: chi2_eff 300 from the warm start, 2.2 from the cold one). The
  // root's grid scan runs once, from the cold start.
  if (moves_modes && warm_nuisance && o.cold_start) {
    std::vector<double> cold = x0;
    for (int j = L.n_effect; j < L.size(); ++j) cold[j] = j < L.first_correction() ? 1.0 : 0.0;
    double cold_cost = 0.0;
    const std::vector<double> cold_start = best_start(Clamp(cold, lo, hi), true, &cold_cost, &alternatives);
    Solved c = solve(cold_start, cold_cost);
    if (c.cost < fit.cost) fit = std::move(c);
    solve_alternatives(&alternatives);
  }
  if (!std::isfinite(fit.cost))
    return Status(StatusCode::kNumericalIssue, "hypothesis " + h.Name() + ": the model fails at the starting values");
  std::vector<double> x = fit.x;
  FitResult out;
  out.hypothesis = h;
  out.converged = fit.converged;
  out.values = prob.Values(x.data());
  out.omega_factors = prob.Factors(x.data());
  out.n_params = L.n_effect;
  AEROMU_RETURN_IF_ERROR(prob.Score(x.data(), &out));
  // 95 % intervals from the Gauss-Newton covariance, inflated by the reduced chi^2
  // when the fit is worse than the noise (model error).
  if (L.n_effect > 0) {
    const int n = L.size(), m = prob.num_residuals();
    std::vector<double> r(m), J(static_cast<std::size_t>(m) * n);
    FdCost cost(prob, lo, hi);
    const double* params[] = {x.data()};
    double* jac[] = {J.data()};
    if (cost.Evaluate(params, r.data(), jac)) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jm(J.data(), m, n);
      const Eigen::MatrixXd JtJ = Jm.transpose() * Jm;
      const Eigen::MatrixXd cov = JtJ.completeOrthogonalDecomposition().pseudoInverse();
      const double dof = std::max(1.0, 2.0 * out.n_train - n);
      const double s2 = std::max(1.0, 2.0 * out.chi2_train / dof);
      int k = 0;
      for (const EffectSpec& s : L.specs) {
        out.intervals.emplace_back();
        for (const ParamSpec& p : s.params) {
          const double sd = std::sqrt(std::max(0.0, cov(k, k) * s2));
          const double a = std::clamp(x[k] - 1.96 * sd, lo[k], hi[k]), b = std::clamp(x[k] + 1.96 * sd, lo[k], hi[k]);
          out.intervals.back().push_back(p.log ? std::make_pair(std::exp(a), std::exp(b)) : std::make_pair(a, b));
          ++k;
        }
      }
    }
  }
  out.evaluations = prob.evaluations();
  return out;
}

double ObjectiveAt(const ForwardModel& fm, const Hypothesis& h, const FitOptions& o,
                   const std::vector<std::vector<double>>& values, const Eigen::VectorXd& omega_factors,
                   const AeroCorrection& correction) {
  HypothesisProblem prob(fm, h, o);
  std::vector<double> lo, hi;
  prob.Bounds(&lo, &hi);
  const std::vector<double> x = Clamp(prob.Point(values, omega_factors, correction), lo, hi);
  return prob.Cost(x.data());
}

}  // namespace aeromu::diagnosis
