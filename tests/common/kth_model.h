// The bundled KTH lab wing model (models/kth-labwing.toml) for the core tests. For tests only.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "core/io/model_file.h"

namespace aeromu::testing {

inline const std::string kKthModelPath = std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml";

inline aeroelastic::WingModel KthModel() {
  auto m = io::ReadModelFile(kKthModelPath);
  EXPECT_TRUE(m.ok()) << m.status();
  return m.ok() ? *m : aeroelastic::WingModel{};
}

}  // namespace aeromu::testing
