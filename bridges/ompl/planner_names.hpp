#pragma once
/// The names of the OMPL planners fprm can run (no OMPL headers: for command-line checks).

#include <string>
#include <string_view>
#include <vector>

namespace fprm::ompl_bridge {

/// OMPL class names, in the order `fprm plan --help` lists them.
const std::vector<std::string>& planner_names();

/// True if `name` is one of planner_names().
bool is_planner_name(std::string_view name);

}  // namespace fprm::ompl_bridge
