#include "fprm/api/plan_scene.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "fprm/api/scene_setup.hpp"
#include "fprm/api/thread_limit.hpp"
#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/roadmap_file.hpp"
#include "fprm/planning/elastica_shape_solver.hpp"
#include "fprm/planning/motion_certificate.hpp"
#include "fprm/planning/plate_shape_solver.hpp"

namespace fprm {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point started) {
  return std::chrono::duration<double>(Clock::now() - started).count();
}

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
          {"tree_rounds", stats.tree_rounds},
          {"tree_work", stats.tree_work},
          {"phase_seconds",
           {{"sampling", stats.sampling_seconds},
            {"connection", stats.connection_seconds},
            {"enhancement", stats.enhancement_seconds},
            {"path", stats.path_seconds}}}};
}

nlohmann::json quality_json(const PathQuality& quality) {
  return {{"length", quality.length}, {"max_energy", quality.max_energy}, {"cost", quality.cost}};
}

nlohmann::json smoothing_json(const SmoothingResult& result, double seconds) {
  return {{"before", quality_json(result.before)},
          {"after", quality_json(result.after)},
          {"attempts", result.attempts},
          {"shortcuts", result.shortcuts},
          {"seconds", seconds}};
}

/// A roadmap file: what its roadmap must have been built for, and how much was loaded.
struct SavedRoadmap {
  std::string file;
  RoadmapContext context;
  std::size_t loaded_nodes = 0, loaded_edges = 0;

  /// Restores the planner from `file` if it exists (refusing one built for another context).
  /// For an elastica plate `elastica` is the planner's solver: it learns the loaded nodes'
  /// start wrenches, and the saved file gets every node's.
  SavedRoadmap(std::string roadmap_file, const Scene& scene, FlexiblePrm& planner,
               const SolveOptions& solve_options, const PlateMeshOptions& mesh,
               const ElasticaShapeSolver* elastica)
      : file(std::move(roadmap_file)),
        context(roadmap_context(scene, planner.options(), solve_options, mesh)),
        elastica_(elastica) {
    if (!std::filesystem::exists(file)) return;
    RoadmapFile saved = read_roadmap_file(file, context);
    loaded_nodes = saved.roadmap.node_count();
    loaded_edges = saved.roadmap.edge_count();
    if (elastica_)
      for (std::size_t i = 0; i < saved.starts.size(); ++i)
        if (std::isfinite(saved.starts[i].curvature))
          elastica_->remember(saved.roadmap.node(i).configuration.shape, saved.starts[i]);
    planner.restore(std::move(saved.roadmap), saved.streams);
  }

  void save(const FlexiblePrm& planner) const {
    std::vector<StartWrench> starts;
    if (elastica_) {
      std::vector<Configuration> nodes;
      for (std::size_t i = 0; i < planner.roadmap().node_count(); ++i)
        nodes.push_back(planner.roadmap().node(i).configuration);
      starts = planned_starts(*elastica_, nodes);
    }
    write_roadmap_file(file, context, planner.roadmap(), planner.stream_positions(), starts);
  }

 private:
  const ElasticaShapeSolver* elastica_;
};

bool cancelled(const PlanRequest& request) { return request.cancel && request.cancel->load(); }

}  // namespace

PlannerSettings plan_settings(const Scene& scene, const PlanRequest& request) {
  PlannerSettings settings =
      parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace);
  if (request.seed) settings.options.seed = *request.seed;
  if (request.max_time) settings.max_time = checked_max_time("max_time", *request.max_time);
  if (request.rigid) settings.options.rigid = true;
  checked_threads(request.threads);
  return settings;
}

PlanResult plan_scene(const Scene& scene, const PlanRequest& request) {
  const auto started = Clock::now();
  const PlannerSettings settings = plan_settings(scene, request);
  PlanResult result;
  result.plate = scene.plate;
  const ThreadLimit parallelism(request.threads);
  result.threads = parallelism.threads();

  const SceneSetup setup(scene);
  const SolveOptions solve_options;  // the solver's documented defaults
  const std::unique_ptr<const ShapeSolver> solver =
      plate_shape_solver(scene.plate, solve_options, setup.validator.rules().mesh);
  FlexiblePrm planner(scene.plate, *solver, setup.validator, settings.options);
  std::optional<SavedRoadmap> roadmap;
  // The elastica's solver knows each shape's start wrench, which its files store.
  const auto* elastica = dynamic_cast<const ElasticaShapeSolver*>(solver.get());
  if (!request.roadmap.empty())
    roadmap.emplace(request.roadmap, scene, planner, solve_options, setup.validator.rules().mesh,
                    elastica);
  try {
    planner.set_query(setup.start, setup.goal);
  } catch (const InputError& error) {
    throw error.with_source(scene.path);  // the start or goal the scene file gives
  }
  TerminationCondition budget = TerminationCondition::after_seconds(settings.max_time);
  if (settings.max_nodes > 0) budget.with_max_nodes(settings.max_nodes);
  if (request.cancel) budget.with_cancel_flag(*request.cancel);
  result.status = planner.solve(budget, request.progress);
  result.stats =
      stats_json(planner.stats(), result.status, seconds_since(started), settings, result.threads);
  result.roadmap_nodes = planner.roadmap().node_count();
  result.roadmap_edges = planner.roadmap().edge_count();
  if (roadmap) {
    // Solved or not, the grown roadmap is worth keeping for the next run.
    roadmap->save(planner);
    result.roadmap_loaded_nodes = roadmap->loaded_nodes;
    result.stats["roadmap"] = {{"file", roadmap->file},
                               {"loaded_nodes", roadmap->loaded_nodes},
                               {"loaded_edges", roadmap->loaded_edges}};
  }
  if (cancelled(request)) {
    result.cancelled = PlanResult::Cancelled::planning;
    return result;
  }
  if (result.status != PlannerStatus::solved) return result;

  std::vector<Configuration> path = planner.path();
  nlohmann::json path_stats = result.stats;
  if (request.smooth) {
    const auto smoothing_started = Clock::now();
    SmoothingOptions smoothing;
    smoothing.seed = settings.options.seed;
    SmoothingResult smoothed =
        smooth_path(path, scene.plate, planner.local_planner(), *solver, smoothing);
    path = smoothed.path;
    path_stats["smoothing"] = smoothing_json(smoothed, seconds_since(smoothing_started));
    result.smoothing = std::move(smoothed);
  }
  if (cancelled(request)) {
    result.cancelled = PlanResult::Cancelled::smoothing;
    return result;
  }
  path_stats["waypoints"] = path.size();
  CertificateOptions certificate;
  certificate.cap = certificate_cap(settings.options.resolution);
  const PathMotionCertificate proof =
      certify_path_motion(scene.plate, setup.validator, path, certificate);
  if (!proof.certified)
    throw std::logic_error("the planned path's motion is not certified at step " +
                           std::to_string(proof.step));
  result.certified_clearance = scene.clearance + proof.least_margin;
  path_stats["certified_clearance"] = result.certified_clearance;
  path_stats["certified_clearance_step"] = proof.step;
  path_stats["certified_clearance_at"] = proof.where;
  result.path_stats = std::move(path_stats);
  if (elastica) result.starts = planned_starts(*elastica, path);
  result.path = std::move(path);
  return result;
}

}  // namespace fprm
