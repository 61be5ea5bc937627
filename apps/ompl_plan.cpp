// fprm plan --planner ompl:NAME through the fprm::ompl bridge (docs/ompl.md).

#include "apps/ompl_plan.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/exit_codes.hpp"
#include "fprm/bridges/ompl/ompl_planner.hpp"
#include "fprm/bridges/ompl/planner_names.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/planning/elastica_shape_solver.hpp"
#include "fprm/planning/path_smoother.hpp"

namespace fprm::cli {

namespace {

constexpr std::string_view kOmplPrefix = "ompl:";

std::string choices_text() {
  std::string text = "fprm";
  for (const std::string& choice : ompl_planner_choices()) text += ", " + choice;
  return text;
}

nlohmann::json stats_json(const ompl_bridge::OmplPlanner& planner, PlannerStatus status,
                          double seconds, const OmplPlanRun& run) {
  const ompl_bridge::OmplPlannerStats stats = planner.stats();
  const nlohmann::json settings(planner.planner_settings());
  nlohmann::json failures = nlohmann::json::object();
  for (const auto& [why, count] : stats.motion_failures) failures[why] = count;
  return {{"status", std::string(to_string(status))},
          {"planner", run.planner},
          {"planner_settings", settings},
          {"ompl_status", stats.ompl_status},
          {"seed", run.settings.options.seed},
          {"seconds", seconds},
          {"graph_states", stats.graph_states},
          {"graph_motions", stats.graph_motions},
          {"local_plans", stats.motions_checked},
          {"local_plan_successes", stats.motions_valid},
          {"local_plan_failures", failures},
          {"equilibria", stats.equilibria},
          {"collision_checks", stats.collision_checks},
          {"solution_states", stats.solution_states}};
}

/// KEY=VALUE texts as the bridge takes them; throws InputError naming `flag` and `given` (the
/// flag's whole value), or the text at fault if `given` is empty.
ompl_bridge::PlannerParameters parsed_parameters(const std::vector<std::string>& texts,
                                                 const std::string& flag,
                                                 const std::string& given = "") {
  ompl_bridge::PlannerParameters parameters;
  for (const std::string& text : texts) {
    const std::size_t equals = text.find('=');
    if (equals == 0 || equals == std::string::npos)
      throw InputError("", flag, given.empty() ? text : given,
                       "parameter '" + text + "' must be NAME=VALUE, e.g. range=0.05");
    parameters.emplace_back(text.substr(0, equals), text.substr(equals + 1));
  }
  return parameters;
}

}  // namespace

PlannerSpec parse_planner_spec(const std::string& text, const std::string& flag) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  PlannerSpec spec{text, {}};
  if (parts.size() > 2) {
    spec.planner = parts[0] + ":" + parts[1];
    spec.parameters.assign(parts.begin() + 2, parts.end());
  }
  if (const std::string error = planner_choice_error(spec.planner); !error.empty())
    throw InputError("", flag, text, error);
  const std::string error = ompl_bridge::planner_parameters_error(
      spec.planner.substr(std::min(spec.planner.size(), kOmplPrefix.size())),
      parsed_parameters(spec.parameters, flag, text));
  if (!error.empty()) throw InputError("", flag, text, error);
  return spec;
}

std::vector<std::string> ompl_planner_choices() {
  std::vector<std::string> out;
  for (const std::string& name : ompl_bridge::planner_names())
    out.push_back(std::string(kOmplPrefix) + name);
  return out;
}

std::string planner_choice_error(const std::string& planner) {
  if (planner == "fprm") return "";
  if (planner.starts_with(kOmplPrefix) &&
      ompl_bridge::is_planner_name(planner.substr(kOmplPrefix.size())))
    return "";
  return planner + " is not a planner; known: " + choices_text();
}

int run_ompl_plan(const OmplPlanRun& run) {
  if (const std::string error = planner_choice_error(run.planner); !error.empty())
    throw InputError("", "--planner", run.planner, error);
  if (run.settings.options.rigid)
    throw InputError("", "--rigid", "", "is f-PRM's rigid baseline; not with --planner ompl:");
  if (run.roadmap)
    throw InputError("", "--roadmap", "", "saves f-PRM roadmaps; not with --planner ompl:");
  ompl::msg::setLogLevel(run.quiet ? ompl::msg::LOG_NONE : ompl::msg::LOG_WARN);
  // OMPL seeds its process-wide generator once, before the first OMPL object exists.
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(run.settings.options.seed & 0xffffffffu));
  const std::string name = run.planner.substr(kOmplPrefix.size());
  const ompl_bridge::PlannerParameters parameters =
      parsed_parameters(run.planner_parameters, "--planner-param");
  if (const std::string error = ompl_bridge::planner_parameters_error(name, parameters);
      !error.empty()) {
    std::string given;
    for (const std::string& text : run.planner_parameters)
      given += (given.empty() ? "" : " ") + text;
    throw InputError("", "--planner-param", given, error);
  }
  ompl_bridge::OmplPlanner planner(run.scene.plate, run.solver, run.setup.validator,
                                   run.settings.options, name, parameters);
  planner.set_query(run.setup.start, run.setup.goal);
  const PlannerStatus status =
      planner.solve(TerminationCondition::after_seconds(run.settings.max_time)
                        .with_cancel_flag(run.cancellation.flag()));
  if (run.cancellation.cancelled()) {
    std::cerr << "fprm: cancelled by a signal; no path written\n";
    return run.cancellation.exit_code();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run.started).count();
  nlohmann::json stats = stats_json(planner, status, seconds, run);
  if (!run.quiet)
    std::cerr << "fprm plan: " << run.planner << " " << stats["status"].get<std::string>() << " in "
              << std::fixed << std::setprecision(2) << seconds << " s ("
              << stats["ompl_status"].get<std::string>() << "): " << stats["graph_states"]
              << " states, " << stats["graph_motions"] << " motions; "
              << stats["local_plan_successes"] << "/" << stats["local_plans"] << " local plans, "
              << stats["equilibria"] << " equilibria, " << stats["collision_checks"]
              << " collision checks\n";
  if (run.json_stats) std::cout << stats.dump(2) << "\n";
  if (status != PlannerStatus::solved) {
    std::cerr << "fprm: no path within the budget (" << to_string(status) << ")\n";
    return exit_code::no_path;
  }
  std::vector<Configuration> path = planner.path();
  if (run.smooth) {
    SmoothingOptions smoothing;
    smoothing.seed = run.settings.options.seed;
    SmoothingResult smoothed =
        smooth_path(path, run.scene.plate, planner.local_planner(), run.solver, smoothing);
    path = std::move(smoothed.path);
    stats["smoothing"] = {{"attempts", smoothed.attempts}, {"shortcuts", smoothed.shortcuts}};
    if (run.cancellation.cancelled()) {
      std::cerr << "fprm: cancelled by a signal while smoothing; no path written\n";
      return run.cancellation.exit_code();
    }
  }
  stats["waypoints"] = path.size();
  std::vector<StartWrench> starts;
  if (const auto* elastica = dynamic_cast<const ElasticaShapeSolver*>(&run.solver))
    starts = planned_starts(*elastica, path);
  write_path_file(run.out, PathFile{run.scene.plate, path, stats, starts});
  if (!run.quiet)
    std::cerr << "fprm plan: wrote " << path.size() << " waypoints to " << run.out << "\n";
  return exit_code::ok;
}

}  // namespace fprm::cli
