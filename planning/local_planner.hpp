#pragma once
/// The quasi-static local planner of f-PRM (paper section 3.1): rigid motion first, then the grasp
/// path, each sample an equilibrium warm-started from the previous one.

#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

#include "fprm/planning/configuration_metric.hpp"
#include "fprm/planning/configuration_validator.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/shape_solver.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm {

enum class LocalPlanOutcome {
  success,
  rigid_motion_invalid,  ///< a pose of the rigid phase is in collision or outside the workspace
  inadmissible,          ///< a grasp sample's equilibrium is unstable or beyond the elastic limits
  deformation_invalid,   ///< a deformed sample, or the motion to it, is invalid or cannot be
                         ///< certified (too close to an obstacle or to self-contact)
  snap_through,          ///< the equilibrium jumps: the shape moves by more than the resolution,
                         ///< or a step is not reversible, however small the grasp step
  shape_mismatch,        ///< the branch followed ends in another shape than the target node's
  stopped,               ///< the planner's time ran out or it was cancelled during the grasp phase
};

/// The number of LocalPlanOutcome values, for tables indexed by outcome.
inline constexpr std::size_t kLocalPlanOutcomes = std::size_t(LocalPlanOutcome::stopped) + 1;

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

/// Plans from one equilibrium configuration to another, certifying every step of its motion
/// (planning/motion_certificate.hpp, docs/path-format.md "Certificate"):
/// 1. rigid phase, shape and grasp of `from`: the pose moves along interpolate(Pose) in uniform
///    steps, refined until consecutive poses satisfy the resolution bound; the margins of the
///    ends are computed, and a stretch of poses whose end margins cover its speed bound is
///    certified whole, else it is halved at its middle pose (plan(): all or nothing, the last
///    pose first; extend(): the certified prefix is kept);
/// 2. grasp phase at the pose of `to`: the grasp moves along the straight segment, with adaptive
///    steps (each scaled by the plate's measured motion per step, planner_tuning::
///    kGraspStepTarget, and retried smaller when the shape moves more than the resolution); each
///    sample is solved warm-started from the previous shape so the plate follows one branch,
///    and each step must be reversible (solving back from the new shape at the old grasp
///    returns the old shape: past a fold the plate stays on the branch it jumped to), free of
///    self-contact along the blend (blended_self_distance), and certified against the obstacles:
///    a step that moves the plate less than the margin left needs no check (conservative
///    advancement), others get their margin computed and certify_motion;
/// 3. the end shape must be `to`'s stored shape within shape_match_tolerance, and the last small
///    step onto it is certified too.
/// Deterministic; const and thread-safe if the solver and validator are.
class LocalPlanner {
 public:
  /// The referenced objects must outlive the planner.
  LocalPlanner(const Plate& plate, const ShapeSolver& solver,
               const ConfigurationValidator& validator, LocalPlannerOptions options);

  /// Precondition: `from` and `to` are valid equilibrium configurations (roadmap nodes). With
  /// `stop`, the grasp phase ends (LocalPlanOutcome::stopped) once stop->out_of_time(): a grasp
  /// phase through a tight passage, its steps certified by ever deeper bisections, can take
  /// seconds, and the planner's time budget must hold within one of its steps.
  LocalPath plan(const Configuration& from, const Configuration& to,
                 const TerminationCondition* stop = nullptr) const;

  /// Steps 1 and 2 of plan() toward `grasp` and `pose`, without a target shape: the plate ends
  /// on whatever branch it follows. Stops at the first failure; the configurations returned are
  /// all checked (valid, admissible, within the resolution of each other), so the last one is a
  /// configuration reachable from `from` (used by the enhancement's random walks).
  /// `stop` as for plan(); a stopped extension keeps the configurations checked so far.
  LocalPath extend(const Configuration& from, const Grasp& grasp, const Pose& pose,
                   const TerminationCondition* stop = nullptr) const;

  const LocalPlannerOptions& options() const { return options_; }

 private:
  /// How the rigid phase checks its poses: in order, keeping the valid prefix (extend()), or
  /// the last pose first and then midpoints of ever finer halvings, all or nothing (plan(): a
  /// blocked motion is rejected after a few checks instead of after the whole free stretch).
  enum class RigidCheck { valid_prefix, all_coarse_to_fine };
  // The phases append to `out` and keep `margin` a lower bound of the margin of out.back(), or
  // kUnknownMargin where it was not needed yet (out.back() is then `from`, valid).
  static constexpr double kUnknownMargin = std::numeric_limits<double>::quiet_NaN();
  // `margin` of `configuration`, computed first if unknown.
  double known_margin(const Configuration& configuration, double& margin) const;
  LocalPlanOutcome rigid_phase(const Configuration& from, const Pose& target, RigidCheck check,
                               std::vector<Configuration>& out, double& margin) const;
  LocalPath follow(const Configuration& from, const Grasp& grasp, const Pose& pose,
                   RigidCheck check, double& margin, const TerminationCondition* stop) const;
  LocalPlanOutcome grasp_phase(const Grasp& target, std::vector<Configuration>& out, double& margin,
                               std::size_t& solves, const TerminationCondition* stop) const;

  // Bisection of the rigid phase's pose grid: certify(i, j) proves the motion from grid[i] to
  // grid[j] valid, computing margins of middle poses where the ends' do not suffice, and
  // advances certified_to over what it proved.
  struct RigidCertification {
    const LocalPlanner& planner;
    const std::vector<Configuration>& grid;
    RigidCheck check;
    std::vector<double> margins;  // NaN where not computed
    std::size_t certified_to = 0;
    bool certify(std::size_t i, std::size_t j);
  };

  const Plate& plate_;
  const ShapeSolver& solver_;
  const ConfigurationValidator& validator_;
  LocalPlannerOptions options_;
};

}  // namespace fprm
