// One-to-one assignment (Hungarian / Kuhn-Munkres), used by the p-k mode tracker
// to match eigenvectors across airspeeds by correlation.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace aeromu::aeroelastic {

/// The permutation col = assignment[row] that maximises sum_row score(row, col)
/// for a square score matrix. O(n^3).
std::vector<int> MaximumAssignment(const Eigen::MatrixXd& score);

}  // namespace aeromu::aeroelastic
