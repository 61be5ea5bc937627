#pragma once
/// An f-PRM path (paper section 3) from a scene's start to its goal, smoothed and certified as
/// `fprm plan` writes it (docs/commands.md "plan", docs/planner.md); optionally on a roadmap file
/// saved by an earlier run, written back grown.

#include <atomic>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fprm/io/path_file.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/flexible_prm.hpp"
#include "fprm/planning/path_smoother.hpp"

namespace fprm {

/// How to plan; every default is the scene's or the command's.
struct PlanRequest {
  std::optional<std::uint64_t> seed;  ///< default: the scene's planner.seed
  std::optional<double> max_time;     ///< wall-time budget, s (0, 1e7]; default planner.max_time
  bool rigid = false;                 ///< keep the start's grasp and shape all the way
  bool smooth = true;                 ///< shortcut the path under the same constraints
  int threads = 0;                    ///< worker threads, 0 to 1024; 0: all cores
  /// A roadmap file (docs/roadmap-format.md): planned on if it exists, written grown, solved or
  /// not. Empty: plan from scratch and save nothing.
  std::string roadmap;
  /// Planning stops at the next budget check once this is true (may be set from another thread
  /// or a signal handler); it must outlive the call.
  const std::atomic<bool>* cancel = nullptr;
  /// Called from the planning thread after every basic step with the statistics so far.
  FlexiblePrm::ProgressCallback progress;
};

/// What plan_scene did. Plain value.
struct PlanResult {
  PlannerStatus status = PlannerStatus::no_query;
  /// The request's cancel flag stopped the run: while planning (no smoothing, no path) or
  /// while smoothing (no path).
  enum class Cancelled { no, planning, smoothing } cancelled = Cancelled::no;
  /// Start to goal, every step within the resolution and its motion certified; empty unless
  /// solved and not cancelled.
  std::vector<Configuration> path;
  /// The planner's statistics (`fprm plan --json-stats`): status, seed, seconds, nodes, edges,
  /// equilibria, ..., roadmap.
  nlohmann::json stats;
  /// With a path: `stats` plus smoothing, waypoints and certified_clearance, as the path file's
  /// `stats` (docs/path-format.md).
  nlohmann::json path_stats;
  std::optional<SmoothingResult> smoothing;  ///< when smoothed
  double certified_clearance = 0.0;          ///< m over the whole motion, when a path was found
  std::size_t roadmap_loaded_nodes = 0, roadmap_nodes = 0, roadmap_edges = 0;
  int threads = 0;  ///< threads the planner ran on
  Plate plate;      ///< the scene's, for path_file()
  /// Elastica plates: each waypoint's start curvature and force as the planner solved it (a
  /// NaN curvature where it is not known), for path_file(); empty for the Bézier model.
  std::vector<StartWrench> starts;
  bool solved() const { return !path.empty(); }
  /// The path file for this result (plate, waypoints, stats).
  PathFile path_file() const { return PathFile{plate, path, path_stats, starts}; }
};

/// The scene's planner settings with the request's seed, budget and rigid flag applied. Throws
/// InputError naming the scene's key or the request's field (max_time, threads).
PlannerSettings plan_settings(const Scene& scene, const PlanRequest& request);

/// Plans `scene` with `request`. Throws InputError for bad input (the scene's start or goal not
/// admissible, a roadmap built for another scene); std::logic_error if the smoothed path's
/// motion cannot be certified (a planner bug). Runs on request.threads threads; the calling
/// thread blocks until planning, smoothing and certification are done or cancelled.
PlanResult plan_scene(const Scene& scene, const PlanRequest& request);

}  // namespace fprm
