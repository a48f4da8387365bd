// The DLM's forces through the per-DOF solve (DlmOptions::dof_basis, dlm_forces.h)
// against the direct solve with the mode shapes: A = Phi^T K Phi holds because the
// box displacements interpolate the FE DOFs linearly, so the two agree to rounding
// (1e-11 of the largest entry) on a clamped wing, with root springs (two more free
// DOFs), with an end plate (the plate boxes follow the tip slope) and with a lagged
// flap effectiveness (the flap column is solved as before), and with a mounted
// store (its DOF carries no load; one more mode). A second wing of other
// masses on the same lattice is served the first one's K and still agrees; a
// flap of another effectiveness on that lattice is not served the full flap's
// cached pressures.
#include <gtest/gtest.h>

#include "core/aero/dlm/dlm_forces.h"
#include "core/structure/modal_analysis.h"
#include "tests/core/aero/dlm/rectangle_wing.h"

namespace aeromu::dlm {
namespace {

structure::WingStructure FlappedRectangle() {
  structure::WingStructure w = testing::Rectangle(1.6, 0.35);
  w.flap = structure::Flap{0.4, 1.2, 0.8, 0.0, std::nullopt, std::nullopt};
  return w;
}

double Mismatch(const structure::WingStructure& w, double plate_height_m, double k) {
  const structure::ModalModel modal = *structure::ComputeModalModel(w);
  DlmOptions o;
  o.panels_chordwise = 6;
  o.panels_spanwise = 10;
  o.end_plate_height_m = plate_height_m;
  const ModalForces direct = *(*DlmWing::Create(w, modal, o)).Compute(k, 0.175);
  o.dof_basis = true;
  const ModalForces dof = *(*DlmWing::Create(w, modal, o)).Compute(k, 0.175);
  const double scale = std::max(direct.A.cwiseAbs().maxCoeff(), direct.a.cwiseAbs().maxCoeff());
  return std::max((dof.A - direct.A).cwiseAbs().maxCoeff(), (dof.a - direct.a).cwiseAbs().maxCoeff()) / scale;
}

TEST(DofBasis, GivesTheDirectSolvesForcesOnAClampedWing) {
  for (double k : {0.0, 0.3, 1.5}) EXPECT_LT(Mismatch(FlappedRectangle(), 0.0, k), 1e-11) << "k " << k;
}

TEST(DofBasis, GivesTheDirectSolvesForcesWithRootSpringsAPlateAndALaggedFlap) {
  structure::WingStructure w = FlappedRectangle();
  w.root_bending_stiffness = 80.0;
  w.root_torsion_stiffness = 40.0;
  EXPECT_LT(Mismatch(w, 0.0, 0.4), 1e-11) << "root springs";
  EXPECT_LT(Mismatch(FlappedRectangle(), 0.3, 0.4), 1e-11) << "end plate";
  structure::WingStructure lag = FlappedRectangle();
  lag.flap->effectiveness = 0.7;
  lag.flap->effectiveness_lag = 1.5;
  EXPECT_LT(Mismatch(lag, 0.0, 0.4), 1e-11) << "flap effectiveness";
  structure::WingStructure store = FlappedRectangle();
  store.mounted_stores.push_back({1.5, 0.1, 0.05, 4.0, 0.03});
  EXPECT_LT(Mismatch(store, 0.0, 0.4), 1e-11) << "mounted store";
}

TEST(DofBasis, AnotherMassOnTheSameLatticeReusesKAndStillAgrees) {
  structure::WingStructure w = FlappedRectangle();
  EXPECT_LT(Mismatch(w, 0.0, 0.8), 1e-11);
  for (auto& s : w.stations) s.mass *= 1.3;  // other modes, the same lattice and mesh
  EXPECT_LT(Mismatch(w, 0.0, 0.8), 1e-11);
}

TEST(DofBasis, AFlapOfOtherEffectivenessIsNotServedTheFirstFlapsPressures) {
  structure::WingStructure w = FlappedRectangle();
  EXPECT_LT(Mismatch(w, 0.0, 0.6), 1e-11);  // caches the full flap's pressures at this k
  w.flap->effectiveness = 0.6;
  w.flap->effectiveness_lag = 0.8;
  EXPECT_LT(Mismatch(w, 0.0, 0.6), 1e-11);
}

}  // namespace
}  // namespace aeromu::dlm
