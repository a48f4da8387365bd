#include "core/aero/dlm/dlm_forces.h"

#include <cmath>
#include <sstream>

namespace aeromu::dlm {

StatusOr<DlmWing> DlmWing::Create(const structure::WingStructure& wing,
                                  const structure::ModalModel& modal, const DlmOptions& options) {
  AEROMU_ASSIGN_OR_RETURN(WingLattice wl, BuildWingLattice(wing, options));
  AEROMU_ASSIGN_OR_RETURN(BoxModes bm, ComputeBoxModes(wing, modal, wl));
  std::vector<double> key = LatticeCache::Key(wl.lattice);
  AEROMU_ASSIGN_OR_RETURN(std::shared_ptr<const InfluenceModel> inf, LatticeCache::Shared().Influence(key, wl.lattice));
  DlmWing out(std::move(wl), std::move(bm), std::move(inf));
  out.key_ = std::move(key);
  const int N = static_cast<int>(out.wl_.lattice.boxes.size());
  Eigen::VectorXd area(N);
  for (int j = 0; j < N; ++j) area(j) = out.wl_.lattice.boxes[j].area;
  out.ZtS_ = out.bm_.Z.transpose() * area.asDiagonal();
  out.steady_lu_.compute(out.influence_->SteadyAic());
  if (wing.flap) {
    out.flap_effectiveness_ = wing.flap->effectiveness;
    out.flap_lag_flap_chords_ = wing.flap->effectiveness_lag;
  }
  return out;
}

Eigen::MatrixXcd DlmWing::Pressures(double nu) const {
  Eigen::MatrixXcd w = cd(0.0, nu) * bm_.H.cast<cd>() + bm_.G.cast<cd>();
  const int M = static_cast<int>(bm_.Z.cols());
  if (flap_effectiveness_ != 1.0)
    for (Eigen::Index j = 0; j < w.rows(); ++j)
      w(j, M) *= 1.0 - (1.0 - flap_effectiveness_) * std::exp(cd(0.0, -nu * flap_lag_flap_chords_ * bm_.flap_chord_m(j)));
  if (nu == 0.0) return steady_lu_.solve(w.real()).cast<cd>();
  return LatticeCache::Shared().Factor(key_, *influence_, nu)->solve(w);
}

StatusOr<ModalForces> DlmWing::Compute(double k, double b_ref) const {
  if (!(std::isfinite(k) && k >= 0.0) || !(std::isfinite(b_ref) && b_ref > 0.0)) {
    std::ostringstream os;
    os << "doublet lattice: k = " << k << ", b_ref = " << b_ref << ": need k >= 0 and b_ref > 0";
    return InvalidArgument(os.str());
  }
  const Eigen::MatrixXcd dcp = Pressures(k / b_ref);
  if (!dcp.allFinite()) return Internal("doublet lattice: singular influence matrix");
  const int M = static_cast<int>(bm_.Z.cols());
  ModalForces f;
  f.k = k;
  const Eigen::MatrixXcd F = ZtS_.cast<cd>() * dcp;  // M x (M+1)
  f.A = F.leftCols(M);
  f.a = F.col(M);
  return f;
}

}  // namespace aeromu::dlm
