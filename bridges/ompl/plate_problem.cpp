#include "fprm/bridges/ompl/plate_problem.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <limits>

#include "fprm/bridges/ompl/local_planner_motion_validator.hpp"
#include "fprm/bridges/ompl/plate_validity_checker.hpp"

namespace fprm::ompl_bridge {

namespace ob = ompl::base;

ob::SpaceInformationPtr make_space_information(const Plate& plate, const ShapeSolver& solver,
                                               const ConfigurationValidator& validator,
                                               const LocalPlanner& local_planner,
                                               const PlannerOptions& options) {
  auto space =
      std::make_shared<PlateStateSpace>(plate, solver, options.grasp_bounds, options.workspace);
  space->set_sampler_seed(options.seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<PlateValidityChecker>(si, validator));
  si->setMotionValidator(std::make_shared<LocalPlannerMotionValidator>(si, local_planner));
  si->setup();
  return si;
}

ob::ProblemDefinitionPtr make_problem_definition(const ob::SpaceInformationPtr& si,
                                                 const Configuration& start,
                                                 const Configuration& goal) {
  const auto& space = *si->getStateSpace()->as<PlateStateSpace>();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si), g(si);
  space.set_configuration(s.get(), start, true);
  space.set_configuration(g.get(), goal, true);
  pdef->setStartAndGoalStates(s, g);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);
  return pdef;
}

}  // namespace fprm::ompl_bridge
