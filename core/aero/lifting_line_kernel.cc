#include "core/aero/lifting_line_kernel.h"

#include <cmath>
#include <numbers>

namespace aeromu::aero::lifting_line {
namespace {

constexpr double kPi = std::numbers::pi;

struct Rule {
  std::vector<double> x, w;
};

Rule MakeRule(int n) {
  Rule r;
  GaussLegendre(n, &r.x, &r.w);
  return r;
}

// R(p) = int_0^1 e^{-pu} u^2 / (1 + sqrt(1 - u^2)) du for 0 < p < 40:
// [0, 1/2] directly, [1/2, 1] with u = 1 - s^2 to remove the square-root end point.
// Nodes, the weights' p-independent leading factors and the denominators are
// tabulated once; each term is then ((c e^{-pu}) u) u / d, the operations (and so the
// bits) of the direct sum c_w e^{-pu} u u / (1 + sqrt(1 - u^2)).
struct StruveNodes {
  std::vector<double> c, u, d;
};

StruveNodes MakeStruveNodes() {
  const Rule r = MakeRule(24);
  StruveNodes t;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    const double u = 0.25 * (1.0 + r.x[i]);  // [0, 1/2]
    t.c.push_back(0.25 * r.w[i]);
    t.u.push_back(u);
    t.d.push_back(1.0 + std::sqrt(1.0 - u * u));
  }
  const double s_max = std::sqrt(0.5);
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    const double s = 0.5 * s_max * (1.0 + r.x[i]);  // u = 1 - s^2 in [1/2, 1]
    const double u = 1.0 - s * s;
    const double root = s * std::sqrt(2.0 - s * s);  // sqrt(1 - u^2)
    t.c.push_back(0.5 * s_max * r.w[i] * 2.0 * s);  // du = 2 s ds
    t.u.push_back(u);
    t.d.push_back(1.0 + root);
  }
  return t;
}

double StruveRemainder(double p) {
  static const StruveNodes kNodes = MakeStruveNodes();  // immutable after initialisation
  double sum = 0.0;
  for (std::size_t i = 0; i < kNodes.u.size(); ++i) {
    const double u = kNodes.u[i];
    sum += kNodes.c[i] * std::exp(-p * u) * u * u / kNodes.d[i];
  }
  return sum;
}

// Watson's lemma for p >= 40: p^2 R(p) ~ sum_k t_k, t_1 = 1/p, t_{k+1} = t_k (2k-1)(2k+1)/p^2,
// truncated at the smallest term (relative error ~ e^{-p}).
double StruveAsymptotic(double p) {
  double t = 1.0 / p, sum = 0.0;
  for (int k = 1; k < 200; ++k) {
    sum += t;
    const double next = t * (2.0 * k - 1.0) * (2.0 * k + 1.0) / (p * p);
    if (next >= t || next < 1e-18 * sum) break;
    t = next;
  }
  return sum;
}

}  // namespace

void GaussLegendre(int n, std::vector<double>* x, std::vector<double>* w) {
  x->assign(n, 0.0);
  w->assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0;
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    // Recompute the derivative at the converged node.
    double p0 = 1.0, p1 = z;
    for (int j = 2; j <= n; ++j) {
      const double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
      p0 = p1;
      p1 = p2;
    }
    dp = n * (z * p1 - p0) / (z * z - 1.0);
    (*x)[i] = -z;
    (*x)[n - 1 - i] = z;
    (*w)[i] = (*w)[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  if (n % 2 == 1) (*x)[n / 2] = 0.0;
}

cd TrailingKernelJ(double p) {
  if (!(p > 0.0)) return 1.0;
  const double re = p < 700.0 ? p * std::cyl_bessel_k(1.0, p) : 0.0;
  const double im = p < 40.0 ? -p * std::exp(-p) - p * p * StruveRemainder(p)
                             : -p * std::exp(-p) - StruveAsymptotic(p);
  return {re, im};
}

Eigen::MatrixXcd InducedDownwashMatrix(double semispan, double nu, WakeKernel kernel, int terms,
                                       int quadrature_points, const std::vector<double>& theta) {
  const int J = static_cast<int>(theta.size());
  const double L = semispan;
  Eigen::MatrixXcd D(J, terms);
  // Pseudo-steady part (Glauert): w/u = m sin(m theta) / (4 L sin theta).
  for (int j = 0; j < J; ++j) {
    const double st = std::sin(theta[j]);
    for (int n = 0; n < terms; ++n) {
      const double m = 2.0 * n + 1.0;
      D(j, n) = st > 1e-12 ? m * std::sin(m * theta[j]) / (4.0 * L * st) : m * m / (4.0 * L);
    }
  }
  if (kernel == WakeKernel::kPseudoSteady || nu <= 0.0) return D;

  // Remainder: (1/4pi) int_{-L}^{L} Gamma'(eta) F(y - eta) d eta, F(dy) = [J(nu|dy|) - 1]/dy,
  // = -(1/4pi) int_0^pi m cos(m t0) F(y - L cos t0) dt0 (d Gamma = m cos(m t0) dt0).
  std::vector<double> gx, gw;
  GaussLegendre(quadrature_points, &gx, &gw);
  std::vector<double> cosm(terms);
  for (int j = 0; j < J; ++j) {
    const double y = L * std::cos(theta[j]);
    std::vector<cd> acc(terms, 0.0);
    const double split = theta[j];
    const double lo[2] = {0.0, split}, hi[2] = {split, kPi};
    for (int side = 0; side < 2; ++side) {
      const double half = 0.5 * (hi[side] - lo[side]);
      if (half <= 0.0) continue;
      const double mid = 0.5 * (hi[side] + lo[side]);
      for (int q = 0; q < quadrature_points; ++q) {
        const double t0 = mid + half * gx[q];
        const double dy = y - L * std::cos(t0);
        const double ady = std::abs(dy);
        cd F;
        if (ady * nu < 1e-8) {
          F = cd(0.0, side == 0 ? nu : -nu);  // limit -i nu sgn(dy); dy < 0 for t0 < theta
        } else {
          F = (TrailingKernelJ(nu * ady) - 1.0) / dy;
        }
        const cd f = half * gw[q] * F;
        for (int n = 0; n < terms; ++n) {
          const double m = 2.0 * n + 1.0;
          acc[n] += m * std::cos(m * t0) * f;
        }
      }
    }
    for (int n = 0; n < terms; ++n) D(j, n) -= acc[n] / (4.0 * kPi);
  }
  return D;
}

}  // namespace aeromu::aero::lifting_line
