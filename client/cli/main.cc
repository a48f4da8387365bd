// aeromu: command-line client (shared/contracts/cli.md). Every command builds a
// JobRequest; without a configured server it runs in the embedded local server
// (the same job code a DDS server runs), so results do not depend on the mode.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "client/cli/ranges.h"
#include "client/cli/tables.h"
#include "core/aero/aero_table_cache.h"
#include "core/io/model_file.h"
#include "server/jobs/run_job.h"

namespace {

using aeromu::Status;
using aeromu::StatusCode;
using aeromu::jobs::JobKind;
using aeromu::jobs::JobRequest;

int Fail(const Status& s) {
  std::cerr << "aeromu: error: " << s.message() << std::endl;
  return s.code() == StatusCode::kInvalidArgument ? 2 : 1;
}

struct Args {
  std::string model;
  bool json = false;
  std::string speeds;
  double speed = 0.0;
  std::string freqs;
  std::vector<std::string> sensors;
  std::string theory;
  double alpha = 1.0;
  std::string data;
  std::string server;
  std::string dds_config;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aeromu: robust aeroelastic stability analysis of slender wings"};
  app.require_subcommand(1);
  Args a;
  auto common = [&](CLI::App* sub) {
    sub->add_option("model", a.model, "Wing model file (TOML)")->required();
    sub->add_flag("--json", a.json, "Print the result as JSON");
    sub->add_option("--theory", a.theory, "Aerodynamic theory: strip | lifting-line");
    sub->add_option("--server", a.server, "auto | SERVER-ID: run on DDS servers");
    sub->add_option("--dds-config", a.dds_config, "Cyclone DDS XML configuration file");
  };
  CLI::App* modes = app.add_subcommand("modes", "In-vacuum natural frequencies");
  common(modes);
  CLI::App* frf = app.add_subcommand("frf", "Flap-to-sensor frequency responses y/delta [m/rad]");
  common(frf);
  frf->add_option("--speed", a.speed, "Airspeed [m/s]")->required();
  frf->add_option("--freqs", a.freqs, "Frequencies [Hz], START:STOP:STEP")->required();
  frf->add_option("--sensor", a.sensors, "Sensor name (repeatable; default all)");
  CLI::App* flutter = app.add_subcommand("flutter", "p-k root loci and flutter crossings");
  common(flutter);
  flutter->add_option("--speeds", a.speeds, "Airspeeds [m/s], START:STOP:STEP")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  if (!a.server.empty() || !a.dds_config.empty())
    return Fail(Status(StatusCode::kUnavailable,
                       "--server/--dds-config: the DDS service is not part of this build yet; "
                       "run without them to use the embedded local server"));

  JobRequest req;
  auto text = aeromu::io::ReadTextFile(a.model);
  if (!text.ok()) return Fail(text.status());
  req.model_toml = *text;
  req.model_source = a.model;
  if (!a.theory.empty()) req.theory = a.theory;
  req.sensors = a.sensors;
  if (modes->parsed()) {
    req.kind = JobKind::kModes;
  } else if (frf->parsed()) {
    req.kind = JobKind::kFrf;
    req.speeds_m_s = {a.speed};
    auto f = aeromu::cli::ParseRange(a.freqs, "--freqs", aeromu::jobs::kMaxFrequencies);
    if (!f.ok()) return Fail(f.status());
    req.frequencies_hz = *f;
  } else if (flutter->parsed()) {
    req.kind = JobKind::kFlutter;
    auto s = aeromu::cli::ParseRange(a.speeds, "--speeds", aeromu::jobs::kMaxSpeeds);
    if (!s.ok()) return Fail(s.status());
    req.speeds_m_s = *s;
  }

  aeromu::aero::AeroTableCache cache;
  const aeromu::jobs::JobResult result = aeromu::jobs::RunJob(req, &cache);
  if (!result.status.ok()) return Fail(result.status);
  if (a.json) {
    std::cout << result.json << std::endl;
  } else {
    aeromu::cli::PrintTable(req.kind, nlohmann::json::parse(result.json), std::cout);
  }
  return 0;
}
