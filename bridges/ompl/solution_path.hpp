#pragma once
/// An OMPL solution path (its states as configurations) made into the dense path fprm writes
/// (docs/path-format.md).

#include <optional>
#include <span>
#include <vector>

#include "fprm/planning/local_planner.hpp"

namespace fprm::ompl_bridge {

/// Replays every edge (a, b) of `states` (start first, goal last) with `planner`:
/// LocalPlanner::plan(a, b), else the reverse of plan(b, a) (bidirectional planners check the
/// edges of their goal tree from the goal outward). Returns every configuration of the replayed
/// local paths in order, each shared end once, so that consecutive ones are at most the
/// resolution apart; nullopt if some edge fails both ways.
std::optional<std::vector<Configuration>> dense_path(const LocalPlanner& planner,
                                                     std::span<const Configuration> states);

}  // namespace fprm::ompl_bridge
