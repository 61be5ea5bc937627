#pragma once
/// Which configurations of a path `fprm render` draws, and in which colours.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace fprm {

/// Indices of the first, the last and `intermediate` evenly spaced waypoints in between of a
/// path of `count` waypoints: round(i (count - 1) / (intermediate + 1)) for i from 0 to
/// intermediate + 1, increasing, without repeats (a short path gives fewer). Planner waypoints
/// are at most one resolution apart, so even spacing in index is near even spacing in motion.
/// Empty for count = 0. Precondition: intermediate >= 0.
std::vector<std::size_t> frame_indices(std::size_t count, int intermediate);

/// Colour (RGB in [0, 1]) of the plate at fraction s in [0, 1] of the drawn frames: blue at the
/// start (s = 0, hue 220 deg) to orange at the goal (s = 1, hue 30 deg) through violet, magenta
/// and red, hue, saturation and value linear in s; s is clamped to [0, 1].
Eigen::Vector3d path_colour(double s);

}  // namespace fprm
