#pragma once
/// An fprm planning problem stated for OMPL: space information and problem definition.

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include "fprm/bridges/ompl/plate_state_space.hpp"
#include "fprm/planning/local_planner.hpp"

namespace fprm::ompl_bridge {

/// Space information over a PlateStateSpace for `options`' grasp box and workspace (resolved
/// options: see fprm::resolved), with PlateValidityChecker and LocalPlannerMotionValidator, set
/// up. Every referenced object must outlive it.
ompl::base::SpaceInformationPtr make_space_information(const Plate& plate,
                                                       const ShapeSolver& solver,
                                                       const ConfigurationValidator& validator,
                                                       const LocalPlanner& local_planner,
                                                       const PlannerOptions& options);

/// Start and goal states (configurations with their shapes: see checked_query_endpoint) and the
/// path-length objective with an infinite cost threshold, so that every planner, the
/// asymptotically optimal ones included, stops at its first solution (fprm does too).
ompl::base::ProblemDefinitionPtr make_problem_definition(const ompl::base::SpaceInformationPtr& si,
                                                         const Configuration& start,
                                                         const Configuration& goal);

}  // namespace fprm::ompl_bridge
