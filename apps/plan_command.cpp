// fprm plan: an f-PRM path (paper section 3) from the scene's start to its goal, written as an
// fprm-path file; optionally on a roadmap saved by an earlier run (--roadmap), written back grown.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>

#include "apps/cancellation.hpp"
#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "apps/ompl_plan.hpp"
#include "fprm/api/plan_scene.hpp"
#include "fprm/api/scene_setup.hpp"
#include "fprm/api/thread_limit.hpp"
#include "fprm/io/output_file.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/planning/plate_shape_solver.hpp"

namespace fprm::cli {

namespace {

struct PlanFlags {
  std::string scene;
  std::string out = "path.json";
  std::string roadmap;                          ///< empty: plan from scratch and save nothing
  std::string planner = "fprm";                 ///< or "ompl:NAME" (apps/ompl_plan.hpp)
  std::vector<std::string> planner_parameters;  ///< NAME=VALUE, for ompl:NAME
  std::string seed;                             ///< empty: the scene's planner.seed
  std::optional<double> max_time;
  int threads = 0;
  bool rigid = false;
  bool quiet = false;
  bool smooth = true;
  bool json_stats = false;
};

/// The progress line is redrawn at most this often (s): ten updates per second read as live
/// without flooding a slow terminal.
constexpr double kProgressInterval = 0.1;

/// One self-overwriting status line on stderr while the planner runs, drawn only when stderr is a
/// terminal (tests and logs see nothing) and at most once per kProgressInterval.
class ProgressLine {
 public:
  ProgressLine(bool enabled, std::chrono::steady_clock::time_point started)
      : enabled_(enabled && ::isatty(2) == 1), started_(started) {}

  void update(const PlannerStats& stats) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && std::chrono::duration<double>(now - last_).count() < kProgressInterval) return;
    last_ = now;
    drawn_ = true;
    // solve() returns as soon as start and goal share a component, so while it runs they do not.
    std::fprintf(stderr,
                 "\rfprm plan: %zu nodes, %zu edges, %zu components, %.1f s, start and goal not "
                 "connected yet\x1b[K",
                 stats.nodes, stats.edges, stats.components,
                 std::chrono::duration<double>(now - started_).count());
    std::fflush(stderr);
  }

  /// Erases the line (if one was drawn), so that the summary starts on a clean line.
  void clear() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\x1b[K");
    std::fflush(stderr);
    drawn_ = false;
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point started_, last_;
};

void print_summary(std::ostream& out, const nlohmann::json& stats) {
  out << "fprm plan: " << stats["status"].get<std::string>() << " in " << std::fixed
      << std::setprecision(2) << stats["seconds"].get<double>() << " s: " << stats["nodes"]
      << " nodes, " << stats["edges"] << " edges, " << stats["components"] << " components; "
      << stats["local_plan_successes"] << "/" << stats["local_plans"] << " local plans, "
      << stats["equilibria"] << " equilibria, " << stats["collision_checks"]
      << " collision checks; time: sampling " << stats["phase_seconds"]["sampling"].get<double>()
      << " s, connection " << stats["phase_seconds"]["connection"].get<double>()
      << " s, enhancement " << stats["phase_seconds"]["enhancement"].get<double>() << " s\n";
}

void print_smoothing(std::ostream& out, const SmoothingResult& result) {
  out << std::setprecision(3) << "fprm plan: smoothing took " << result.shortcuts << " of "
      << result.attempts << " shortcuts: plate motion " << result.before.length << " m -> "
      << result.after.length << " m, largest energy " << result.before.max_energy << " J -> "
      << result.after.max_energy << " J\n";
}

int run_plan(const PlanFlags& flags) {
  const auto started = std::chrono::steady_clock::now();
  // A signal stops the planner at its next budget check; the roadmap is still saved.
  const Cancellation cancellation(Cancellation::Mode::cooperative);
  const Scene scene = read_scene(flags.scene);
  PlanRequest request;
  if (!flags.seed.empty()) request.seed = seed_flag(flags.seed);
  request.max_time = flags.max_time;
  request.rigid = flags.rigid;
  request.smooth = flags.smooth;
  request.threads = flags.threads;
  request.roadmap = flags.roadmap;
  request.cancel = &cancellation.flag();
  const PlannerSettings settings = as_flags([&] { return plan_settings(scene, request); });
  std::vector<std::string> inputs = {flags.scene};
  for (const ObstaclePart& part : scene.obstacles) inputs.push_back(part.path);
  if (!flags.roadmap.empty()) require_safe_output(flags.roadmap, "--roadmap", inputs);
  inputs.push_back(flags.roadmap);
  require_safe_output(flags.out, "--out", inputs);

  if (flags.planner == "fprm" && !flags.planner_parameters.empty())
    throw InputError("", "--planner-param", flags.planner_parameters.front(),
                     "sets an OMPL planner's parameter: only with --planner ompl:NAME (f-PRM's "
                     "settings are the scene's planner object)");
  if (flags.planner != "fprm") {
    const ThreadLimit parallelism(flags.threads);
    const SceneSetup setup(scene);
    const std::unique_ptr<const ShapeSolver> solver =
        plate_shape_solver(scene.plate, SolveOptions{}, setup.validator.rules().mesh);
    return run_ompl_plan({scene, settings, setup, *solver, flags.planner, flags.planner_parameters,
                          flags.out, !flags.roadmap.empty(), flags.quiet, flags.smooth,
                          flags.json_stats, started, cancellation});
  }
  ProgressLine progress(!flags.quiet, started);
  request.progress = [&progress](const PlannerStats& now) { progress.update(now); };
  const PlanResult result = plan_scene(scene, request);
  progress.clear();

  if (!flags.roadmap.empty() && !flags.quiet)
    std::cerr << "fprm plan: roadmap " << flags.roadmap << ": loaded "
              << result.roadmap_loaded_nodes << " nodes, saved " << result.roadmap_nodes
              << " nodes and " << result.roadmap_edges << " edges\n";
  if (result.cancelled == PlanResult::Cancelled::planning) {
    std::cerr << "fprm: cancelled by a signal; no path written"
              << (flags.roadmap.empty() ? std::string() : ", roadmap saved to " + flags.roadmap)
              << "\n";
    return cancellation.exit_code();
  }
  if (!flags.quiet) print_summary(std::cerr, result.stats);
  if (flags.json_stats) std::cout << result.stats.dump(2) << "\n";
  if (result.status != PlannerStatus::solved) {
    std::cerr << "fprm: no path within the budget (" << to_string(result.status) << ")\n";
    return exit_code::no_path;
  }
  if (result.smoothing && !flags.quiet) print_smoothing(std::cerr, *result.smoothing);
  if (result.cancelled == PlanResult::Cancelled::smoothing) {
    std::cerr << "fprm: cancelled by a signal while smoothing; no path written\n";
    return cancellation.exit_code();
  }
  write_path_file(flags.out, result.path_file());
  if (!flags.quiet)
    std::cerr << "fprm plan: wrote " << result.path.size() << " waypoints to " << flags.out
              << "; certified clearance " << std::defaultfloat << std::setprecision(4)
              << result.certified_clearance << " m over the whole motion\n";
  return exit_code::ok;
}

}  // namespace

void add_plan_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<PlanFlags>();
  CLI::App* command = app.add_subcommand(
      "plan",
      "Plan a quasi-static, collision-free path from the scene's start to its goal (exit 0 "
      "found, 3 no path within the budget, 2 bad input)");
  command->add_option("scene", flags->scene, "Scene file (fprm-scene JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", flags->out, "Path file to write (default path.json)");
  command->add_option("--roadmap", flags->roadmap,
                      "Roadmap file (fprm-roadmap): if it exists, plan on it (it must have been "
                      "built for this scene, plate and resolution); afterwards write the grown "
                      "roadmap to it, solved or not");
  command
      ->add_option("--planner", flags->planner,
                   "fprm (default) or ompl:NAME, an OMPL planner through the bridge "
                   "(docs/ompl.md)")
      ->check(CLI::Validator([](std::string& value) { return planner_choice_error(value); },
                             "PLANNER"));
  command->add_option("--planner-param", flags->planner_parameters,
                      "NAME=VALUE: set the OMPL planner's parameter NAME (OMPL's name, e.g. "
                      "range=0.05); repeatable; only with --planner ompl:NAME");
  command->add_option("--seed", flags->seed, "Random seed (default: the scene's planner.seed)");
  command->add_option("--max-time", flags->max_time,
                      "Wall-time budget, s (default: the scene's planner.max_time, else 60)");
  command->add_option("--threads", flags->threads, "Worker threads (default: all cores)");
  command->add_flag("--rigid", flags->rigid,
                    "Rigid baseline: keep the start's grasp and shape all the way");
  command->add_flag("--smooth,!--no-smooth", flags->smooth,
                    "Shortcut the path under the same constraints (default on)");
  command->add_flag("--quiet", flags->quiet, "No summary on stderr");
  command->add_flag("--json-stats", flags->json_stats, "Print the statistics as JSON on stdout");
  command->callback([flags, &action] { action = [flags] { return run_plan(*flags); }; });
}

}  // namespace fprm::cli
