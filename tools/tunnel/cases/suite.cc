#include "tools/tunnel/cases/suite.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/io/model_file.h"
#include "tools/tunnel/chain/random.h"

namespace aeromu::tunnel {

namespace fs = std::filesystem;

Status WriteTextFile(const std::string& path, const std::string& text) {
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  std::ofstream f(path, std::ios::binary);
  if (!f) return InvalidArgument("cannot write " + path);
  f << text;
  f.close();
  if (!f) return InvalidArgument("writing " + path + " failed");
  return Status::Ok();
}

StatusOr<std::vector<CaseSpec>> MakeSuite(const std::string& name, std::uint64_t seed) {
  Random r(seed);
  std::vector<CaseSpec> cases;
  auto add = [&](std::vector<std::string> effects, std::string tier) {
    CaseSpec c;
    c.effects = std::move(effects);
    c.tier = std::move(tier);
    c.seed = r.Fork(cases.size());
    cases.push_back(std::move(c));
  };
  if (name == "ci") {
    add({}, "");
    add({"actuator"}, "high");
    add({"added_mass"}, "high");
    add({"mounted_store"}, "high");
    add({"sensor_calibration"}, "high");
  } else if (name == "full") {
    for (const std::string& e : LibraryEffects())
      for (const char* tier : {"low", "high"})
        for (int rep = 0; rep < 3; ++rep) add({e}, tier);
    for (int rep = 0; rep < 6; ++rep) add({}, "");
    for (const std::string& e : OutOfLibraryEffects())
      for (const char* tier : {"low", "high"})
        for (int rep = 0; rep < 3; ++rep) add({e}, tier);
    const std::vector<std::string>& lib = LibraryEffects();
    std::vector<std::pair<int, int>> pairs;
    for (int a = 0; a < static_cast<int>(lib.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(lib.size()); ++b) pairs.push_back({a, b});
    for (int i = 0; i < 10; ++i) {
      const int k = r.Index(static_cast<int>(pairs.size()));
      add({lib[pairs[k].first], lib[pairs[k].second]}, r.Uniform() < 0.5 ? "low" : "high");
      pairs.erase(pairs.begin() + k);
    }
  } else {
    return InvalidArgument("suite \"" + name + "\": expected ci or full");
  }
  // Shuffle (Fisher-Yates on our own generator), then number.
  for (int i = static_cast<int>(cases.size()) - 1; i > 0; --i) std::swap(cases[i], cases[r.Index(i + 1)]);
  for (size_t i = 0; i < cases.size(); ++i) {
    char id[32];
    std::snprintf(id, sizeof id, "c%03zu", i + 1);
    cases[i].id = id;
  }
  return cases;
}

Status WriteCaseFiles(const std::string& dir, const CaseSpec& spec, const CaseResult& result,
                      const TunnelSettings& settings) {
  const std::string cdir = dir + "/cases/" + spec.id;
  AEROMU_RETURN_IF_ERROR(WriteTextFile(cdir + "/frf.csv", FormatFrfCsv(result.rows)));
  AEROMU_RETURN_IF_ERROR(WriteTextFile(cdir + "/flutter.json", FlutterJson(result.flutter).dump(2) + "\n"));
  return WriteTextFile(dir + "/sealed/" + spec.id + ".json", SealedJson(spec, result, settings).dump(2) + "\n");
}

Status WriteSuite(const std::string& dir, const std::string& name, std::uint64_t seed,
                  const aeroelastic::WingModel& nominal, const std::string& model_path,
                  const std::vector<CaseSpec>& cases, const TunnelSettings& settings, const Progress& progress) {
  nlohmann::json manifest;
  manifest["format"] = "aeromu-tunnel-suite-1";
  manifest["suite"] = name;
  manifest["seed"] = seed;
  manifest["model"] = model_path;
  manifest["model_hash"] = io::ModelContentHash(nominal);
  manifest["speeds_m_s"] = settings.speeds_m_s;
  manifest["holdout_m_s"] = settings.holdout_m_s;
  manifest["averages"] = settings.chain.welch.averages;
  manifest["band_hz"] = {settings.band_lo_hz, settings.band_hi_hz};
  manifest["cases"] = nlohmann::json::array();
  for (const CaseSpec& c : cases) manifest["cases"].push_back(c.id);
  AEROMU_RETURN_IF_ERROR(WriteTextFile(dir + "/manifest.json", manifest.dump(2) + "\n"));
  int done = 0;
  for (const CaseSpec& c0 : cases) {
    CaseSpec c = c0;
    AEROMU_RETURN_IF_ERROR(DrawCase(&c, nominal.structure, settings.draw));
    AEROMU_ASSIGN_OR_RETURN(const CaseResult r, GenerateCase(nominal, c, settings));
    AEROMU_RETURN_IF_ERROR(WriteCaseFiles(dir, c, r, settings));
    ++done;
    if (progress) progress(c, r, done, static_cast<int>(cases.size()));
  }
  return Status::Ok();
}

}  // namespace aeromu::tunnel
