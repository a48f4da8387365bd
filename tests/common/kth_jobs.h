// The bundled KTH lab wing as job requests and its bundled synthetic measured
// FRFs, for the job-layer and client tests. For tests only.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/model_file.h"
#include "jobs/job.h"
#include "core/io/measured_frf.h"
#include "tests/common/kth_model.h"

namespace aeromu::testing {

/// A request of `kind` on models/kth-labwing.toml, with nothing else set.
inline jobs::JobRequest KthJob(jobs::JobKind kind) {
  jobs::JobRequest r;
  r.kind = kind;
  const StatusOr<std::string> text = io::ReadTextFile(kKthModelPath);
  EXPECT_TRUE(text.ok()) << text.status();
  if (text.ok()) r.model_toml = *text;
  return r;
}

/// models/kth-labwing-synthetic-frf.csv (4 sensors x 45 points, 15 and 17 m/s).
inline std::vector<jobs::MeasuredPoint> KthSyntheticMeasured() {
  const StatusOr<std::string> csv =
      io::ReadTextFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing-synthetic-frf.csv");
  EXPECT_TRUE(csv.ok()) << csv.status();
  if (!csv.ok()) return {};
  StatusOr<std::vector<jobs::MeasuredPoint>> points = io::ParseMeasuredFrf(*csv);
  EXPECT_TRUE(points.ok()) << points.status();
  return points.ok() ? std::move(points).value() : std::vector<jobs::MeasuredPoint>{};
}

}  // namespace aeromu::testing
