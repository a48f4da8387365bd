#include "core/aero/end_plate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/aero/lifting_line_kernel.h"

namespace aeromu::aero::lifting_line {
namespace {

constexpr double kPi = std::numbers::pi;

struct Filament {
  double y, z;
  cd kappa;  // strength, positive in the sense of a right-tip vortex of positive lift
};

// Kernel factor of a streamwise filament at lateral distance r.
cd Factor(WakeKernel kernel, double nu, double r) {
  return (kernel == WakeKernel::kPseudoSteady || nu <= 0.0) ? cd(1.0) : TrailingKernelJ(nu * r);
}

// Lifting-line velocity at (y, z) per unit strength of a filament at (y0, z0):
// downwash (-z) and sidewash (+y), kappa F(r) / (4 pi r^2) times (y0 - y, -(z - z0)).
void Induced(WakeKernel kernel, double nu, double y0, double z0, double y, double z, cd* down, cd* side) {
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
void SpanRule(double z_min_over_L, std::vector<double>* t, std::vector<double>* w) {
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

}  // namespace

StatusOr<EndPlateWake> EndPlateWake::Create(double semispan, double height, double nu, WakeKernel kernel,
                                            int terms, int panels) {
  if (!(std::isfinite(semispan) && semispan > 0.0)) return InvalidArgument("end plate: semispan must be > 0");
  if (!(std::isfinite(height) && height > 0.0)) return InvalidArgument("end plate: height must be > 0");
  if (!(std::isfinite(nu) && nu >= 0.0)) return InvalidArgument("end plate: nu must be >= 0");
  if (panels == 0) panels = 48 + static_cast<int>(std::ceil(64.0 * std::min(0.5 * height / semispan, 2.0)));
  if (terms < 1 || panels < 2) return InvalidArgument("end plate: terms >= 1 and panels >= 2 are needed");
  EndPlateWake p;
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
  // The wing's trailing vortices: position eta_q and strength per unit gamma_n, the same
  // for every panel (computed once rather than per panel).
  std::vector<double> eta(qt.size());
  Eigen::MatrixXd kappa(static_cast<Eigen::Index>(qt.size()), terms);
  for (std::size_t q = 0; q < qt.size(); ++q) {
    eta[q] = L * std::cos(qt[q]);
    for (int n = 0; n < terms; ++n) {
      const double m = 2.0 * n + 1.0;
      kappa(static_cast<Eigen::Index>(q), n) = qw[q] * m * std::cos(m * qt[q]);
    }
  }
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
      Induced(kernel, nu, eta[q], 0.0, L, zc, nullptr, &t);
      for (int n = 0; n < terms; ++n) rhs(i, n) -= kappa(static_cast<Eigen::Index>(q), n) * t;
    }
    // Constant: the tip circulation arrives at the junction.
    rhs(i, terms) = -at_edge[0];
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
  p.mu_ = lu.solve(rhs);
  if (!p.mu_.allFinite()) return NumericalIssue("end plate: the plate's sidewash system is singular");
  return p;
}

Eigen::MatrixXcd EndPlateWake::Downwash(const std::vector<double>& y) const {
  const int P = static_cast<int>(z_.size()) - 1, U = N_ + 1;
  Eigen::MatrixXcd D = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(y.size()), U);
  for (std::size_t j = 0; j < y.size(); ++j) {
    // Per unit strength at (L, z) with its mirror (z > 0) and the images at -L.
    auto down_at = [&](double z0, bool mirror) {
      cd w = 0.0, t = 0.0;
      Induced(kernel_, nu_, L_, z0, y[j], 0.0, &t, nullptr);
      w += (mirror ? 2.0 : 1.0) * t;  // (L, z0) and (L, -z0) give the same downwash on z = 0
      Induced(kernel_, nu_, -L_, z0, y[j], 0.0, &t, nullptr);
      w -= (mirror ? 2.0 : 1.0) * t;
      return w;
    };
    const cd junction = down_at(0.0, false);
    std::vector<cd> at_z(P + 1);
    for (int k = 1; k <= P; ++k) at_z[k] = down_at(z_[k], true);
    for (int n = 0; n < U; ++n) {
      const cd tip = n == N_ ? 1.0 : 0.0;
      cd w = (tip - 2.0 * mu_(0, n)) * junction;
      for (int k = 1; k < P; ++k) w += (mu_(k - 1, n) - mu_(k, n)) * at_z[k];
      w += mu_(P - 1, n) * at_z[P];
      D(static_cast<Eigen::Index>(j), n) = w;
    }
  }
  return D;
}

}  // namespace aeromu::aero::lifting_line
