#include "fprm/bridges/ompl/local_planner_motion_validator.hpp"

#include <ompl/base/SpaceInformation.h>

#include "fprm/bridges/ompl/plate_state_space.hpp"

namespace fprm::ompl_bridge {

LocalPlannerMotionValidator::LocalPlannerMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                                         const LocalPlanner& planner)
    : ompl::base::MotionValidator(si),
      plate_space_(*si->getStateSpace()->as<PlateStateSpace>()),
      planner_(planner) {}

bool LocalPlannerMotionValidator::plan(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const {
  // Planners hand over interpolated states unchecked (OMPL's DiscreteMotionValidator checks the
  // end state too), and the local planner's precondition is two valid equilibria.
  if (!si_->isValid(s2)) {
    invalid_targets_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const LocalPlanOutcome outcome =
      planner_.plan(plate_space_.configuration(s1), plate_space_.configuration(s2)).outcome;
  outcomes_[std::size_t(outcome)].fetch_add(1, std::memory_order_relaxed);
  return outcome == LocalPlanOutcome::success;
}

bool LocalPlannerMotionValidator::checkMotion(const ompl::base::State* s1,
                                              const ompl::base::State* s2) const {
  const bool valid = plan(s1, s2);
  ++(valid ? valid_ : invalid_);
  motions_.fetch_add(1, std::memory_order_relaxed);
  if (valid) valid_motions_.fetch_add(1, std::memory_order_relaxed);
  return valid;
}

bool LocalPlannerMotionValidator::checkMotion(
    const ompl::base::State* s1, const ompl::base::State* s2,
    std::pair<ompl::base::State*, double>& lastValid) const {
  if (checkMotion(s1, s2)) return true;
  const Configuration from = plate_space_.configuration(s1);
  const Configuration to = plate_space_.configuration(s2);
  const LocalPath reached = planner_.extend(from, to.grasp, to.pose);
  lastValid.second = 0.0;
  const Configuration& last = reached.configurations.back();
  const double total = plate_space_.metric().distance(from, to);
  if (reached.configurations.size() > 1 && total > 0.0 && planner_.plan(from, last).success())
    lastValid.second = std::min(1.0, plate_space_.metric().distance(from, last) / total);
  if (lastValid.first != nullptr)
    plate_space_.set_configuration(lastValid.first, lastValid.second > 0.0 ? last : from, true);
  return false;
}

}  // namespace fprm::ompl_bridge
