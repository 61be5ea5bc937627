#pragma once
/// When the planner must stop: a budget of wall time, roadmap nodes and basic steps (after OMPL's
/// PlannerTerminationCondition). Whichever runs out first ends planning.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <limits>

namespace fprm {

class TerminationCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// No limit at all (combine with the with_* setters).
  TerminationCondition() = default;
  /// Stop `seconds` of wall time after this call.
  static TerminationCondition after_seconds(double seconds);

  TerminationCondition& with_max_nodes(std::size_t nodes);
  TerminationCondition& with_max_steps(std::size_t steps);
  /// Also stop once `cancelled` is true (set from a signal handler, say); it must outlive this.
  TerminationCondition& with_cancel_flag(const std::atomic<bool>& cancelled);

  /// True once the deadline has passed, the roadmap has at least max_nodes nodes, or max_steps
  /// basic steps have run. Time is the only non-deterministic limit.
  bool reached(std::size_t nodes, std::size_t steps) const;
  /// True once the deadline has passed or the cancel flag is set.
  bool out_of_time() const;

 private:
  Clock::time_point deadline_ = Clock::time_point::max();
  std::size_t max_nodes_ = std::numeric_limits<std::size_t>::max();
  std::size_t max_steps_ = std::numeric_limits<std::size_t>::max();
  const std::atomic<bool>* cancelled_ = nullptr;
};

}  // namespace fprm
