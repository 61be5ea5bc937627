#include "fprm/planning/termination_condition.hpp"

#include <cmath>

namespace fprm {

TerminationCondition TerminationCondition::after_seconds(double seconds) {
  TerminationCondition condition;
  if (std::isfinite(seconds))
    condition.deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(seconds));
  return condition;
}

TerminationCondition& TerminationCondition::with_max_nodes(std::size_t nodes) {
  max_nodes_ = nodes;
  return *this;
}

TerminationCondition& TerminationCondition::with_max_steps(std::size_t steps) {
  max_steps_ = steps;
  return *this;
}

TerminationCondition& TerminationCondition::with_cancel_flag(const std::atomic<bool>& cancelled) {
  cancelled_ = &cancelled;
  return *this;
}

bool TerminationCondition::reached(std::size_t nodes, std::size_t steps) const {
  return nodes >= max_nodes_ || steps >= max_steps_ || out_of_time();
}

bool TerminationCondition::out_of_time() const {
  return (cancelled_ && cancelled_->load(std::memory_order_relaxed)) || Clock::now() >= deadline_;
}

}  // namespace fprm
