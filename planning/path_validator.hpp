#pragma once
/// An independent re-check of a planned path (docs/path-format.md, "What a valid path
/// guarantees"): every waypoint is re-solved, re-meshed and re-checked, and the motion between
/// consecutive waypoints is certified (thick plate, self-contact, one equilibrium branch). It
/// trusts nothing the planner computed except the waypoints themselves.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"
#include "fprm/planning/configuration_validator.hpp"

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
  double largest_step = 0.0;               ///< m: the largest point displacement of a step
  double largest_equilibrium_drift = 0.0;  ///< m: the most a control point moved when re-minimized
  double largest_energy = 0.0;             ///< J
  double length = 0.0;                     ///< m: sum of the steps' largest point displacements
  /// m: a lower bound of the distance between the plate's solid and the obstacles over the
  /// whole motion: PathRules::clearance plus the least certified margin. Margins are computed up
  /// to certificate_cap(resolution), so a value near clearance + that cap means "at least".
  /// Meaningful when the path is valid.
  double certified_clearance = std::numeric_limits<double>::infinity();
  std::size_t certified_clearance_step = 0;  ///< the step (from this waypoint) where it holds
  double certified_clearance_at = 0.0;       ///< and the fraction of that step
  /// m: the least self-distance bound over the motion (ElasticCheck::self_distance,
  /// blended_self_distance); the plate touches itself below its thickness.
  double least_self_distance = std::numeric_limits<double>::infinity();
  std::size_t certificate_evaluations = 0;  ///< configurations between waypoints checked
  std::size_t branch_solves = 0;            ///< equilibria solved for the branch checks
};

/// What validate_path demands (docs/path-format.md).
struct PathRules {
  double resolution = 0.0;  ///< m; no plate point may move more between consecutive waypoints
  /// m: the scene's clearance between the plate's solid and the obstacles (only reported:
  /// the validator's margins already include it).
  double clearance = 0.0;
  /// Fraction of L: a waypoint's four fixed control points must match its grasp to this.
  double grasp_tolerance = 1e-9;
  /// Fraction of L: re-minimizing from a waypoint may move no control point this much or more;
  /// the same bound applies to the branch checks' continued equilibria.
  double equilibrium_tolerance = 1e-3;
  /// Halvings of a step's grasp segment in the branch check (validate_path).
  int branch_depth = 8;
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
/// elastic limits and self-contact; `validator` (collision of the thick plate, clearance,
/// workspace); and that the first waypoint is `start` and the last is `goal` (grasp and pose,
/// to 1e-9 L and 1e-9 rad). For each step: the largest point displacement (largest_displacement)
/// against the resolution; the certificate of its motion (certify_motion, cap
/// certificate_cap(resolution)); no self-contact along it (blended_self_distance) and the
/// elastic limits at its middle; and one branch: the equilibrium continued from each end to the
/// other's grasp is the other end's shape (to equilibrium_tolerance L), and where the two
/// shapes differ by more than a quarter of the resolution, or a continuation misses, the grasp
/// segment is halved, its middle solved from either end, and both halves checked the same way
/// (up to branch_depth times); shapes closer than the tolerance always pass, so a pitchfork (a
/// taut plate starting to buckle) passes while a fold's jump fails at every depth.
/// times). Every continued equilibrium must be converged and stable.
/// The branch checks solve with `branch_solver` (null: `solver`): near a bifurcation, such as a
/// plate pulled taut, which equilibrium a continuation reaches can depend on the quadrature, so
/// `fprm validate` follows branches with the model the path was planned with (default options)
/// while it re-minimizes waypoints with the finer rule.
PathReport validate_path(const std::vector<Configuration>& waypoints, const Configuration& start,
                         const Configuration& goal, const EquilibriumSolver& solver,
                         const ConfigurationValidator& validator, const PathRules& rules,
                         const EquilibriumSolver* branch_solver = nullptr);

/// The same checks for a path of the elastica model (docs/path-format.md, "Elastica paths"),
/// whose shapes are midline polylines (elastica_shape.hpp) and `starts[i]` waypoint i's start
/// curvature and force (where `starts` is shorter, the shooting starts from the midline itself,
/// as continued_elastica takes each):
/// every waypoint's midline has the same 2^k + 1 vertices, few enough that polyline_shape_error
/// stays within `chordal_tolerance` (the collision mesh's), ends at the origin and the grasp's edge
/// (grasp_tolerance L), and is the elastica shot from its start (twice the planner's RK4 steps) to
/// equilibrium_tolerance L: converged, no conjugate point, not self-crossing, within
/// check_elastica_limits and keeping the thickness from itself. Steps as validate_path, with
/// elastica_limits_along_blend and branches followed by shooting from each end's wrench.
PathReport validate_elastica_path(const std::vector<Configuration>& waypoints,
                                  const std::vector<StartWrench>& starts,
                                  const Configuration& start, const Configuration& goal,
                                  const Plate& plate, double chordal_tolerance,
                                  const ConfigurationValidator& validator, const PathRules& rules);

}  // namespace fprm
