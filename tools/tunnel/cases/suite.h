// Blind-case suites: a seeded list of cases (effects, tiers, seeds) and writing them
// out so that what the diagnoser reads and what it must not read live apart:
//   DIR/manifest.json          case ids, speeds, hold-out, averages (no effects)
//   DIR/cases/<id>/frf.csv     the measured FRFs (CLI contract)
//   DIR/cases/<id>/flutter.json  the tunnel's flutter point
//   DIR/sealed/<id>.json       the truth: effects, parameters, seed, flutter points
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/aeroelastic/wing_model.h"
#include "tools/tunnel/cases/case_generator.h"
#include "tools/tunnel/cases/case_spec.h"

namespace aeromu::tunnel {

/// "ci": none, actuator, added_mass, a mounted store and the out-of-library sensor
/// calibration (5 cases).
/// "full": every library effect at both tiers x 3, none x 6, sensor calibration x 6,
/// 10 pairs (76).
/// Case order is shuffled by the seed; ids are c001, c002, ...
StatusOr<std::vector<CaseSpec>> MakeSuite(const std::string& name, std::uint64_t seed);

using Progress = std::function<void(const CaseSpec&, const CaseResult&, int done, int total)>;

/// Generates and writes every case; `model_path` is recorded in the manifest.
Status WriteSuite(const std::string& dir, const std::string& name, std::uint64_t seed,
                  const aeroelastic::WingModel& nominal, const std::string& model_path,
                  const std::vector<CaseSpec>& cases, const TunnelSettings& settings,
                  const Progress& progress = {});

/// Writes one case into DIR/cases/<id>/ and DIR/sealed/<id>.json.
Status WriteCaseFiles(const std::string& dir, const CaseSpec& spec, const CaseResult& result,
                      const TunnelSettings& settings);

Status WriteTextFile(const std::string& path, const std::string& text);

}  // namespace aeromu::tunnel
