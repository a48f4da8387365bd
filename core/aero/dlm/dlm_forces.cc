#include "core/aero/dlm/dlm_forces.h"

#include <cmath>
#include <sstream>

namespace aeromu::dlm {
namespace {

Eigen::VectorXd BoxAreas(const Lattice& lattice) {
  Eigen::VectorXd area(static_cast<Eigen::Index>(lattice.boxes.size()));
  for (Eigen::Index j = 0; j < area.size(); ++j) area(j) = lattice.boxes[static_cast<std::size_t>(j)].area;
  return area;
}

}  // namespace

StatusOr<DlmWing> DlmWing::Create(const structure::WingStructure& wing,
                                  const structure::ModalModel& modal, const DlmOptions& options) {
  AEROMU_ASSIGN_OR_RETURN(WingLattice wl, BuildWingLattice(wing, options));
  AEROMU_ASSIGN_OR_RETURN(BoxModes bm, ComputeBoxModes(wing, modal, wl));
  DlmWing out(std::move(wl), std::move(bm));
  out.key_ = LatticeCache::Key(out.wl_.lattice);
  const int N = static_cast<int>(out.wl_.lattice.boxes.size());
  // The plate boxes follow the wing's (wing_lattice.h), whose lattice is the bare wing's.
  const int n_wing = out.wl_.strips * out.wl_.chordwise;
  if (n_wing < N) {
    AEROMU_ASSIGN_OR_RETURN(out.bordered_, LatticeCache::Shared().Bordered(out.key_, out.wl_.lattice, n_wing));
    out.steady_lu_ = LatticeCache::Shared().SteadyFactor(out.key_, [&] { return out.bordered_->SteadyAic(); });
  } else {
    AEROMU_ASSIGN_OR_RETURN(out.influence_, LatticeCache::Shared().Influence(out.key_, out.wl_.lattice));
    out.steady_lu_ = LatticeCache::Shared().SteadyFactor(out.key_, [&] { return out.influence_->SteadyAic(); });
  }
  out.ZtS_ = out.bm_.Z.transpose() * BoxAreas(out.wl_.lattice).asDiagonal();
  if (wing.flap) {
    out.flap_effectiveness_ = wing.flap->effectiveness;
    out.flap_lag_flap_chords_ = wing.flap->effectiveness_lag;
  }
  if (options.dof_basis) {
    structure::ModalModel unit;  // what ShapeAt and ModeSlopesAt read: the mesh, its DOFs, Phi = I
    unit.node_y = modal.node_y;
    unit.root_slope_free = modal.root_slope_free;
    unit.root_twist_free = modal.root_twist_free;
    unit.store_dofs = modal.store_dofs;  // no aerodynamic load: their columns are zero
    unit.Phi = Eigen::MatrixXd::Identity(modal.Phi.rows(), modal.Phi.rows());
    unit.omega = Eigen::VectorXd::Zero(modal.Phi.rows());  // num_modes()
    AEROMU_ASSIGN_OR_RETURN(out.bm_dof_, ComputeBoxModes(wing, unit, out.wl_));
    out.dof_basis_ = true;
    out.Phi_ = modal.Phi;
    out.dof_key_ = out.key_;
    out.dof_key_.push_back(static_cast<double>(out.key_.size()));  // the lengths: one reading only
    out.dof_key_.push_back(static_cast<double>(modal.node_y.size()));
    out.dof_key_.insert(out.dof_key_.end(), modal.node_y.data(), modal.node_y.data() + modal.node_y.size());
    out.dof_key_.push_back(modal.root_slope_free ? 1.0 : 0.0);
    out.dof_key_.push_back(modal.root_twist_free ? 1.0 : 0.0);
    out.dof_key_.push_back(static_cast<double>(modal.store_dofs));
    // The full flap's pressures solve D(nu) for its normalwash, which no mode enters:
    // keyed on the lattice and the flap's box columns (-1 keeps it apart from dof_key_).
    // A flap of other effectiveness is solved at each build: a fit of the effectiveness
    // would fill the cache with entries for one value each.
    if (out.flap_effectiveness_ == 1.0) {
      const int M = static_cast<int>(out.bm_.Z.cols());
      out.flap_key_ = out.key_;
      out.flap_key_.push_back(-1.0);
      for (const Eigen::VectorXd& v : {Eigen::VectorXd(out.bm_.H.col(M)), Eigen::VectorXd(out.bm_.G.col(M))})
        out.flap_key_.insert(out.flap_key_.end(), v.data(), v.data() + v.size());
    }
  }
  return out;
}

Eigen::VectorXcd DlmWing::FlapNormalwash(double nu) const {
  const int M = static_cast<int>(bm_.Z.cols());
  Eigen::VectorXcd w = cd(0.0, nu) * bm_.H.col(M).cast<cd>() + bm_.G.col(M).cast<cd>();
  if (flap_effectiveness_ != 1.0)
    for (Eigen::Index j = 0; j < w.size(); ++j)
      w(j) *= 1.0 - (1.0 - flap_effectiveness_) * std::exp(cd(0.0, -nu * flap_lag_flap_chords_ * bm_.flap_chord_m(j)));
  return w;
}

Eigen::MatrixXcd DlmWing::Solve(double nu, const Eigen::MatrixXcd& w) const {
  if (nu == 0.0) return steady_lu_->solve(w.real()).cast<cd>();
  if (bordered_) return LatticeCache::Shared().BorderedFactorAt(key_, *bordered_, nu)->solve(w);
  return LatticeCache::Shared().Factor(key_, *influence_, nu)->solve(w);
}

Eigen::MatrixXcd DlmWing::DofForces(double nu) const {
  const Eigen::Index D = bm_dof_.Z.cols();
  const Eigen::MatrixXcd w = cd(0.0, nu) * bm_dof_.H.leftCols(D).cast<cd>() + bm_dof_.G.leftCols(D).cast<cd>();
  const Eigen::MatrixXd ZtS = bm_dof_.Z.transpose() * BoxAreas(wl_.lattice).asDiagonal();
  return ZtS.cast<cd>() * Solve(nu, w);
}

Eigen::MatrixXcd DlmWing::Pressures(double nu) const {
  Eigen::MatrixXcd w(bm_.H.rows(), bm_.H.cols());
  const int M = static_cast<int>(bm_.Z.cols());
  w.leftCols(M) = cd(0.0, nu) * bm_.H.leftCols(M).cast<cd>() + bm_.G.leftCols(M).cast<cd>();
  w.col(M) = FlapNormalwash(nu);
  return Solve(nu, w);
}

StatusOr<ModalForces> DlmWing::Compute(double k, double b_ref) const {
  if (!(std::isfinite(k) && k >= 0.0) || !(std::isfinite(b_ref) && b_ref > 0.0)) {
    std::ostringstream os;
    os << "doublet lattice: k = " << k << ", b_ref = " << b_ref << ": need k >= 0 and b_ref > 0";
    return InvalidArgument(os.str());
  }
  const int M = static_cast<int>(bm_.Z.cols());
  ModalForces f;
  f.k = k;
  const double nu = k / b_ref;
  if (dof_basis_) {
    const std::shared_ptr<const Eigen::MatrixXcd> K =
        LatticeCache::Shared().DofForces(dof_key_, nu, [&] { return DofForces(nu); });
    auto flap = [&] { return Eigen::MatrixXcd(Solve(nu, FlapNormalwash(nu))); };
    const std::shared_ptr<const Eigen::MatrixXcd> dcp_flap =
        flap_key_.empty() ? std::make_shared<const Eigen::MatrixXcd>(flap())
                          : LatticeCache::Shared().DofForces(flap_key_, nu, flap);
    if (!K->allFinite() || !dcp_flap->allFinite()) return Internal("doublet lattice: singular influence matrix");
    f.A = Phi_.transpose().cast<cd>() * (*K) * Phi_.cast<cd>();
    f.a = ZtS_.cast<cd>() * dcp_flap->col(0);
    return f;
  }
  const Eigen::MatrixXcd dcp = Pressures(nu);
  if (!dcp.allFinite()) return Internal("doublet lattice: singular influence matrix");
  const Eigen::MatrixXcd F = ZtS_.cast<cd>() * dcp;  // M x (M+1)
  f.A = F.leftCols(M);
  f.a = F.col(M);
  return f;
}

}  // namespace aeromu::dlm
