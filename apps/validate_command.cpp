// fprm validate: re-checks a path file against its scene, independently of the planner that
// wrote it (docs/path-format.md).

#include <iomanip>
#include <iostream>
#include <memory>

#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "fprm/api/thread_limit.hpp"
#include "fprm/api/validate_scene_path.hpp"
#include "fprm/io/equilibrium_json.hpp"
#include "fprm/io/path_file.hpp"

namespace fprm::cli {

namespace {

struct ValidateFlags {
  std::string scene, path;
  bool json = false;
  int threads = 0;
};

int run_validate(const ValidateFlags& flags) {
  as_flags([&] { checked_threads(flags.threads); });
  const Scene scene = read_scene(flags.scene);
  const PathFile path = read_path_file(flags.path);
  const PathValidation validation = validate_scene_path(scene, path, flags.path, flags.threads);
  const PathReport& report = validation.report;
  const PathRules& rules = validation.rules;

  if (flags.json) {
    nlohmann::json problems = nlohmann::json::array();
    for (const PathProblem& problem : report.problems)
      problems.push_back({{"waypoint", problem.waypoint}, {"problem", problem.what}});
    std::cout << nlohmann::json{{"valid", report.valid()},
                                {"waypoints", report.waypoints},
                                {"largest_step", report.largest_step},
                                {"resolution", rules.resolution},
                                {"largest_equilibrium_drift", report.largest_equilibrium_drift},
                                {"largest_energy", report.largest_energy},
                                {"length", report.length},
                                {"certified_clearance", finite_or_null(report.certified_clearance)},
                                {"certified_clearance_step", report.certified_clearance_step},
                                {"certified_clearance_at", report.certified_clearance_at},
                                {"least_self_distance", finite_or_null(report.least_self_distance)},
                                {"certificate_evaluations", report.certificate_evaluations},
                                {"branch_solves", report.branch_solves},
                                {"problems", problems}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << std::setprecision(4) << flags.path << ": " << report.waypoints
              << " waypoints; largest step " << report.largest_step << " m (resolution "
              << rules.resolution << " m); largest re-minimization drift "
              << report.largest_equilibrium_drift << " m; largest energy " << report.largest_energy
              << " J\n";
    if (report.valid())
      std::cout << "  certified clearance " << report.certified_clearance
                << " m between the plate's solid and the obstacles over the whole motion (least "
                   "at step "
                << report.certified_clearance_step << " -> " << report.certified_clearance_step + 1
                << ", s = " << report.certified_clearance_at << "); required " << scene.clearance
                << " m\n";
    const std::size_t shown = std::min<std::size_t>(report.problems.size(), 20);
    for (std::size_t i = 0; i < shown; ++i)
      std::cout << "  waypoint " << report.problems[i].waypoint << ": " << report.problems[i].what
                << "\n";
    if (report.problems.size() > shown)
      std::cout << "  ... and " << report.problems.size() - shown << " more problems\n";
    std::cout << (report.valid() ? "valid" : "NOT valid") << "\n";
  }
  return report.valid() ? exit_code::ok : exit_code::not_valid;
}

}  // namespace

void add_validate_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<ValidateFlags>();
  CLI::App* command = app.add_subcommand(
      "validate",
      "Re-check a path file against its scene: grasps, equilibria, elastic limits, "
      "self-contact, the certified motion of the thick plate between waypoints, one equilibrium "
      "branch, workspace and step size (exit 0 valid, 5 not valid, 2 bad input)");
  command->add_option("scene", flags->scene, "Scene file")->required()->check(CLI::ExistingFile);
  command->add_option("path", flags->path, "Path file (fprm-path JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_flag("--json", flags->json, "Print one JSON object instead of a summary");
  command->add_option("--threads", flags->threads,
                      "Worker threads (default: all cores); the verdict does not depend on it");
  command->callback([flags, &action] { action = [flags] { return run_validate(*flags); }; });
}

}  // namespace fprm::cli
