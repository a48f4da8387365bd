// The end plate's potential jump and the trailing-wake kernel J as they were computed
// before the per-panel and per-call invariants were hoisted (core/aero/end_plate.cc and
// lifting_line_kernel.cc at ed1c113, verbatim but for names): the independent reference
// of end_plate_reference_test.cc, which requires today's code to reproduce them bit for bit.
// For tests only.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/aero_settings.h"
#include "core/aero/lifting_line_kernel.h"
#include "core/common/status.h"

namespace aeromu::aero::lifting_line::reference {

constexpr double kPi = std::numbers::pi;

struct Rule {
  std::vector<double> x, w;
};

inline Rule MakeRule(int n) {
  Rule r;
  GaussLegendre(n, &r.x, &r.w);
  return r;
}

// R(p) = int_0^1 e^{-pu} u^2 / (1 + sqrt(1 - u^2)) du for 0 < p < 40:
// [0, 1/2] directly, [1/2, 1] with u = 1 - s^2 to remove the square-root end point.
inline double StruveRemainder(double p) {
  static const Rule kRule = MakeRule(24);  // immutable after initialisation
  double sum = 0.0;
  for (std::size_t i = 0; i < kRule.x.size(); ++i) {
    const double u = 0.25 * (1.0 + kRule.x[i]);  // [0, 1/2]
    sum += 0.25 * kRule.w[i] * std::exp(-p * u) * u * u / (1.0 + std::sqrt(1.0 - u * u));
  }
  const double s_max = std::sqrt(0.5);
  for (std::size_t i = 0; i < kRule.x.size(); ++i) {
    const double s = 0.5 * s_max * (1.0 + kRule.x[i]);  // u = 1 - s^2 in [1/2, 1]
    const double u = 1.0 - s * s;
    const double root = s * std::sqrt(2.0 - s * s);  // sqrt(1 - u^2)
    sum += 0.5 * s_max * kRule.w[i] * 2.0 * s * std::exp(-p * u) * u * u / (1.0 + root);
  }
  return sum;
}

// Watson's lemma for p >= 40: p^2 R(p) ~ sum_k t_k, t_1 = 1/p, t_{k+1} = t_k (2k-1)(2k+1)/p^2,
// truncated at the smallest term (relative error ~ e^{-p}).
inline double StruveAsymptotic(double p) {
  double t = 1.0 / p, sum = 0.0;
  for (int k = 1; k < 200; ++k) {
    sum += t;
    const double next = t * (2.0 * k - 1.0) * (2.0 * k + 1.0) / (p * p);
    if (next >= t || next < 1e-18 * sum) break;
    t = next;
  }
  return sum;
}


inline cd ReferenceTrailingKernelJ(double p) {
  if (!(p > 0.0)) return 1.0;
  const double re = p < 700.0 ? p * std::cyl_bessel_k(1.0, p) : 0.0;
  const double im = p < 40.0 ? -p * std::exp(-p) - p * p * StruveRemainder(p)
                             : -p * std::exp(-p) - StruveAsymptotic(p);
  return {re, im};
}

struct Filament {
  double y, z;
  cd kappa;  // strength, positive in the sense of a right-tip vortex of positive lift
};

// Kernel factor of a streamwise filament at lateral distance r.
inline cd Factor(WakeKernel kernel, double nu, double r) {
  return (kernel == WakeKernel::kPseudoSteady || nu <= 0.0) ? cd(1.0) : ReferenceTrailingKernelJ(nu * r);
}

// Lifting-line velocity at (y, z) per unit strength of a filament at (y0, z0):
// downwash (-z) and sidewash (+y), kappa F(r) / (4 pi r^2) times (y0 - y, -(z - z0)).
inline void Induced(WakeKernel kernel, double nu, double y0, double z0, double y, double z, cd* down, cd* side) {
  const double dy = y - y0, dz = z - z0, r2 = dy * dy + dz * dz;
  const cd f = Factor(kernel, nu, std::sqrt(r2)) / (4.0 * kPi * r2);
  if (down) *down = -dy * f;
  if (side) *side = -dz * f;
}

// Quadrature in theta over the whole span (eta = L cos theta), graded towards the
// tip theta = 0 where the wing's trailing vorticity passes closest to the plate:
// at height z above the tip the sidewash kernel peaks at L - eta ~ z, i.e.
// theta ~ sqrt(2 z / L), so the geometric grading goes a decade below that for
// the lowest plate point `z_min`.
inline void SpanRule(double z_min_over_L, std::vector<double>* t, std::vector<double>* w) {
  std::vector<double> gx, gw;
  GaussLegendre(8, &gx, &gw);
  std::vector<double> cuts = {0.0};
  const double first = kPi / 8.0, finest = 0.1 * std::sqrt(2.0 * z_min_over_L);
  int levels = 0;
  while (levels < 40 && first * std::ldexp(1.0, -levels) > finest) ++levels;
  for (int i = levels; i >= 0; --i) cuts.push_back(first * std::ldexp(1.0, -i));
  for (int i = 2; i <= 8; ++i) cuts.push_back(i * kPi / 8.0);
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double mid = 0.5 * (cuts[c] + cuts[c + 1]), half = 0.5 * (cuts[c + 1] - cuts[c]);
    for (std::size_t q = 0; q < gx.size(); ++q) {
      t->push_back(mid + half * gx[q]);
      w->push_back(half * gw[q]);
    }
  }
}


inline StatusOr<Eigen::MatrixXcd> ReferencePlateJump(double semispan, double height, double nu, WakeKernel kernel,
                                                     int terms, int panels = 0) {
  if (!(std::isfinite(semispan) && semispan > 0.0)) return InvalidArgument("end plate: semispan must be > 0");
  if (!(std::isfinite(height) && height > 0.0)) return InvalidArgument("end plate: height must be > 0");
  if (!(std::isfinite(nu) && nu >= 0.0)) return InvalidArgument("end plate: nu must be >= 0");
  if (panels == 0) panels = 48 + static_cast<int>(std::ceil(64.0 * std::min(0.5 * height / semispan, 2.0)));
  if (terms < 1 || panels < 2) return InvalidArgument("end plate: terms >= 1 and panels >= 2 are needed");
  struct {
    double L_, a_, nu_;
    WakeKernel kernel_;
    int N_;
    std::vector<double> z_;
    Eigen::MatrixXcd mu_;
  } p;
  p.L_ = semispan;
  p.a_ = 0.5 * height;
  p.nu_ = nu;
  p.kernel_ = kernel;
  p.N_ = terms;
  const int P = panels, U = terms + 1;
  const double L = p.L_;
  p.z_.resize(P + 1);
  for (int k = 0; k <= P; ++k) p.z_[k] = p.a_ * 0.5 * (1.0 - std::cos(kPi * k / P));

  // Sidewash at the panel midpoints (L, zc_i) of a filament at (y0, z0), with its
  // mirror (y0, -z0) (z0 > 0; the plate vortices appear at +-z) and their images at -y0.
  auto side_at = [&](double zc, double y0, double z0, bool mirror) {
    cd s = 0.0, t = 0.0;
    Induced(kernel, nu, y0, z0, L, zc, nullptr, &t);
    s += t;
    Induced(kernel, nu, -y0, z0, L, zc, nullptr, &t);
    s -= t;
    if (mirror) {
      Induced(kernel, nu, y0, -z0, L, zc, nullptr, &t);
      s += t;
      Induced(kernel, nu, -y0, -z0, L, zc, nullptr, &t);
      s -= t;
    }
    return s;
  };

  std::vector<double> qt, qw;
  SpanRule(0.5 * (p.z_[0] + p.z_[1]) / L, &qt, &qw);
  Eigen::MatrixXcd A(P, P), rhs(P, U);
  std::vector<cd> at_edge(P + 1);  // sidewash of a unit vortex pair at +-z_k (the junction: one vortex)
  for (int i = 0; i < P; ++i) {
    const double zc = 0.5 * (p.z_[i] + p.z_[i + 1]);
    at_edge[0] = side_at(zc, L, 0.0, false);
    for (int k = 1; k <= P; ++k) at_edge[k] = side_at(zc, L, p.z_[k], true);
    // mu_k: +mu_k at z_{k+1} (or the edge), -mu_k at z_k (-2 mu_0 at the junction).
    for (int k = 0; k < P; ++k) A(i, k) = at_edge[k + 1] - (k == 0 ? 2.0 : 1.0) * at_edge[k];
    // Wing sines: continuous trailing vorticity kappa d eta = m cos(m theta) d theta over
    // the whole span (their images are the wing's own left half).
    for (int n = 0; n < terms; ++n) rhs(i, n) = 0.0;
    for (std::size_t q = 0; q < qt.size(); ++q) {
      cd t = 0.0;
      Induced(kernel, nu, L * std::cos(qt[q]), 0.0, L, zc, nullptr, &t);
      for (int n = 0; n < terms; ++n) {
        const double m = 2.0 * n + 1.0;
        rhs(i, n) -= (qw[q] * m * std::cos(m * qt[q])) * t;
      }
    }
    // Constant: the tip circulation arrives at the junction.
    rhs(i, terms) = -at_edge[0];
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
  p.mu_ = lu.solve(rhs);
  if (!p.mu_.allFinite()) return NumericalIssue("end plate: the plate's sidewash system is singular");
  return p.mu_;
}

}  // namespace aeromu::aero::lifting_line::reference
