#pragma once
// A small analytic slot scene for planner tests and benchmarks (plate of test_plate(), L = 0.4 m):
// a wall across x = 0 with a square hole, and behind it a pocket 0.34 m deep (a back wall at
// x = 0.36). The plate starts nearly flat (chord 0.38 m) on the -x side; the goal is in the pocket
// with chord 0.3 m, so it is reachable only by bending: the plate cannot turn inside the hole, and
// straight it is longer than the pocket.

#include <Eigen/Geometry>

#include "fprm/planning/box_world_validator.hpp"
#include "fprm/planning/configuration.hpp"

namespace fprm::test {

/// Wall of thickness 0.04 m at x in [-0.02, 0.02] with a hole |y|, |z| <= half_hole; back wall at
/// x in [0.36, 0.4].
inline BoxWorld slot_world(double half_hole = 0.1) {
  BoxWorld world;
  const double t = 0.02, h = half_hole, far = 1.0;
  world.obstacles = {
      {Eigen::Vector3d(-t, -far, -far), Eigen::Vector3d(t, -h, far)},
      {Eigen::Vector3d(-t, h, -far), Eigen::Vector3d(t, far, far)},
      {Eigen::Vector3d(-t, -h, -far), Eigen::Vector3d(t, h, -h)},
      {Eigen::Vector3d(-t, -h, h), Eigen::Vector3d(t, h, far)},
      {Eigen::Vector3d(0.36, -far, -far), Eigen::Vector3d(0.4, far, far)},
  };
  world.workspace =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.8, -0.25, -0.25), Eigen::Vector3d(0.3, 0.25, 0.25));
  return world;
}

/// Start and goal of the slot scene (shapes left empty: the planner solves them cold).
inline Configuration slot_start() {
  Configuration c;
  c.grasp = Grasp{0.38, 0.0, 0.0};
  c.pose.translation << -0.6, 0.0, 0.0;
  return c;
}

inline Configuration slot_goal() {
  Configuration c;
  c.grasp = Grasp{0.3, 0.0, 0.0};
  c.pose.translation << 0.04, 0.0, -0.05;
  return c;
}

}  // namespace fprm::test
