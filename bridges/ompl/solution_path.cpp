#include "fprm/bridges/ompl/solution_path.hpp"

#include <algorithm>

namespace fprm::ompl_bridge {

std::optional<std::vector<Configuration>> dense_path(const LocalPlanner& planner,
                                                     std::span<const Configuration> states) {
  std::vector<Configuration> dense;
  if (states.empty()) return dense;
  dense.push_back(states.front());
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    LocalPath edge = planner.plan(states[i], states[i + 1]);
    if (!edge.success()) {
      edge = planner.plan(states[i + 1], states[i]);
      if (!edge.success()) return std::nullopt;
      std::reverse(edge.configurations.begin(), edge.configurations.end());
    }
    // Each edge starts where the last one ended (the same state); the end is the state itself.
    dense.insert(dense.end(), std::make_move_iterator(edge.configurations.begin() + 1),
                 std::make_move_iterator(edge.configurations.end()));
  }
  return dense;
}

}  // namespace fprm::ompl_bridge
