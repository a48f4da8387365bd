// Measured-FRF rows of a model for tests (synthetic_frf_rows.h); a failure is an
// EXPECT failure and gives no rows.
#pragma once

#include <vector>

#include <gtest/gtest.h>

#include "tests/common/synthetic_frf_rows.h"

namespace aeromu::testing {

inline std::vector<io::MeasuredFrfRow> SyntheticFrfRows(const aeroelastic::WingModel& model,
                                                        const std::vector<double>& speeds_m_s,
                                                        const std::vector<double>& f_hz, double g2, int N,
                                                        unsigned seed) {
  auto rows = MakeSyntheticFrfRows(model, speeds_m_s, f_hz, g2, N, seed);
  EXPECT_TRUE(rows.ok()) << rows.status();
  return rows.ok() ? std::move(rows).value() : std::vector<io::MeasuredFrfRow>{};
}

}  // namespace aeromu::testing
