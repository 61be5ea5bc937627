#pragma once
/// The query's two components grown as trees toward random targets and toward each other by
/// short motions, RRT-Connect (Kuffner and LaValle 2000) on the equilibrium manifold: the
/// planner's `trees` strategy and a part of the default's basic step (docs/planner.md, "Trees").

#include <atomic>
#include <cstdint>
#include <optional>
#include <random>

#include "fprm/planning/configuration_metric.hpp"
#include "fprm/planning/move_chain.hpp"
#include "fprm/planning/wrench_step.hpp"

namespace fprm {

/// Steps of the trees. Thread-safe; counts the equilibria its steps solved.
class QueryTrees {
 public:
  explicit QueryTrees(const MoveContext& context);

  /// A target to grow toward: a grasp uniform in the grasp bounds and a pose uniform in the
  /// workspace (its shape is left empty: a step solves its own).
  Configuration target(std::mt19937_64& engine) const;

  /// The step from `from` toward the grasp and pose of `target`, at most range() long in
  /// `metric`, followed with LocalPlanner::extend() (the shape continued from `from`): the
  /// configuration it reached, if it moved and the local planner replays it from `from`. The
  /// rigid baseline steps in pose only.
  /// With `whole`, sets it to whether the step reached its aim (RRT-Connect's "advanced"; a
  /// blocked step that kept a prefix did not). With `stop`, the local plans end once it is out
  /// of time.
  std::optional<Configuration> step(const Configuration& from, const Configuration& target,
                                    const ConfigurationMetric& metric, bool* whole = nullptr,
                                    const TerminationCondition* stop = nullptr) const;

  /// A round's step from `from` toward `target`, as PlannerOptions::tree_steps says. Wrench
  /// steps: the grasp goes to WrenchStep::aim() of the wrench fitted to `from` with a uniform
  /// draw (halved while the grasp alone would move more than range() in `metric`), the pose a
  /// uniform random fraction of range() toward the target's, and the motion is followed as by
  /// step(). Straight steps, the rigid baseline, a shape the elastica cannot be fitted to and a
  /// draw still too long after its halvings: step(). Draws from `engine` in wrench steps only: the
  /// three coordinates of the draw, then the pose's fraction.
  std::optional<Configuration> explore(const Configuration& from, const Configuration& target,
                                       std::mt19937_64& engine, const ConfigurationMetric& metric,
                                       const TerminationCondition* stop = nullptr) const;

  /// The longest step (m of the metric): planner_tuning::kTreeStepResolutions resolutions.
  double range() const { return range_; }

  std::uint64_t solves() const { return solves_.load(); }
  void reset_counts() { solves_ = 0; }

 private:
  // The motion from `from` to (grasp, pose), followed with LocalPlanner::extend().
  std::optional<Configuration> extension(const Configuration& from, const Grasp& grasp,
                                         const Pose& pose, bool* whole,
                                         const TerminationCondition* stop) const;

  MoveContext context_;
  double range_;
  WrenchStep wrench_;
  mutable std::atomic<std::uint64_t> solves_{0};
};

}  // namespace fprm
