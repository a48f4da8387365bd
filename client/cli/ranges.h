// Command-line value lists: "START:STOP:STEP" (inclusive), "a,b,c" or one number.
#pragma once

#include <string>
#include <vector>

#include "core/common/status.h"

namespace aeromu::cli {

/// Parses a range or list; `name` (the flag) is named in errors. At most
/// `max_points` values are produced.
StatusOr<std::vector<double>> ParseRange(const std::string& text, const std::string& name,
                                         std::size_t max_points);

}  // namespace aeromu::cli
