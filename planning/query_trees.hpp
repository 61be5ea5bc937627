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
  std::optional<Configuration> step(const Configuration& from, const Configuration& target,
                                    const ConfigurationMetric& metric) const;

  /// The longest step (m of the metric): planner_tuning::kTreeStepResolutions resolutions.
  double range() const { return range_; }

  std::uint64_t solves() const { return solves_.load(); }
  void reset_counts() { solves_ = 0; }

 private:
  MoveContext context_;
  double range_;
  mutable std::atomic<std::uint64_t> solves_{0};
};

}  // namespace fprm
