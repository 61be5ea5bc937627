#pragma once
/// The quasi-static local planner of f-PRM (paper section 3.1): rigid motion first, then the grasp
/// path, each sample an equilibrium warm-started from the previous one.

#include <string_view>
#include <vector>

#include "planning/configuration_metric.hpp"
#include "planning/configuration_validator.hpp"
#include "planning/planner_options.hpp"
#include "planning/shape_solver.hpp"

namespace fprm {

enum class LocalPlanOutcome {
  success,
  rigid_motion_invalid,  ///< a pose of the rigid phase is in collision or outside the workspace
  inadmissible,          ///< a grasp sample's equilibrium is unstable or beyond the elastic limits
  deformation_invalid,   ///< a deformed sample is in collision or outside the workspace
  snap_through,          ///< the equilibrium jumps: the shape moves by more than the resolution
                         ///< however small the grasp step
  shape_mismatch,        ///< the branch followed ends in another shape than the target node's
};

std::string_view to_string(LocalPlanOutcome outcome);

/// A local path: every configuration checked, from `from` to `to` inclusive, consecutive ones at
/// most the resolution apart (displacement_bound). On failure of extend(), the configurations
/// validated up to the failure; of plan(), nothing to rely on.
struct LocalPath {
  LocalPlanOutcome outcome = LocalPlanOutcome::success;
  std::vector<Configuration> configurations;
  std::size_t solves = 0;  ///< equilibria computed for this path (ShapeSolver calls)
  bool success() const { return outcome == LocalPlanOutcome::success; }
};

/// Plans from one equilibrium configuration to another:
/// 1. rigid phase, shape and grasp of `from`: the pose moves along interpolate(Pose) in uniform
///    steps, refined until consecutive poses satisfy the resolution bound, all checked through the
///    validator's one-shape fast path before any mechanics (plan(): coarse to fine, extend(): in
///    order);
/// 2. grasp phase at the pose of `to`: the grasp moves along the straight segment, with adaptive
///    steps (each scaled by the plate's measured motion per step, planner_tuning::
///    kGraspStepTarget, and retried smaller when the shape moves more than the resolution); each
///    sample is solved warm-started from the previous shape so the plate follows one branch;
/// 3. the end shape must be `to`'s stored shape within shape_match_tolerance.
/// Deterministic; const and thread-safe if the solver and validator are.
class LocalPlanner {
 public:
  /// The referenced objects must outlive the planner.
  LocalPlanner(const Plate& plate, const ShapeSolver& solver,
               const ConfigurationValidator& validator, LocalPlannerOptions options);

  /// Precondition: `from` and `to` are valid equilibrium configurations (roadmap nodes).
  LocalPath plan(const Configuration& from, const Configuration& to) const;

  /// Steps 1 and 2 of plan() toward `grasp` and `pose`, without a target shape: the plate ends
  /// on whatever branch it follows. Stops at the first failure; the configurations returned are
  /// all checked (valid, admissible, within the resolution of each other), so the last one is a
  /// configuration reachable from `from` (used by the enhancement's random walks).
  LocalPath extend(const Configuration& from, const Grasp& grasp, const Pose& pose) const;

  const LocalPlannerOptions& options() const { return options_; }

 private:
  /// How the rigid phase checks its poses: in order, keeping the valid prefix (extend()), or
  /// the last pose first and then midpoints of ever finer halvings, all or nothing (plan(): a
  /// blocked motion is rejected after a few checks instead of after the whole free stretch).
  enum class RigidCheck { valid_prefix, all_coarse_to_fine };
  LocalPlanOutcome rigid_phase(const Configuration& from, const Pose& target, RigidCheck check,
                               std::vector<Configuration>& out) const;
  LocalPath follow(const Configuration& from, const Grasp& grasp, const Pose& pose,
                   RigidCheck check) const;
  LocalPlanOutcome grasp_phase(const Grasp& target, std::vector<Configuration>& out,
                               std::size_t& solves) const;

  const Plate& plate_;
  const ShapeSolver& solver_;
  const ConfigurationValidator& validator_;
  LocalPlannerOptions options_;
};

}  // namespace fprm
