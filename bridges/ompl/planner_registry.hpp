#pragma once
/// The OMPL geometric planners fprm can run, by their OMPL class names.

#include <ompl/base/Planner.h>
#include <string>

#include "fprm/bridges/ompl/planner_names.hpp"

namespace fprm::ompl_bridge {

/// A planner of class `name` (one of planner_names()) with OMPL's default settings on `si`.
/// Throws std::invalid_argument for any other name.
ompl::base::PlannerPtr make_planner(const std::string& name,
                                    const ompl::base::SpaceInformationPtr& si);

}  // namespace fprm::ompl_bridge
