// The bordered influence matrix (bordered_aic.h) against the whole lattice's: its
// blocks are the entries InfluenceModel::Create gives (bit for bit: same kernel
// samples, same sums), and the Schur-complement solve of a wing with an end plate
// gives the box pressures of one LU of the whole matrix to rounding (1e-10 of the
// largest pressure: the Schur complement of a diagonally dominant plate block).
#include <gtest/gtest.h>

#include "core/aero/dlm/bordered_aic.h"
#include "core/aero/dlm/dlm_forces.h"
#include "core/structure/modal_analysis.h"
#include "tests/core/aero/dlm/rectangle_wing.h"

namespace aeromu::dlm {
namespace {

using cd = std::complex<double>;

structure::WingStructure FlappedRectangle() {
  structure::WingStructure w = testing::Rectangle(1.2, 0.3);
  w.flap = structure::Flap{0.3, 1.0, 0.8, 0.0, std::nullopt, std::nullopt};
  return w;
}

DlmOptions WithPlate(double height_m) {
  DlmOptions o;
  o.panels_chordwise = 6;
  o.panels_spanwise = 10;
  o.end_plate_height_m = height_m;
  return o;
}

TEST(InfluenceModel, ABlockHasTheWholeLatticesEntries) {
  const WingLattice wl = *BuildWingLattice(FlappedRectangle(), WithPlate(0.4));
  const int N = static_cast<int>(wl.lattice.boxes.size()), n = wl.strips * wl.chordwise;
  ASSERT_GT(N, n);
  const InfluenceModel whole = *InfluenceModel::Create(wl.lattice);
  const InfluenceModel cols = *InfluenceModel::CreateBlock(wl.lattice, {0, N}, {n, N});
  const InfluenceModel rows = *InfluenceModel::CreateBlock(wl.lattice, {n, N}, {0, n});
  for (double nu : {0.0, 1.3, 7.0}) {
    const Eigen::MatrixXcd D = whole.Aic(nu);
    EXPECT_EQ((cols.Aic(nu) - D.rightCols(N - n)).cwiseAbs().maxCoeff(), 0.0) << "nu " << nu;
    EXPECT_EQ((rows.Aic(nu) - D.bottomLeftCorner(N - n, n)).cwiseAbs().maxCoeff(), 0.0) << "nu " << nu;
  }
}

TEST(InfluenceModel, ABlockOutsideTheLatticeIsAnError) {
  const WingLattice wl = *BuildWingLattice(FlappedRectangle(), WithPlate(0.0));
  const int N = static_cast<int>(wl.lattice.boxes.size());
  const auto bad = InfluenceModel::CreateBlock(wl.lattice, {0, N + 1}, {0, N});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("box range"), std::string::npos) << bad.status();
  EXPECT_FALSE(InfluenceModel::CreateBlock(wl.lattice, {3, 3}, {0, N}).ok());
}

TEST(BorderedAic, PlatePressuresAreThoseOfOneLuOfTheWholeMatrix) {
  const structure::WingStructure w = FlappedRectangle();
  const structure::ModalModel modal = *structure::ComputeModalModel(w);
  for (double h : {0.1, 0.4}) {
    const DlmWing dw = *DlmWing::Create(w, modal, WithPlate(h));
    const WingLattice& wl = dw.lattice();
    ASSERT_GT(wl.plate_rows, 0);
    const InfluenceModel whole = *InfluenceModel::Create(wl.lattice);
    const BoxModes& bm = dw.box_modes();
    for (double nu : {0.0, 0.7, 3.0, 12.0}) {
      const Eigen::MatrixXcd rhs = cd(0.0, nu) * bm.H.cast<cd>() + bm.G.cast<cd>();
      const Eigen::MatrixXcd direct = Eigen::PartialPivLU<Eigen::MatrixXcd>(whole.Aic(nu)).solve(rhs);
      const double err = (dw.Pressures(nu) - direct).cwiseAbs().maxCoeff();
      EXPECT_LT(err, 1e-10 * direct.cwiseAbs().maxCoeff()) << "h " << h << " nu " << nu;
    }
  }
}

TEST(BorderedAic, ThePlateLatticeSharesTheBareWingsFactors) {
  const structure::WingStructure w = FlappedRectangle();
  const structure::ModalModel modal = *structure::ComputeModalModel(w);
  const WingLattice plate = *BuildWingLattice(w, WithPlate(0.3));
  const WingLattice bare = *BuildWingLattice(w, WithPlate(0.0));
  const int n = plate.strips * plate.chordwise;
  EXPECT_EQ(LatticeCache::Key(BaseLattice(plate.lattice, n)), LatticeCache::Key(bare.lattice));
  LatticeCache cache(std::size_t{64} << 20);
  const auto b = *cache.Bordered(LatticeCache::Key(plate.lattice), plate.lattice, n);
  EXPECT_EQ(b->base.get(), cache.Influence(LatticeCache::Key(bare.lattice), bare.lattice)->get());
  EXPECT_EQ(b->m(), static_cast<int>(plate.lattice.boxes.size()) - n);
  EXPECT_FALSE(cache.Bordered(LatticeCache::Key(bare.lattice), bare.lattice,
                              static_cast<int>(bare.lattice.boxes.size())).ok());
}

}  // namespace
}  // namespace aeromu::dlm
