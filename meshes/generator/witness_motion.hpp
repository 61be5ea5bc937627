#pragma once
/// Witness motions of the generated scene families (bench/scenes/generated/README.md): a
/// quasi-static motion of the plate built first, through which the obstacles are then placed, so
/// that a valid path is known to exist.

#include <Eigen/Core>
#include <vector>

#include "fprm/planning/configuration.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm::meshgen {

/// A keyframe: the plate bent into a circular arc turning by `turning` rad (0: flat), at `pose`.
struct Keyframe {
  double turning = 0.0;
  Pose pose;
};

/// The grasp of the exact arc of `turning` rad (>= 0; 0 is the flat plate, [L, 0, 0]).
Grasp exact_arc_grasp(double length, double turning);

/// The configuration of `keyframe`, its shape the equilibrium solved from the arc's control
/// points. Throws std::runtime_error if that equilibrium is not admissible.
Configuration keyframe_configuration(const Plate& plate, const ShapeSolver& solver,
                                     const Keyframe& keyframe);

/// The dense witness from the first keyframe to the last: between two keyframes the turning
/// moves linearly and the pose along interpolate(Pose), each waypoint's shape continued from the
/// previous waypoint's (one equilibrium branch), and no plate point moves more than `step` (m)
/// between consecutive waypoints (displacement_bound). Throws std::runtime_error if an
/// equilibrium on the way is not admissible.
std::vector<Configuration> witness_motion(const Plate& plate, const ShapeSolver& solver,
                                          const std::vector<Keyframe>& keyframes, double step);

/// World points of the plate's midsurface on a grid no coarser than `spacing` (m) in arc length
/// and across the width.
std::vector<Eigen::Vector3d> plate_points(const Plate& plate, const Configuration& c,
                                          double spacing);

/// Points of the midsurface all along the motion through `path` (docs/path-format.md, "The
/// motion"), with `error` (m): every point the midsurface occupies along the motion is within
/// `error` of one of `points`.
struct SweptSamples {
  std::vector<Eigen::Vector3d> points;
  double error = 0.0;
};
SweptSamples swept_samples(const Plate& plate, const std::vector<Configuration>& path,
                           double spacing);

}  // namespace fprm::meshgen
