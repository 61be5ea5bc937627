// fprm plan: an f-PRM path (paper section 3) from the scene's start to its goal, written as an
// fprm-path file; optionally on a roadmap saved by an earlier run (--roadmap), written back grown.

#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "apps/cancellation.hpp"
#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "apps/ompl_plan.hpp"
#include "apps/scene_setup.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_text.hpp"
#include "fprm/io/output_file.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/io/roadmap_file.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "fprm/planning/flexible_prm.hpp"
#include "fprm/planning/motion_certificate.hpp"
#include "fprm/planning/path_smoother.hpp"

namespace fprm::cli {

namespace {

struct PlanFlags {
  std::string scene;
  std::string out = "path.json";
  std::string roadmap;           ///< empty: plan from scratch and save nothing
  std::string planner = "fprm";  ///< or "ompl:NAME" (apps/ompl_plan.hpp)
  std::string seed;              ///< empty: the scene's planner.seed
  std::optional<double> max_time;
  int threads = 0;
  bool rigid = false;
  bool quiet = false;
  bool smooth = true;
  bool json_stats = false;
};

/// Bounds of --max-time (about 116 days, as planner.max_time) and --threads (far more than any
/// machine fprm runs on has cores; each thread costs a stack).
constexpr double kMaxTimeFlag = 1e7;
constexpr int kMaxThreads = 1024;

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

/// --roadmap FILE: the file, what its roadmap must have been built for, and what was loaded.
struct SavedRoadmap {
  std::string file;
  RoadmapContext context;
  std::size_t loaded_nodes = 0, loaded_edges = 0;

  /// Restores the planner from `file` if it exists (refusing one built for another context).
  SavedRoadmap(std::string roadmap_file, const Scene& scene, FlexiblePrm& planner,
               const SolveOptions& solve_options)
      : file(std::move(roadmap_file)),
        context(roadmap_context(scene, planner.options(), solve_options)) {
    if (!std::filesystem::exists(file)) return;
    RoadmapFile saved = read_roadmap_file(file, context);
    loaded_nodes = saved.roadmap.node_count();
    loaded_edges = saved.roadmap.edge_count();
    planner.restore(std::move(saved.roadmap), saved.streams);
  }

  void save(const FlexiblePrm& planner) const {
    write_roadmap_file(file, context, planner.roadmap(), planner.stream_positions());
  }

  nlohmann::json stats() const {
    return {{"file", file}, {"loaded_nodes", loaded_nodes}, {"loaded_edges", loaded_edges}};
  }
};

nlohmann::json stats_json(const PlannerStats& stats, PlannerStatus status, double seconds,
                          const PlannerSettings& settings, int threads) {
  return {{"status", std::string(to_string(status))},
          {"seed", settings.options.seed},
          {"rigid", settings.options.rigid},
          {"threads", threads},
          {"seconds", seconds},
          {"nodes", stats.nodes},
          {"edges", stats.edges},
          {"components", stats.components},
          {"basic_steps", stats.basic_steps},
          {"local_plans", stats.local_plans},
          {"local_plan_successes", stats.local_plan_successes},
          {"equilibria", stats.equilibria},
          {"collision_checks", stats.collision_checks},
          {"grasps_sampled", stats.grasps_sampled},
          {"grasps_admissible", stats.grasps_admissible},
          {"random_walks", stats.walks},
          {"walk_legs", stats.walk_legs},
          {"walk_nodes", stats.walk_nodes},
          {"equilibria_in_local_plans", stats.plan_equilibria},
          {"equilibria_in_walks", stats.walk_equilibria},
          {"local_plans_skipped", stats.local_plans_skipped},
          {"slides", stats.slides},
          {"one_handed_walks", stats.one_handed_walks},
          {"edge_turns", stats.edge_turns},
          {"move_nodes", stats.move_nodes},
          {"equilibria_in_moves", stats.move_equilibria},
          {"phase_seconds",
           {{"sampling", stats.sampling_seconds},
            {"connection", stats.connection_seconds},
            {"enhancement", stats.enhancement_seconds},
            {"path", stats.path_seconds}}}};
}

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

nlohmann::json quality_json(const PathQuality& quality) {
  return {{"length", quality.length}, {"max_energy", quality.max_energy}, {"cost", quality.cost}};
}

nlohmann::json smoothing_json(const SmoothingResult& result,
                              std::chrono::steady_clock::time_point started) {
  return {{"before", quality_json(result.before)},
          {"after", quality_json(result.after)},
          {"attempts", result.attempts},
          {"shortcuts", result.shortcuts},
          {"seconds",
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()}};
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
  PlannerSettings settings =
      parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace);
  if (!flags.seed.empty()) settings.options.seed = seed_flag(flags.seed);
  if (flags.max_time) {
    if (!(*flags.max_time > 0 && *flags.max_time <= kMaxTimeFlag))
      throw InputError("", "--max-time", number_text(*flags.max_time),
                       "must be a positive number of seconds, at most 1e7");
    settings.max_time = *flags.max_time;
  }
  if (flags.rigid) settings.options.rigid = true;
  require_count("--threads", flags.threads, 0, kMaxThreads);
  std::vector<std::string> inputs = {flags.scene};
  for (const ObstaclePart& part : scene.obstacles) inputs.push_back(part.path);
  if (!flags.roadmap.empty()) require_safe_output(flags.roadmap, "--roadmap", inputs);
  inputs.push_back(flags.roadmap);
  require_safe_output(flags.out, "--out", inputs);
  const int threads =
      flags.threads > 0
          ? flags.threads
          : tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  const tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, threads);

  const SceneSetup setup(scene);
  const SolveOptions solve_options;  // the solver's documented defaults
  const EquilibriumShapeSolver solver(scene.plate, solve_options);
  if (flags.planner != "fprm")
    return run_ompl_plan({scene, settings, setup, solver, flags.planner, flags.out,
                          !flags.roadmap.empty(), flags.quiet, flags.smooth, flags.json_stats,
                          started});
  FlexiblePrm planner(scene.plate, solver, setup.validator, settings.options);
  std::optional<SavedRoadmap> roadmap;
  if (!flags.roadmap.empty()) roadmap.emplace(flags.roadmap, scene, planner, solve_options);
  try {
    planner.set_query(setup.start, setup.goal);
  } catch (const InputError& error) {
    throw error.with_source(scene.path);  // the start or goal the scene file gives
  }
  TerminationCondition budget = TerminationCondition::after_seconds(settings.max_time);
  if (settings.max_nodes > 0) budget.with_max_nodes(settings.max_nodes);
  budget.with_cancel_flag(cancellation.flag());
  ProgressLine progress(!flags.quiet, started);
  const PlannerStatus status =
      planner.solve(budget, [&progress](const PlannerStats& now) { progress.update(now); });
  progress.clear();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  nlohmann::json stats = stats_json(planner.stats(), status, seconds, settings, threads);
  if (roadmap) {
    // Solved or not, the grown roadmap is worth keeping for the next run.
    roadmap->save(planner);
    stats["roadmap"] = roadmap->stats();
    if (!flags.quiet)
      std::cerr << "fprm plan: roadmap " << roadmap->file << ": loaded " << roadmap->loaded_nodes
                << " nodes, saved " << planner.roadmap().node_count() << " nodes and "
                << planner.roadmap().edge_count() << " edges\n";
  }
  if (cancellation.cancelled()) {
    std::cerr << "fprm: cancelled by a signal; no path written"
              << (roadmap ? ", roadmap saved to " + roadmap->file : std::string()) << "\n";
    return cancellation.exit_code();
  }
  if (!flags.quiet) print_summary(std::cerr, stats);
  if (flags.json_stats) std::cout << stats.dump(2) << "\n";
  if (status != PlannerStatus::solved) {
    std::cerr << "fprm: no path within the budget (" << to_string(status) << ")\n";
    return exit_code::no_path;
  }
  nlohmann::json path_stats = stats;
  std::vector<Configuration> path = planner.path();
  if (flags.smooth) {
    const auto smoothing_started = std::chrono::steady_clock::now();
    SmoothingOptions smoothing;
    smoothing.seed = settings.options.seed;
    SmoothingResult smoothed = smooth_path(path, scene.plate, planner.local_planner(),
                                           solver.solver().energy(), smoothing);
    path = std::move(smoothed.path);
    path_stats["smoothing"] = smoothing_json(smoothed, smoothing_started);
    if (!flags.quiet) print_smoothing(std::cerr, smoothed);
  }
  if (cancellation.cancelled()) {
    std::cerr << "fprm: cancelled by a signal while smoothing; no path written\n";
    return cancellation.exit_code();
  }
  path_stats["waypoints"] = path.size();
  CertificateOptions certificate;
  certificate.cap = certificate_cap(settings.options.resolution);
  const PathMotionCertificate proof =
      certify_path_motion(scene.plate, setup.validator, path, certificate);
  if (!proof.certified)
    throw std::logic_error("the planned path's motion is not certified at step " +
                           std::to_string(proof.step));
  path_stats["certified_clearance"] = scene.clearance + proof.least_margin;
  path_stats["certified_clearance_step"] = proof.step;
  path_stats["certified_clearance_at"] = proof.where;
  write_path_file(flags.out, PathFile{scene.plate, path, path_stats});
  if (!flags.quiet)
    std::cerr << "fprm plan: wrote " << path.size() << " waypoints to " << flags.out
              << "; certified clearance " << scene.clearance + proof.least_margin
              << " m over the whole motion\n";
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
