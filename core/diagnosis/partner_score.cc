#include "core/diagnosis/partner_score.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/diagnosis/hypothesis_problem.h"

namespace aeromu::diagnosis {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// min over lo <= d <= hi of g'd + d'Gd/2 by cyclic coordinate descent (a convex box QP
// of a handful of variables), returns the minimiser.
Eigen::VectorXd BoxQp(const Eigen::MatrixXd& G, const Eigen::VectorXd& g, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi) {
  const int p = static_cast<int>(g.size());
  Eigen::VectorXd d = Eigen::VectorXd::Zero(p);
  for (int sweep = 0; sweep < 1000; ++sweep) {
    double change = 0.0;
    for (int j = 0; j < p; ++j) {
      if (!(G(j, j) > 0.0)) continue;
      const double next = std::clamp(d(j) - (g(j) + G.row(j).dot(d)) / G(j, j), lo(j), hi(j));
      change = std::max(change, std::abs(next - d(j)) / std::max(1e-12, hi(j) - lo(j)));
      d(j) = next;
    }
    if (change < 1e-12) break;
  }
  return d;
}

}  // namespace

StatusOr<PartnerScore> ScorePartner(const ForwardModel& fm, const FitResult& base, Effect partner,
                                    const FitOptions& o) {
  if (base.hypothesis.effects.size() != 1)
    return InvalidArgument("ScorePartner: the base must be a single effect's fit, not " + base.hypothesis.Name());
  if (base.hypothesis.effects[0] == partner)
    return InvalidArgument(std::string("ScorePartner: the partner is the base itself (") + EffectName(partner) + ")");
  const Hypothesis h{{base.hypothesis.effects[0], partner}};
  internal::HypothesisProblem prob(fm, h, o);
  const internal::Layout& L = prob.layout();
  std::vector<double> lo, hi;
  prob.Bounds(&lo, &hi);
  if (base.values.size() != 1 || base.values[0].size() != L.specs[0].params.size())
    return InvalidArgument("ScorePartner: the base's values do not match its effect's parameters");

  // x0: the single's optimum, the partner at its null.
  std::vector<double> x = prob.Point({base.values[0], L.specs[1].NullValues()}, base.omega_factors, base.aero_correction);
  const int p0 = static_cast<int>(L.specs[0].params.size());
  const int np = static_cast<int>(L.specs[1].params.size());
  x = internal::Clamp(x, lo, hi);

  const int n = L.size(), m = prob.num_residuals();
  std::vector<double> r0(m), J(static_cast<std::size_t>(m) * n, 0.0), r(m), r2(m);
  if (!prob.Residuals(x.data(), r0.data(), J.data()))
    return Status(StatusCode::kNumericalIssue, "ScorePartner: the pair " + h.Name() + " fails at the single's optimum");
  // The single's own columns: tangents, as in its fit.
  if (!internal::FdCost(prob, lo, hi).EffectColumns(x, r0.data(), 0, p0, J.data()))
    return Status(StatusCode::kNumericalIssue, "ScorePartner: " + h.Name());
  RowMajor Jm = Eigen::Map<RowMajor>(J.data(), m, n);
  // The partner's columns: secants over a typical step from the null, inward.
  Eigen::VectorXd dlo(np), dhi(np);
  for (int j = 0; j < np; ++j) {
    const int k = p0 + j;
    const ParamSpec& p = L.specs[1].params[j];
    const double span = hi[k] - lo[k];
    dlo(j) = lo[k] - x[k];
    dhi(j) = hi[k] - x[k];
    if (!(span > 0.0)) {
      Jm.col(k).setZero();
      continue;
    }
    double step = (p.log ? std::log(std::max(p.start, 1e-300)) : p.start) - x[k];
    if (std::abs(step) < 0.02 * span) step = 0.1 * span;
    const bool central = dlo(j) < -0.01 * span && dhi(j) > 0.01 * span;
    if (central) step = std::min({std::abs(step), -dlo(j), dhi(j)});
    else if (dhi(j) < 0.01 * span) step = -std::abs(step);
    else step = std::abs(step);
    step = std::clamp(step, dlo(j), dhi(j));
    std::vector<double> xp = x;
    xp[k] += step;
    if (!prob.Residuals(xp.data(), r.data())) return Status(StatusCode::kNumericalIssue, "ScorePartner: " + h.Name());
    if (central) {
      std::vector<double> xm = x;
      xm[k] -= step;
      if (!prob.Residuals(xm.data(), r2.data())) return Status(StatusCode::kNumericalIssue, "ScorePartner: " + h.Name());
      for (int i = 0; i < m; ++i) Jm(i, k) = (r[i] - r2[i]) / (2.0 * step);
    } else {
      for (int i = 0; i < m; ++i) Jm(i, k) = (r[i] - r0[i]) / step;
    }
  }
  // Project the partner's columns and the residual off the single's and the nuisance's.
  Eigen::MatrixXd F(m, n - np), P = Jm.middleCols(p0, np);
  F << Jm.leftCols(p0), Jm.rightCols(n - p0 - np);
  const Eigen::Map<const Eigen::VectorXd> rv(r0.data(), m);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(F);
  const Eigen::MatrixXd A = P - F * cod.solve(P);
  const Eigen::VectorXd b = rv - F * cod.solve(rv);
  // 1/2 |b + A d|^2 is the predicted cost; its decrease over the partner's box.
  const Eigen::MatrixXd G = A.transpose() * A;
  const Eigen::VectorXd g = A.transpose() * b;
  const Eigen::VectorXd d = BoxQp(G, g, dlo, dhi);
  PartnerScore s;
  s.partner = partner;
  s.linear_prediction = std::max(0.0, -(g.dot(d) + 0.5 * d.dot(G * d)));
  // The pair's Gauss-Newton step (the single's and the nuisance's part re-fitted to the
  // partner's), tried on the model itself at full, half and a quarter length (the best
  // of the three): a secant
  // extrapolated over the range can promise what the model does not give (s78, a servo
  // as the partner: 700 promised, the pair's fit ended 100 worse). Less the same step's
  // fall without the partner, which is the single's own (an optimum on a bound, or not
  // quite converged) and no evidence for any partner.
  // Falls are counted from the single's own cost, not from x0's: a partner's null can
  // cost something itself (a servo at its 400 Hz bound lags 3 degrees at 15 Hz), and
  // the step's recovery of that is no evidence for the partner.
  const double cost0 = base.chi2_train + base.prior_cost;
  auto fall = [&](const Eigen::VectorXd& dp, std::vector<double>* at) {
    const Eigen::VectorXd df = -cod.solve(rv + P * dp);
    double best = 0.0;
    for (double t : {1.0, 0.5, 0.25}) {
      std::vector<double> xt = x;
      for (int k = 0; k < p0; ++k) xt[k] += t * df(k);
      for (int j = 0; j < np; ++j) xt[p0 + j] += t * dp(j);
      for (int k = p0 + np; k < n; ++k) xt[k] += t * df(k - np);
      xt = internal::Clamp(xt, lo, hi);
      const double f = cost0 - prob.Cost(xt.data());
      if (f > best) {
        best = f;
        if (at) *at = xt;
      }
    }
    return best;
  };
  std::vector<double> at;
  s.chi2_decrease = std::max(0.0, fall(d, &at) - fall(Eigen::VectorXd::Zero(np), nullptr));
  if (s.chi2_decrease > 0.0) {
    s.values = prob.Values(at.data());
    s.omega_factors = prob.Factors(at.data());
    s.aero_correction = prob.Correction(at.data());
  }
  return s;
}

}  // namespace aeromu::diagnosis
