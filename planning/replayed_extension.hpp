#pragma once
/// One straight extension of a move (a random-walk leg, a tree step) whose end may join the
/// roadmap: kept only where the edge from the move's origin replays it.

#include <cstdint>
#include <optional>

#include "fprm/planning/local_planner.hpp"

namespace fprm {

/// LocalPlanner::extend() from `from` toward `grasp` and `pose`. If it reached them, the
/// configuration reached (exactly what the edge's local plan from `from` replays: plan() is
/// extend() plus the end-shape test, passed at distance zero); if it was blocked on the way,
/// the last configuration reached if the local planner connects it from `from` on its own
/// terms; nothing if it did not move or that fails. `solves` grows by the equilibria solved.
/// `reached_target` (if given) says whether extend() reached the target. With `stop`, both
/// local plans end once it is out of time (LocalPlanner::extend()); a stopped replay keeps
/// nothing.
std::optional<Configuration> replayed_extension(const LocalPlanner& planner,
                                                const Configuration& from, const Grasp& grasp,
                                                const Pose& pose, std::uint64_t& solves,
                                                bool* reached_target = nullptr,
                                                const TerminationCondition* stop = nullptr);

}  // namespace fprm
