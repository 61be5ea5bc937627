#include "fprm/planning/replayed_extension.hpp"

#include <utility>

namespace fprm {

std::optional<Configuration> replayed_extension(const LocalPlanner& planner,
                                                const Configuration& from, const Grasp& grasp,
                                                const Pose& pose, std::uint64_t& solves,
                                                bool* reached_target,
                                                const TerminationCondition* stop) {
  LocalPath path = planner.extend(from, grasp, pose, stop);
  solves += path.solves;
  if (reached_target != nullptr) *reached_target = path.success();
  if (path.configurations.size() < 2) return std::nullopt;
  if (!path.success()) {
    const LocalPath replay = planner.plan(from, path.configurations.back(), stop);
    solves += replay.solves;
    if (!replay.success()) return std::nullopt;
  }
  return std::move(path.configurations.back());
}

}  // namespace fprm
