// The physical-effect keys of model-format.md ("Physical effects beyond the
// paper's model"): parsed into the core structs, bad values named by key, and
// the model writer's round trip write -> read = the same model (bundled models
// and a model with every effect).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/aeroelastic/physical_effects.h"
#include "core/io/model_file.h"
#include "core/io/model_writer.h"

namespace aeromu::io {
namespace {

const char* kBase = R"(
name = "plate"
[structure]
semispan = 1.0
elements = 8
modes = 4
modal_damping = 0.01
[[structure.stations]]
y = 0.0
chord = 0.3
elastic_axis = 0.4
mass_axis = 0.5
mass = 2.0
inertia = 0.02
EI = 50.0
GJ = 30.0
[[structure.stations]]
y = 1.0
chord = 0.3
elastic_axis = 0.4
mass_axis = 0.5
mass = 2.0
inertia = 0.02
EI = 50.0
GJ = 30.0
[flap]
y_start = 0.2
y_end = 0.8
hinge = 0.8
[[sensors]]
name = "y1"
y = 0.9
x = 0.05
[[sensors]]
name = "y2"
y = 0.5
x = 0.25
[aero]
theory = "lifting-line"
density = 1.2
terms = 5
)";

// Every effect of the contract's example block, in place.
std::string WithEveryEffect() {
  std::string t = kBase;
  auto put = [&t](const std::string& after, const std::string& text) {
    const auto pos = t.find(after);
    EXPECT_NE(pos, std::string::npos) << after;
    t.insert(pos + after.size(), text);
  };
  put("modal_damping = 0.01\n", "root_bending_stiffness = 4000.0\nroot_torsion_stiffness = 2800.0\n");
  put("hinge = 0.8\n", "effectiveness = 0.7\neffectiveness_lag = 1.5\n");
  put("name = \"y2\"\ny = 0.5\nx = 0.25\n", "delay_s = 0.006\ndelay_spread_s = 0.003\n");
  put("terms = 5\n", "end_plate_height = 0.12\nblockage = 0.03\n"
                     "panels_chordwise = 10\npanels_spanwise = 30\nchordwise_spacing = \"cosine\"\n"
                     "spanwise_spacing = \"cosine\"\n");
  t.replace(t.find("modal_damping = 0.01"), 20, "modal_damping = [0.004, 0.006, 0.004]");
  t.insert(t.find("[flap]\n"), "[[structure.mounted_stores]]\ny = 0.95\nx = 0.1\nmass = 0.08\n"
                                  "mount_frequency_hz = 6.5\nmount_damping_ratio = 0.03\n");
  t += "[actuator]\nnatural_frequency_hz = 15.0\ndamping_ratio = 0.7\ndelay_s = 0.002\n";
  return t;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

void ExpectErrorNaming(const std::string& text, const std::string& key) {
  const auto m = ParseModel(text, "test.toml");
  ASSERT_FALSE(m.ok()) << "expected an error naming " << key;
  EXPECT_EQ(m.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(m.status().message().find(key), std::string::npos) << m.status().message();
}

// Field-by-field equality of two models (the structs have no operator==; the
// content hash covers every value, and a few fields are compared directly too).
void ExpectSameModel(const aeroelastic::WingModel& a, const aeroelastic::WingModel& b) {
  EXPECT_EQ(ModelContentHash(a), ModelContentHash(b));
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.structure.modal_damping, b.structure.modal_damping);
  EXPECT_EQ(a.structure.root_bending_stiffness, b.structure.root_bending_stiffness);
  EXPECT_EQ(a.structure.root_torsion_stiffness, b.structure.root_torsion_stiffness);
  ASSERT_EQ(a.structure.stations.size(), b.structure.stations.size());
  for (std::size_t i = 0; i < a.structure.stations.size(); ++i) {
    EXPECT_EQ(a.structure.stations[i].elastic_axis, b.structure.stations[i].elastic_axis);
    EXPECT_EQ(a.structure.stations[i].inertia, b.structure.stations[i].inertia);
  }
  ASSERT_EQ(a.structure.mounted_stores.size(), b.structure.mounted_stores.size());
  for (std::size_t i = 0; i < a.structure.mounted_stores.size(); ++i) {
    EXPECT_EQ(a.structure.mounted_stores[i].mass, b.structure.mounted_stores[i].mass);
    EXPECT_EQ(a.structure.mounted_stores[i].mount_frequency_hz, b.structure.mounted_stores[i].mount_frequency_hz);
    EXPECT_EQ(a.structure.mounted_stores[i].mount_damping_ratio, b.structure.mounted_stores[i].mount_damping_ratio);
  }
  ASSERT_EQ(a.structure.sensors.size(), b.structure.sensors.size());
  for (std::size_t i = 0; i < a.structure.sensors.size(); ++i) {
    EXPECT_EQ(a.structure.sensors[i].delay_s, b.structure.sensors[i].delay_s);
    EXPECT_EQ(a.structure.sensors[i].delay_spread_s, b.structure.sensors[i].delay_spread_s);
  }
  EXPECT_EQ(a.structure.flap.has_value(), b.structure.flap.has_value());
  if (a.structure.flap && b.structure.flap) {
    EXPECT_EQ(a.structure.flap->effectiveness, b.structure.flap->effectiveness);
    EXPECT_EQ(a.structure.flap->effectiveness_lag, b.structure.flap->effectiveness_lag);
    EXPECT_EQ(a.structure.flap->mass_axis, b.structure.flap->mass_axis);
  }
  EXPECT_EQ(a.actuator, b.actuator);
  EXPECT_EQ(a.aero.end_plate_height_m, b.aero.end_plate_height_m);
  EXPECT_EQ(a.aero.blockage, b.aero.blockage);
  EXPECT_EQ(a.aero.reference_semichord, b.aero.reference_semichord);
  EXPECT_EQ(a.aero.kernel, b.aero.kernel);
  EXPECT_EQ(a.aero.induced_apparent_mass, b.aero.induced_apparent_mass);
}

TEST(PhysicalEffectsFile, ReadsEveryEffectKey) {
  const auto m = ParseModel(WithEveryEffect());
  ASSERT_TRUE(m.ok()) << m.status();
  const auto& w = m->structure;
  EXPECT_EQ(w.modal_damping, (std::vector<double>{0.004, 0.006, 0.004}));
  EXPECT_EQ(w.ModalDamping(3), 0.004);  // missing tail = last value
  EXPECT_EQ(w.root_bending_stiffness, 4000.0);
  EXPECT_EQ(w.root_torsion_stiffness, 2800.0);
  ASSERT_EQ(w.mounted_stores.size(), 1u);
  EXPECT_EQ(w.mounted_stores[0].y, 0.95);
  EXPECT_EQ(w.mounted_stores[0].x, 0.1);
  EXPECT_EQ(w.mounted_stores[0].mass, 0.08);
  EXPECT_EQ(w.mounted_stores[0].mount_frequency_hz, 6.5);
  EXPECT_EQ(w.mounted_stores[0].mount_damping_ratio, 0.03);
  EXPECT_EQ(w.KeptModes(), 5);
  EXPECT_EQ(w.flap->effectiveness, 0.7);
  EXPECT_EQ(w.flap->effectiveness_lag, 1.5);
  EXPECT_EQ(w.sensors[0].delay_s, 0.0);
  EXPECT_EQ(w.sensors[1].delay_s, 0.006);
  ASSERT_TRUE(m->actuator.has_value());
  EXPECT_EQ(m->actuator->natural_frequency_hz, 15.0);
  EXPECT_EQ(m->actuator->damping_ratio, 0.7);
  EXPECT_EQ(m->actuator->delay_s, 0.002);
  EXPECT_EQ(m->aero.end_plate_height_m, 0.12);
  EXPECT_EQ(m->aero.blockage, 0.03);
  // Provenance lists all of them by model-file key.
  const auto effects = aeroelastic::ActiveEffects(*m);
  std::vector<std::string> keys;
  for (const auto& e : effects) keys.push_back(e.first);
  EXPECT_EQ(keys, (std::vector<std::string>{"structure.modal_damping", "structure.root_bending_stiffness",
                                            "structure.root_torsion_stiffness", "structure.mounted_stores[0]",
                                            "actuator.natural_frequency_hz",
                                            "actuator.damping_ratio", "actuator.delay_s", "flap.effectiveness",
                                            "flap.effectiveness_lag", "sensors.y2.delay_s", "sensors.y2.delay_spread_s",
                                            "aero.end_plate_height",
                                            "aero.blockage"}));
  // The paper's model has none.
  EXPECT_TRUE(aeroelastic::ActiveEffects(*ParseModel(kBase)).empty());
}

TEST(PhysicalEffectsFile, BadValuesAreNamedByKey) {
  const std::string t = WithEveryEffect();
  ExpectErrorNaming(Replace(t, "[0.004, 0.006, 0.004]", "[0.004, 1.5]"), "structure.modal_damping[1]");
  ExpectErrorNaming(Replace(t, "[0.004, 0.006, 0.004]", "[]"), "structure.modal_damping");
  ExpectErrorNaming(Replace(t, "[0.004, 0.006, 0.004]", "[0.004, \"x\"]"), "structure.modal_damping[1]");
  // 4 modes and the store's own: at most 5 values.
  ExpectErrorNaming(Replace(t, "[0.004, 0.006, 0.004]", "[0.1, 0.1, 0.1, 0.1, 0.1, 0.1]"), "structure.modal_damping");
  EXPECT_TRUE(ParseModel(Replace(t, "[0.004, 0.006, 0.004]", "[0.1, 0.1, 0.1, 0.1, 0.1]")).ok());
  ExpectErrorNaming(Replace(t, "mass = 0.08", "mass = 0"), "structure.mounted_stores[0].mass");
  ExpectErrorNaming(Replace(t, "y = 0.95", "y = 1.2"), "structure.mounted_stores[0].y");
  ExpectErrorNaming(Replace(t, "mount_frequency_hz = 6.5", "mount_frequency_hz = -6.5"),
                    "structure.mounted_stores[0].mount_frequency_hz");
  ExpectErrorNaming(Replace(t, "mount_frequency_hz = 6.5\n", ""), "mount_frequency_hz");
  ExpectErrorNaming(Replace(t, "mount_damping_ratio = 0.03", "mount_damping_ratio = 1.5"),
                    "structure.mounted_stores[0].mount_damping_ratio");
  ExpectErrorNaming(Replace(t, "mount_damping_ratio = 0.03", "mount_damping = 0.03"),
                    "structure.mounted_stores[0].mount_damping");
  ExpectErrorNaming(Replace(t, "root_bending_stiffness = 4000.0", "root_bending_stiffness = -1.0"),
                    "structure.root_bending_stiffness");
  ExpectErrorNaming(Replace(t, "root_torsion_stiffness = 2800.0", "root_torsion_stiffness = 0"),
                    "structure.root_torsion_stiffness");
  ExpectErrorNaming(Replace(t, "effectiveness = 0.7", "effectiveness = -0.1"), "flap.effectiveness");
  ExpectErrorNaming(Replace(t, "effectiveness_lag = 1.5", "effectiveness_lag = -1"), "flap.effectiveness_lag");
  ExpectErrorNaming(Replace(t, "delay_s = 0.006", "delay_s = -0.006"), "sensors[1].delay_s");
  ExpectErrorNaming(Replace(t, "delay_spread_s = 0.003", "delay_spread_s = -0.003"), "sensors[1].delay_spread_s");
  ExpectErrorNaming(Replace(t, "end_plate_height = 0.12", "end_plate_height = -0.1"), "aero.end_plate_height");
  ExpectErrorNaming(Replace(t, "blockage = 0.03", "blockage = -0.9"), "aero.blockage");
  ExpectErrorNaming(Replace(t, "natural_frequency_hz = 15.0", "natural_frequency_hz = 0"),
                    "actuator.natural_frequency_hz");
  ExpectErrorNaming(Replace(t, "damping_ratio = 0.7", "damping_ratio = -0.7"), "actuator.damping_ratio");
  ExpectErrorNaming(Replace(t, "damping_ratio = 0.7\n", ""), "actuator.damping_ratio");
  ExpectErrorNaming(Replace(t, "natural_frequency_hz = 15.0\n", ""), "actuator.natural_frequency_hz");
  ExpectErrorNaming(Replace(t, "delay_s = 0.002", "delay_s = nan"), "actuator.delay_s");
  ExpectErrorNaming(Replace(t, "delay_s = 0.002", "delay_s = 0.002\nbandwidth = 3"), "actuator.bandwidth");
  ExpectErrorNaming(Replace(t, "[actuator]", "[aktuator]"), "aktuator: unknown key");
  // A pure-delay servo (no second-order part) is allowed.
  EXPECT_TRUE(ParseModel(Replace(Replace(t, "natural_frequency_hz = 15.0\n", ""), "damping_ratio = 0.7\n", "")).ok());
}

// Write -> read gives the same model: the model with every effect, the bundled
// models, and the paper's model (which gains no effect on the way).
TEST(ModelWriter, RoundTripKeepsEveryValue) {
  std::vector<aeroelastic::WingModel> models;
  models.push_back(*ParseModel(WithEveryEffect()));
  models.push_back(*ParseModel(kBase));
  for (const char* f : {"goland.toml", "kth-labwing.toml"}) {
    auto m = ReadModelFile(std::string(AEROMU_SOURCE_DIR) + "/models/" + f);
    ASSERT_TRUE(m.ok()) << m.status();
    models.push_back(*m);
  }
  // Values that need all 17 digits, and a name that needs escaping.
  aeroelastic::WingModel odd = models.front();
  odd.name = "wing \"A\"\\ \t tab";
  odd.structure.stations[0].inertia = 0.1 + 0.2;
  odd.aero.blockage = 1.0 / 3.0;
  odd.structure.flap->mass_axis = 0.9;
  odd.aero.kernel = aero::WakeKernel::kPseudoSteady;
  odd.aero.induced_apparent_mass = true;
  odd.actuator->natural_frequency_hz.reset();
  odd.actuator->damping_ratio = 0.0;
  models.push_back(odd);
  for (const auto& m : models) {
    const std::string text = WriteModel(m, "written by the test\nsecond line");
    const auto back = ParseModel(text, "written.toml");
    ASSERT_TRUE(back.ok()) << back.status() << "\n" << text;
    ExpectSameModel(m, *back);
    EXPECT_EQ(WriteModel(*back, "written by the test\nsecond line"), text);  // a fixed point
  }
  EXPECT_TRUE(aeroelastic::ActiveEffects(*ParseModel(WriteModel(models[1]))).empty());
}

TEST(ModelWriter, WritesAFile) {
  const std::string path = ::testing::TempDir() + "/aeromu_written_model.toml";
  const auto m = ParseModel(WithEveryEffect());
  ASSERT_TRUE(WriteModelFile(*m, path).ok());
  const auto back = ReadModelFile(path);
  ASSERT_TRUE(back.ok()) << back.status();
  ExpectSameModel(*m, *back);
  std::remove(path.c_str());
  const Status bad = WriteModelFile(*m, "/nonexistent-dir/x.toml");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("/nonexistent-dir/x.toml"), std::string::npos);
}

// Default-valued effect keys change nothing, not even the content hash (so the
// tables cached for the paper's model stay valid); set effects change it.
TEST(ModelContentHash, DefaultEffectsKeepTheHash) {
  const auto a = ParseModel(kBase);
  std::string t = Replace(kBase, "hinge = 0.8\n", "hinge = 0.8\neffectiveness = 1.0\neffectiveness_lag = 0.0\n");
  t = Replace(t, "terms = 5\n", "terms = 5\nend_plate_height = 0.0\nblockage = 0.0\n");
  t = Replace(t, "modal_damping = 0.01", "modal_damping = [0.01]");
  t = Replace(t, "x = 0.05\n", "x = 0.05\ndelay_s = 0.0\n");
  const auto b = ParseModel(t);
  ASSERT_TRUE(a.ok() && b.ok()) << b.status();
  EXPECT_EQ(ModelContentHash(*a), ModelContentHash(*b));
  const auto c = ParseModel(Replace(kBase, "terms = 5\n", "terms = 5\nblockage = 0.01\n"));
  EXPECT_NE(ModelContentHash(*a), ModelContentHash(*c));
  const std::string store = "[[structure.mounted_stores]]\ny = 0.9\nx = 0.1\nmass = 0.05\nmount_frequency_hz = 7.0\n";
  const auto d = ParseModel(Replace(kBase, "[flap]\n", store + "[flap]\n"));
  const auto e = ParseModel(Replace(kBase, "[flap]\n", store + "mount_damping_ratio = 0.02\n[flap]\n"));
  ASSERT_TRUE(d.ok() && e.ok()) << d.status();
  EXPECT_NE(ModelContentHash(*a), ModelContentHash(*d));
  EXPECT_NE(ModelContentHash(*d), ModelContentHash(*e));
}

}  // namespace
}  // namespace aeromu::io
