// The candidates' physical ranges (candidate_effects.h) follow the wing they are
// fitted to where the physics scales with it: the added mass with the beam's own
// mass, the root springs with EI/L and GJ/L, the plate with the chord; the mounted store
// writes its model-file entry and vanishes at its null.
#include <gtest/gtest.h>

#include "core/aeroelastic/wing_system.h"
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

// The mounted store writes one [[structure.mounted_stores]] entry (SpecFor order:
// mount frequency, mass, mount damping, y, x); at its null (the lightest mass on the
// stiffest mount) the in-vacuum frequencies are the nominal's to the store's 2 g on a
// 4.5 kg beam (< 1e-3), and its mass range is the added mass's.
TEST(CandidateEffects, MountedStoreWritesTheStoreAndVanishesAtItsNull) {
  const aeroelastic::WingModel m = testing::KthModel();
  const EffectSpec s = SpecFor(Effect::kMountedStore, m);
  ASSERT_EQ(s.params.size(), 5u);
  EXPECT_EQ(s.params[0].name, "mount_frequency_hz");
  EXPECT_TRUE(s.rebuilds);
  const ParamSpec mass = Param(s, "mass_kg"), added = Param(SpecFor(Effect::kAddedMass, m), "mass_kg");
  EXPECT_EQ(mass.lo, added.lo);
  EXPECT_EQ(mass.hi, added.hi);
  aeroelastic::WingModel with = m;
  ASSERT_TRUE(ApplyEffect(Effect::kMountedStore, {6.0, 0.1, 0.03, 1.5, 0.12}, &with).ok());
  ASSERT_EQ(with.structure.mounted_stores.size(), 1u);
  const structure::MountedStore& st = with.structure.mounted_stores[0];
  EXPECT_EQ(st.mount_frequency_hz, 6.0);
  EXPECT_EQ(st.mass, 0.1);
  EXPECT_EQ(st.mount_damping_ratio, 0.03);
  EXPECT_EQ(st.y, 1.5);
  EXPECT_EQ(st.x, 0.12);
  std::vector<double> null;
  for (const ParamSpec& p : s.params) null.push_back(p.null_value);
  aeroelastic::WingModel at_null = m;
  ASSERT_TRUE(ApplyEffect(Effect::kMountedStore, null, &at_null).ok());
  auto a = aeroelastic::BuildModalModel(m), b = aeroelastic::BuildModalModel(at_null);
  ASSERT_TRUE(a.ok() && b.ok()) << b.status();
  ASSERT_EQ(b->num_modes(), a->num_modes() + 1);
  for (int j = 0; j < a->num_modes(); ++j) EXPECT_NEAR(b->omega(j) / a->omega(j), 1.0, 1e-3) << j;
  EXPECT_FALSE(ApplyEffect(Effect::kMountedStore, {6.0, 0.1}, &with).ok());
}

}  // namespace
}  // namespace aeromu::diagnosis
