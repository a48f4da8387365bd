// Planform-level lifting-line solver (docs/references.md, Lifting line, Eq. (5) of Borglund):
// collocation of the strip relation
//   Gamma/u = 2 pi b g(k_loc) (Q/u - w_i/u),   k_loc = k b(y)/b_ref,
// with Gamma/u = sum_n gamma_n phi_n(y) and w_i/u = sum_n gamma_n D_n(y) (lifting_line_kernel.h).
// Needs only the planform b(y) (and a, c for the loads), not a structural model, so the
// steady and unsteady wing-level checks can be made without one. Internal to lifting_line.cc.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/aero_settings.h"
#include "core/aero/end_plate.h"
#include "core/aero/lifting_line_kernel.h"
#include "core/aero/theodorsen.h"
#include "core/common/status.h"

namespace aeromu::aero::lifting_line {

/// Collocation stations theta_j (y_j = L cos theta_j), j = 1..N.
enum class Collocation {
  kMidpoint,  ///< theta_j = (2j-1) pi/(4N): excludes tip and root (Sclavounos/Bird). Default.
  kMulthopp, ///< theta_j = j pi/(2N): Multhopp-like, includes the root (theta_N = pi/2).
};

std::vector<double> CollocationTheta(int terms, Collocation scheme);

/// A half wing y in [0, L] on a reflection plane at y = 0.
struct Planform {
  double semispan = 0.0;                             ///< L [m]
  std::function<SectionGeometry(double y)> section;  ///< b [m], a, c at station y
  /// Total height of a flat end plate at the tip [m] (end_plate.h); 0 = none. With a
  /// plate the basis has a constant term after the N sines (terms() = N + 1).
  double end_plate_height = 0.0;
};

/// Basis function n of the circulation at theta: the sines phi_n for n < sines,
/// the constant tip term (end plate) for n = sines.
inline double BasisN(int n, int sines, double theta) { return n < sines ? PhiN(n, theta) : 1.0; }

struct SpanwiseOptions {
  int terms = 7;
  WakeKernel kernel = WakeKernel::kOscillatingTrailing;
  int quadrature_points = 64;
  Collocation collocation = Collocation::kMidpoint;
};

/// The collocation system at one reference reduced frequency k = omega b_ref/u:
///   sum_n [phi_n(y_j) + G_j D_n(y_j)] gamma_n = G_j Q_j/u,  G_j = 2 pi b_j g(k_loc,j),
/// at terms() stations (N, or N + 1 with an end plate, whose wake adds to D_n).
class SpanwiseSolver {
 public:
  static StatusOr<SpanwiseSolver> Create(const Planform& planform, double b_ref, double k,
                                         const SpanwiseOptions& options);
  /// The same from the sections at the stations CollocationTheta(terms(), options.collocation)
  /// (y_j = L cos theta_j) and, when given, the sines' downwash there (InducedDownwashMatrix of
  /// these stations, terms() x N, as downwash() has it before the plate's part is added).
  static StatusOr<SpanwiseSolver> Create(double semispan, double end_plate_height,
                                         const std::vector<SectionGeometry>& station_sections, double b_ref,
                                         double k, const SpanwiseOptions& options,
                                         const Eigen::MatrixXcd* sine_downwash = nullptr);

  const std::vector<double>& theta() const { return theta_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<SectionGeometry>& sections() const { return sections_; }
  /// Induced downwash per unit gamma at the collocation stations, terms() x terms().
  const Eigen::MatrixXcd& downwash() const { return D_; }
  double nu() const { return nu_; }
  int sines() const { return sines_; }  ///< N, the sine terms of Eq. (5)
  int terms() const { return static_cast<int>(D_.cols()); }
  /// The end plate's wake (null without a plate).
  const EndPlateWake* plate() const { return plate_ ? &*plate_ : nullptr; }

  /// gamma (N x R, [m]) for R right-hand sides; upwash(j, r) = Q/u at station j.
  Eigen::MatrixXcd Solve(const Eigen::MatrixXcd& upwash) const;
  /// Convenience: gamma for an upwash function Q/u(y).
  Eigen::VectorXcd Solve(const std::function<cd(double y, const SectionGeometry&)>& upwash) const;

 private:
  std::vector<double> theta_, y_;
  std::vector<SectionGeometry> sections_;
  Eigen::MatrixXcd D_;
  Eigen::VectorXcd G_;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
  double nu_ = 0.0;
  int sines_ = 0;
  std::optional<EndPlateWake> plate_;
};

/// Gamma/u = sum_n gamma_n BasisN(n, sines) at theta (sines < 0: all are sines).
cd CirculationAt(const Eigen::VectorXcd& gamma, double theta, int sines = -1);

/// Lift of the whole (two-sided) wing per dynamic pressure and per unit Q/u scale,
/// circulatory part only: L/q = 2 * int_0^L 2 (C/g)(k_loc) Gamma/u dy [m^2]. For k = 0 it is
/// 4 int Gamma/u dy = pi L gamma_1 (only phi_1 carries lift).
cd CirculatoryLift(const Planform& planform, double b_ref, double k, const Eigen::VectorXcd& gamma,
                   int points = 200);

}  // namespace aeromu::aero::lifting_line
