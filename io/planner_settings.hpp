#pragma once
/// The scene's `planner` object (docs/scene-format.md): planner options and budget.

#include <nlohmann/json.hpp>
#include <string>

#include "fprm/planning/planner_options.hpp"

namespace fprm {

/// Planner options plus the run's budget, as a scene asks for them.
struct PlannerSettings {
  PlannerOptions options;     ///< resolved for the plate (every derived field filled in)
  double max_time = 60.0;     ///< s of wall time
  std::size_t max_nodes = 0;  ///< roadmap size limit; 0: none
};

/// Reads `planner` (an object, {} when the scene has none) found in `source`. Keys: `seed`,
/// `max_time`, `resolution` (docs/scene-format.md), and fprm's `poses_per_grasp` (N),
/// `enhancement_nodes` (M), `neighbors` (K), `grasps_per_step`, `max_reflections`,
/// `max_walk_steps`, `max_nodes`, `grasp_bounds` ({"min": [x1, x3, theta], "max": [...]}), `rigid`,
/// `slide_origins`, `strategy` ("fprm", "paper" or "trees"), `sampler` ("grasp" or "wrench"),
/// `tree_share` (in [0, 1)), `tree_steps` ("wrench" or "straight"). Throws
/// InputError naming the key ("planner.neighbors") for unknown keys, wrong types and out-of-range
/// values.
PlannerSettings parse_planner_settings(const nlohmann::json& planner, const std::string& source,
                                       const Plate& plate, const Eigen::AlignedBox3d& workspace);

}  // namespace fprm
