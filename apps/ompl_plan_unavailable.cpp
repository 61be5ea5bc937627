// fprm built without OMPL: no ompl: planner exists.

#include "apps/ompl_plan.hpp"
#include "fprm/geometry/input_error.hpp"

namespace fprm::cli {

std::vector<std::string> ompl_planner_choices() { return {}; }

std::string planner_choice_error(const std::string& planner) {
  if (planner == "fprm") return "";
  return planner + " is not a planner: this fprm was built without OMPL, so only fprm exists";
}

PlannerSpec parse_planner_spec(const std::string& text, const std::string& flag) {
  if (const std::string error = planner_choice_error(text); !error.empty())
    throw InputError("", flag, text, error);
  return {text, {}};
}

int run_ompl_plan(const OmplPlanRun& run) {
  throw InputError("", "--planner", run.planner, planner_choice_error(run.planner));
}

}  // namespace fprm::cli
