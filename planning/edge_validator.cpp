#include "fprm/planning/edge_validator.hpp"

namespace fprm {

LocalPath EdgeValidator::plan(const Roadmap& roadmap, std::size_t from, std::size_t to,
                              const TerminationCondition* stop) const {
  plans_.fetch_add(1, std::memory_order_relaxed);
  LocalPath path =
      planner_.plan(roadmap.node(from).configuration, roadmap.node(to).configuration, stop);
  if (path.success()) successes_.fetch_add(1, std::memory_order_relaxed);
  solves_.fetch_add(path.solves, std::memory_order_relaxed);
  return path;
}

EdgeValidator::Counts EdgeValidator::counts() const {
  return {plans_.load(), successes_.load(), solves_.load()};
}

void EdgeValidator::reset_counts() { plans_ = successes_ = solves_ = 0; }

}  // namespace fprm
