#pragma once
/// The connection strategy of f-PRM (paper section 3.1 step 2, with fprm's grouping, candidate
/// spacing and failure memo; docs/planner.md, step 3): which nodes a node tries to join, in which
/// order, and the roadmap edges that result.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

#include "fprm/planning/edge_validator.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/roadmap.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm {

/// Connects roadmap nodes to their candidates with local plans, evaluated in parallel in waves of
/// a fixed size and merged in order, so that the edges do not depend on the thread count. Keeps
/// the memo of grasp phases that failed for a mechanical reason. Not thread-safe.
class RoadmapConnector {
 public:
  /// The roadmap, validator and options must outlive the connector; `plate_length` is L, m.
  RoadmapConnector(Roadmap& roadmap, const EdgeValidator& edges, const PlannerOptions& options,
                   double plate_length);

  /// Which local plans connect() tries: all of each node's candidates, only those sharing its
  /// grasp and shape (rigid motions), or all but at most K per component of the given nodes.
  enum class Scope { all, same_shape, per_component_budget };
  /// Tries each node's candidates() not yet in its component, until the termination condition
  /// is reached (`basic_steps` is the planner's count for it).
  void connect(const std::vector<std::size_t>& nodes, const TerminationCondition& condition,
               std::size_t basic_steps, Scope scope = Scope::all);
  /// connect() for freshly sampled nodes: within their sampled grasps first, then a budget of K
  /// attempts per component (the paper's strategy: connect() as it is).
  void connect_fresh(const std::vector<std::size_t>& fresh, const TerminationCondition& condition,
                     std::size_t basic_steps);

  /// Up to k nodes near v (v excluded) that `accept` takes, nearest first, those of one component
  /// spaced at least planner_tuning::kCandidateSpacing resolutions apart.
  std::vector<std::size_t> nearest_matching(std::size_t v, std::size_t k,
                                            const std::function<bool(std::size_t)>& accept) const;
  /// The nodes v tries: K nodes of other components, the nearest of each other component first
  /// (the paper's strategy: the K nearest).
  std::vector<std::size_t> candidates(std::size_t v) const;

  /// Local plans not run since clear(): the same grasp-and-shape cells failed mechanically.
  std::uint64_t skipped() const { return skipped_; }
  /// Forgets the failure memo and the count.
  void clear();

 private:
  bool paper() const { return options_.strategy == PlannerStrategy::paper; }

  Roadmap& roadmap_;
  const EdgeValidator& edges_;
  const PlannerOptions& options_;
  double plate_length_;
  /// Keys of (from, to) grasp-and-shape pairs whose grasp phase failed for a pose-independent
  /// reason (inadmissible, snap-through, shape mismatch); see connect().
  std::unordered_set<std::uint64_t> mechanical_failures_;
  std::uint64_t skipped_ = 0;
};

}  // namespace fprm
