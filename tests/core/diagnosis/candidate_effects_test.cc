// The candidates' physical ranges (candidate_effects.h) follow the wing they are
// fitted to where the physics scales with it: the added mass with the beam's own
// mass, the root springs with EI/L and GJ/L, the plate with the chord.
#include <gtest/gtest.h>

#include "core/diagnosis/candidate_effects.h"
#include "tests/common/kth_model.h"

namespace aeromu::diagnosis {
namespace {

const ParamSpec& Param(const EffectSpec& s, const std::string& name) {
  for (const auto& p : s.params)
    if (p.name == name) return p;
  ADD_FAILURE() << "no parameter " << name;
  return s.params.front();
}

aeroelastic::WingModel Scaled(double mass_factor) {
  aeroelastic::WingModel m = testing::KthModel();
  for (auto& st : m.structure.stations) st.mass *= mass_factor;
  return m;
}

TEST(CandidateEffects, AddedMassRangeIsTheLabWingsAndWidensWithTheBeamsMass) {
  // The lab wing's beam: 2.80168 kg/m over 1.6 m = 4.48 kg; 2 g - 0.4 kg, start 30 g.
  const ParamSpec kth = Param(SpecFor(Effect::kAddedMass, testing::KthModel()), "mass_kg");
  EXPECT_DOUBLE_EQ(kth.lo, 0.002);
  EXPECT_DOUBLE_EQ(kth.hi, 0.4);
  EXPECT_DOUBLE_EQ(kth.start, 0.03);
  EXPECT_DOUBLE_EQ(kth.null_value, kth.lo);
  // Ten times heavier (44.8 kg): up to 8.5 % of it, the start at 0.65 %.
  const ParamSpec heavy = Param(SpecFor(Effect::kAddedMass, Scaled(10.0)), "mass_kg");
  EXPECT_DOUBLE_EQ(heavy.lo, 0.002);
  EXPECT_NEAR(heavy.hi, 0.085 * 44.82688, 1e-9);
  EXPECT_NEAR(heavy.start, 6.5e-3 * 44.82688, 1e-9);
  // Ten times lighter (0.448 kg): down to 0.045 % of it.
  const ParamSpec light = Param(SpecFor(Effect::kAddedMass, Scaled(0.1)), "mass_kg");
  EXPECT_NEAR(light.lo, 4.5e-4 * 0.4482688, 1e-12);
  EXPECT_DOUBLE_EQ(light.hi, 0.4);
  EXPECT_DOUBLE_EQ(light.start, 0.03);
}

TEST(CandidateEffects, RootSpringsScaleWithTheRootSectionsStiffness) {
  aeroelastic::WingModel m = testing::KthModel();
  const ParamSpec kb = Param(SpecFor(Effect::kRootFlexibility, m), "root_bending_stiffness");
  EXPECT_NEAR(kb.lo, 0.5 * 48.72 / 1.6, 1e-9);  // half of EI/L
  for (auto& st : m.structure.stations) st.EI *= 4.0;
  const ParamSpec kb4 = Param(SpecFor(Effect::kRootFlexibility, m), "root_bending_stiffness");
  EXPECT_NEAR(kb4.lo, 4.0 * kb.lo, 1e-9);
  EXPECT_NEAR(kb4.hi, 4.0 * kb.hi, 1e-6);
}

}  // namespace
}  // namespace aeromu::diagnosis
