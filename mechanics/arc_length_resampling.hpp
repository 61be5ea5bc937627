#pragma once
/// Polylines resampled at equal arc length, to compare midlines of different models point by
/// point (the exact elastica's fit, the reference model's start and comparisons).

#include <Eigen/Core>

namespace fprm {

/// `curve` (2 x K, K >= 2) resampled into `segments` pieces of equal arc length (segments + 1
/// points, the first and last those of `curve`). Throws std::invalid_argument for K < 2 or
/// segments < 1.
Eigen::Matrix2Xd resample_by_arc_length(const Eigen::Matrix2Xd& curve, int segments);

}  // namespace fprm
