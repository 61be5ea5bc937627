#pragma once
// Planner options for tests: small per-step counts keep the suite fast; the paper's N, M, K are
// the defaults otherwise.

#include <cstdint>

#include "fprm/planning/box_world_validator.hpp"
#include "fprm/planning/planner_options.hpp"

namespace fprm::test {

inline PlannerOptions test_options(std::uint64_t seed, const BoxWorld& world) {
  PlannerOptions options;
  options.seed = seed;
  options.grasps_per_step = 4;
  options.poses_per_grasp = 100;
  options.neighbors = 10;
  options.enhancement_nodes = 10;
  options.max_reflections = 4;
  options.max_walk_steps = 30;
  options.workspace = world.workspace;
  return options;
}

}  // namespace fprm::test
