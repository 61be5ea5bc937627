#pragma once
// fprm plan --planner ompl:NAME (docs/ompl.md): the scene planned by an OMPL planner through the
// fprm::ompl bridge. Built without OMPL, every ompl: name is refused (exit 2).

#include <chrono>
#include <string>
#include <vector>

#include "apps/cancellation.hpp"
#include "fprm/api/scene_setup.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm::cli {

/// The values --planner accepts besides "fprm": "ompl:" + each OMPL planner name (none when
/// built without OMPL).
std::vector<std::string> ompl_planner_choices();

/// Empty if `planner` is "fprm" or one of ompl_planner_choices(); else why not, naming it.
std::string planner_choice_error(const std::string& planner);

/// A planner as `fprm bench --planners` names it: "fprm", "ompl:NAME", or
/// "ompl:NAME:KEY=VALUE:..." with OMPL planner parameters (those `fprm plan --planner-param`
/// takes), so that one planner can be benchmarked under several settings.
struct PlannerSpec {
  std::string planner;                  ///< "fprm" or "ompl:NAME"
  std::vector<std::string> parameters;  ///< KEY=VALUE, in order
};

/// Parses `text`; throws InputError (flag `flag`, value `text`) for an unknown planner, a
/// parameter that is not KEY=VALUE, or one the planner does not have or accept.
PlannerSpec parse_planner_spec(const std::string& text, const std::string& flag);

/// What run_plan has prepared, and its output flags.
struct OmplPlanRun {
  const Scene& scene;
  const PlannerSettings& settings;  ///< with --seed and --max-time applied
  const SceneSetup& setup;
  const ShapeSolver& solver;
  std::string planner;  ///< "ompl:NAME"
  /// --planner-param NAME=VALUE, in order: OMPL planner parameters (docs/ompl.md).
  std::vector<std::string> planner_parameters;
  std::string out;
  bool roadmap = false;  ///< --roadmap given (f-PRM only)
  bool quiet = false, smooth = true, json_stats = false;
  std::chrono::steady_clock::time_point started;
  const Cancellation& cancellation;  ///< a signal stops the planner and writes no path
};

/// Plans, prints and writes like fprm plan; returns its exit code.
int run_ompl_plan(const OmplPlanRun& run);

}  // namespace fprm::cli
