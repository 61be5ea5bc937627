#pragma once
/// Path smoothing (the paper's section 5 names it as the open problem): shortcuts a planned path
/// under the same quasi-static constraints, so that the plate moves less and bends less.

#include <cstdint>
#include <vector>

#include "fprm/planning/local_planner.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm {

struct SmoothingOptions {
  std::uint64_t seed = 1;
  /// Shortcut attempts between random pairs of waypoints (after one attempt from start to goal).
  /// A fixed count, not a time limit, so that the result is deterministic.
  std::size_t attempts = 60;
  /// Weight of elastic energy against motion in the cost (see path_cost).
  double energy_weight = 1.0;
};

/// How a path scores: `length` sums the displacement bounds of its steps (m: how far the plate's
/// points travel, at most); `max_energy` is the largest elastic energy along it (J); `cost` is
/// sum over steps of step length × (1 + energy_weight × mean energy of the step / (B/L)),
/// with B the bending stiffness: motion counts more where the plate is strongly bent
/// (B/L is the bending energy of a plate curled to a radius of L/sqrt(2)).
struct PathQuality {
  double length = 0.0;
  double max_energy = 0.0;
  double cost = 0.0;
};

struct SmoothingResult {
  std::vector<Configuration> path;
  PathQuality before, after;
  std::size_t attempts = 0, shortcuts = 0;
};

/// Energies are `solver`'s (ShapeSolver::shape_energy).
PathQuality path_quality(const std::vector<Configuration>& path, const Plate& plate,
                         const ShapeSolver& solver, double energy_weight);

/// Replaces sub-paths by direct local plans (rigid motion, then grasp change, every sample an
/// equilibrium warm-started from the previous one and checked, as LocalPlanner::plan does)
/// whenever that lowers the cost. The result has the same start and goal, every configuration
/// checked, consecutive ones at most the local planner's resolution apart, and a cost no higher
/// than the input's. Deterministic for a given seed.
SmoothingResult smooth_path(const std::vector<Configuration>& path, const Plate& plate,
                            const LocalPlanner& planner, const ShapeSolver& solver,
                            const SmoothingOptions& options = {});

}  // namespace fprm
