// Generalised aerodynamic forces of the doublet lattice in the FE modes, per dynamic
// pressure, with the conventions of strip theory (aero/generalized_forces.h):
// generalised force on eta = q (A eta + a delta), e^{+i omega t}. The box pressures
// follow from D(nu) Delta Cp = w/U with w/U = i nu H + G (wing_lattice.h); each box's
// load Delta Cp q area acts at its quarter-chord mid-point, so
//   A = Z^T diag(area) Delta Cp_modes,  a = Z^T diag(area) Delta Cp_flap.
// Flap effectiveness eta with its convective lag (flap.effectiveness, _lag; the
// lifting line's form, aero/theodorsen.h FlapEffectiveness) scales the flap boxes'
// normalwash by eta(nu) = 1 - (1 - eta) exp(-i nu lag c_f): the flow turning the
// flap achieves. A lifting surface does not split circulatory and apparent-mass
// pressures, so the whole flap load scales (the lifting line scales the
// circulatory upwash only).
//
// With DlmOptions::dof_basis the box modes are those of the unit DOF vectors
// (H = H_dof Phi, Z = Z_dof Phi: the interpolation is linear in the DOFs), so
//   A = Phi^T K Phi,  K(nu) = Z_dof^T diag(area) D(nu)^-1 (i nu H_dof + G_dof),
// with K cached per lattice, FE mesh and frequency: a fit that re-solves the modes
// (masses, springs) pays one M-column product per frequency instead of a solve. The
// full flap's pressures D^-1 w_flap, in which no mode enters, are cached beside K.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <vector>

#include "core/aero/dlm/influence.h"
#include "core/aero/dlm/lattice_cache.h"
#include "core/aero/dlm/wing_lattice.h"
#include "core/common/status.h"
#include "core/structure/modal_model.h"
#include "core/structure/wing_structure.h"

namespace aeromu::dlm {

struct ModalForces {
  double k = 0.0;      ///< reference reduced frequency omega b_ref / u
  Eigen::MatrixXcd A;  ///< M x M [per Pa]
  Eigen::VectorXcd a;  ///< M [per rad of flap, per Pa]
};

/// The frequency-independent part of a wing's DLM (lattice, influence terms, mode
/// maps), built once and evaluated at many k; Compute is const and thread-safe.
class DlmWing {
 public:
  static StatusOr<DlmWing> Create(const structure::WingStructure& wing,
                                  const structure::ModalModel& modal, const DlmOptions& options);

  /// A(ik), a(ik) at k = omega b_ref / u >= 0.
  StatusOr<ModalForces> Compute(double k, double b_ref) const;
  /// Box pressures Delta Cp (N x (M+1)) at nu = omega/U.
  Eigen::MatrixXcd Pressures(double nu) const;
  /// Normalwash w/U of the flap rotation at nu, with the flap effectiveness (N).
  Eigen::VectorXcd FlapNormalwash(double nu) const;

  const WingLattice& lattice() const { return wl_; }
  const BoxModes& box_modes() const { return bm_; }

 private:
  DlmWing(WingLattice wl, BoxModes bm) : wl_(std::move(wl)), bm_(std::move(bm)) {}
  Eigen::MatrixXcd Solve(double nu, const Eigen::MatrixXcd& w) const;  // D(nu)^-1 w
  Eigen::MatrixXcd DofForces(double nu) const;                          // K(nu), on a cache miss
  double flap_effectiveness_ = 1.0, flap_lag_flap_chords_ = 0.0;
  WingLattice wl_;
  BoxModes bm_;
  // LatticeCache::Shared()'s: the whole lattice's, or (with an end plate) the bare
  // wing's bordered by the plate boxes (bordered_aic.h).
  std::shared_ptr<const InfluenceModel> influence_;
  std::shared_ptr<const BorderedInfluence> bordered_;
  std::vector<double> key_;  // the lattice's LatticeCache key
  Eigen::MatrixXd ZtS_;      // Z^T diag(area), M x N
  // dof_basis: the unit DOF vectors' box modes, Phi, and K's cache key (the
  // lattice's and the mesh's).
  bool dof_basis_ = false;
  BoxModes bm_dof_;
  Eigen::MatrixXd Phi_;
  std::vector<double> dof_key_;
  std::vector<double> flap_key_;  // the full flap's pressures' LatticeCache key; empty: not cached
  std::shared_ptr<const SteadyAicFactor> steady_lu_;  // LatticeCache::Shared()'s
};

}  // namespace aeromu::dlm
