#pragma once
/// The planner's motion validator: the local plan of a roadmap edge (docs/planner.md, step 3),
/// counted as OMPL's MotionValidator counts its checks.

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "fprm/planning/local_planner.hpp"
#include "fprm/planning/roadmap.hpp"

namespace fprm {

/// Plans local paths between roadmap nodes with a LocalPlanner and counts the plans, their
/// successes and the equilibria they solved. plan() is thread-safe.
class EdgeValidator {
 public:
  /// `planner` must outlive the validator.
  explicit EdgeValidator(const LocalPlanner& planner) : planner_(planner) {}

  /// LocalPlanner::plan() from node `from` of `roadmap` to node `to` (with `stop`), counted.
  LocalPath plan(const Roadmap& roadmap, std::size_t from, std::size_t to,
                 const TerminationCondition* stop = nullptr) const;

  struct Counts {
    std::uint64_t plans = 0, successes = 0, solves = 0;
  };
  Counts counts() const;
  void reset_counts();

 private:
  const LocalPlanner& planner_;
  mutable std::atomic<std::uint64_t> plans_{0}, successes_{0}, solves_{0};
};

}  // namespace fprm
