// Where a CLI job runs and how the CLI waits for it: the embedded local
// executor unless a server, a DDS configuration or CYCLONEDDS_URI is given
// (cli.md), with the progress bar on stderr. Shared by the commands of main.cc
// and `aeromu diagnose`.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/status.h"
#include "jobs/job.h"

namespace aeromu::cli {

struct WhereArgs {
  std::string server;      ///< --server: "auto" or a server id; "" = embedded unless DDS is configured.
  std::string dds_config;  ///< --dds-config
  uint32_t domain = 0;     ///< --domain
  double timeout_s = 120.0;  ///< --timeout [s]
  int chunks = 0;            ///< --chunks (0 = automatic)
  int embedded_threads = 0;  ///< Workers of the embedded executor (0 = the hardware's).
};

/// Runs `request` where `where` says and returns its result document; `name`
/// is the command in the progress bar. Errors carry the flag that explains them
/// (--dds-config, --server and --timeout on a deadline).
StatusOr<nlohmann::json> SubmitAndWait(const jobs::JobRequest& request, const WhereArgs& where, const std::string& name);

}  // namespace aeromu::cli
