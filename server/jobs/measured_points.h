// Measured FRF files (shared/contracts/cli.md CSV) as the job layer's points.
#pragma once

#include <string>
#include <vector>

#include "server/jobs/job.h"

namespace aeromu::jobs {

/// The rows of a measured FRF file; errors name `source` and the row.
StatusOr<std::vector<MeasuredPoint>> ParseMeasuredPoints(const std::string& csv, const std::string& source = "data");

}  // namespace aeromu::jobs
