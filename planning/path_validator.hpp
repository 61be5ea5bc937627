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

/// The solver options `fprm validate` re-minimizes waypoints with: Gauss–Legendre on one span
/// with 2 default_gauss_points(n+1) = 6 (n+1) points. It is at least as accurate as the
/// planner's default rule (3 (n+1) points, itself converged to ~1e-8 L up to the curvature
/// limit) and its nodes differ, so a shape that is a minimum only at the planner's nodes fails.
/// The paper's Simpson rule is not used: on the tightest admissible bends of 16 control points
/// (box aluminium, belt steel, 0.1 mm foil) twice its default 12 (n+1) intervals still moves
/// the minimum by up to 7e-4 / 8e-4 / 7e-3 L (measured against a converged rule).
SolveOptions validation_solve_options(const Plate& plate);

/// Checks, for each waypoint: the grasp's four fixed control points; that it is a stable
/// equilibrium (re-minimized with `solver`, e.g. one built with validation_solve_options); the
/// elastic limits; `validator` (collision, clearance, workspace); for each step, the displacement
/// bound (planning/configuration.hpp) against the resolution; and that the first waypoint is
/// `start` and the last is `goal` (grasp and pose, to 1e-9 L and 1e-9 rad).
PathReport validate_path(const std::vector<Configuration>& waypoints, const Configuration& start,
                         const Configuration& goal, const EquilibriumSolver& solver,
                         const ConfigurationValidator& validator, const PathRules& rules);

}  // namespace fprm
