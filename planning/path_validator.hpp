#pragma once
/// An independent re-check of a planned path (FORMATS.md "Path file"): every waypoint is
/// re-solved, re-meshed and re-checked, and consecutive waypoints are bounded in displacement.
/// It trusts nothing the planner computed except the waypoints themselves.

#include <string>
#include <vector>

#include "mechanics/equilibrium.hpp"
#include "planning/configuration_validator.hpp"

namespace fprm {

/// One thing wrong with a path, at a waypoint index (or the step from index to index + 1).
struct PathProblem {
  std::size_t waypoint = 0;
  std::string what;
};

struct PathReport {
  bool valid() const { return problems.empty(); }
  std::vector<PathProblem> problems;  ///< in waypoint order; empty when the path is valid
  std::size_t waypoints = 0;
  double largest_step = 0.0;               ///< m: the largest displacement bound between waypoints
  double largest_equilibrium_drift = 0.0;  ///< m: the most a control point moved when re-minimized
  double largest_energy = 0.0;             ///< J
  double length = 0.0;                     ///< m: sum of the displacement bounds of the steps
};

/// What validate_path demands (FORMATS.md).
struct PathRules {
  double resolution = 0.0;  ///< m: no plate point may move more between consecutive waypoints
  /// Fraction of L: a waypoint's four fixed control points must match its grasp to this.
  double grasp_tolerance = 1e-9;
  /// Fraction of L: re-minimizing from a waypoint may move no control point this much or more.
  double equilibrium_tolerance = 1e-3;
};

/// Checks, for each waypoint: the grasp's four fixed control points; that it is a stable
/// equilibrium (re-minimized with `solver`, which should use its own quadrature); the elastic
/// limits; `validator` (collision, clearance, workspace); for each step, the displacement bound
/// (planning/configuration.hpp) against the resolution; and that the first waypoint is `start`
/// and the last is `goal` (grasp and pose, to 1e-9 L and 1e-9 rad).
PathReport validate_path(const std::vector<Configuration>& waypoints, const Configuration& start,
                         const Configuration& goal, const EquilibriumSolver& solver,
                         const ConfigurationValidator& validator, const PathRules& rules);

}  // namespace fprm
