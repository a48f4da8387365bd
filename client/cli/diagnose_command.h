// `aeromu diagnose` (the diagnose contract, docs/diagnosis.md): the sim-to-real
// gap diagnosis of measured FRFs as a `diagnose` job (jobs/diagnose_jobs.h):
// on the embedded executor (--threads workers) by default, or on the DDS
// servers (--server auto | ID), the candidate fits split across them.
#pragma once

#include <iosfwd>
#include <string>

#include "client/cli/submit.h"
#include "core/common/status.h"

namespace aeromu::cli {

struct DiagnoseArgs {
  std::string model;
  std::string data;
  int averages = 0;           ///< 0 = not given
  std::string holdout;        ///< comma list of speeds
  std::string flutter;        ///< measured flutter JSON
  std::string theory;
  bool json = false;
  std::string write_model;
  std::string report;         ///< directory
  std::string window = "hann";
  std::string aero_correction = "per-mode";
  int aero_correction_degree = 1;
  double flutter_sigma = 0.015;  ///< --flutter-sigma: relative, 0 = the flutter point quoted only
  bool aero_correction_motion_only = false;
  int threads = 2;             ///< Workers of the embedded executor (servers have their own).
  std::string candidates;      ///< comma list of effect names; "" = every effect
  WhereArgs where;             ///< --server, --dds-config, --domain, --timeout, --chunks
};

Status RunDiagnose(const DiagnoseArgs& args, std::ostream& out, std::ostream& err);

}  // namespace aeromu::cli
