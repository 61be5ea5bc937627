#include "fprm/api/sweep_path.hpp"

#include <chrono>
#include <cmath>

#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/geometry/input_text.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/mechanics/plate_shape.hpp"
#include "fprm/planning/configuration_motion.hpp"

namespace fprm {

namespace {

// The sheets are meshed to a tenth of the resolution: the chordal error then adds 10% of the
// resolution to a margin that already holds half of it (plate_sweep_margin), while a curved
// plate needs about sqrt(10) times fewer segments than at the 0.1 mm of collision meshes.
constexpr double kSheetTolerancePerResolution = 0.1;

// The wrap's faces are about alpha across, so its size and time grow like 1/alpha^2: 0.3 of the
// margin is nine times the default's triangles (0.9 margin, docs/sweep.md), and the lower
// alphas a user may mistype (1e-7 m) would take gigabytes.
constexpr double kMinAlphaPerMargin = 0.3;

// The most any plate point travels along one step of the path's motion (motion_speed_bound),
// which the containment margin is derived from; rejects a path whose steps move the plate more
// than the resolution (largest_displacement).
double longest_step_travel(const PathFile& path, double resolution, const std::string& file) {
  double longest = 0.0;
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const Configuration& a = path.waypoints[i];
    const Configuration& b = path.waypoints[i + 1];
    const double step = largest_displacement(path.plate, a, b);
    if (!(step <= resolution * (1 + 1e-9)))
      throw InputError(file, "waypoints[" + std::to_string(i + 1) + "]", std::to_string(step),
                       "moves the plate more than the scene's resolution " +
                           std::to_string(resolution) + " m from the waypoint before it");
    longest = std::max(longest, motion_speed_bound(path.plate, a, b));
  }
  return longest;
}

// Indices of `count` waypoints evenly spaced in path length (the sum of displacement bounds),
// the nearest waypoint to each target; start and goal included; by index on a motionless path.
std::vector<std::size_t> evenly_spaced(const PathFile& path, int count) {
  const std::size_t n = path.waypoints.size();
  std::vector<double> along(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    along[i] =
        along[i - 1] + displacement_bound(path.plate, path.waypoints[i - 1], path.waypoints[i]);
  if (along.back() <= 0.0)
    for (std::size_t i = 0; i < n; ++i) along[i] = static_cast<double>(i);
  std::vector<std::size_t> picked;
  std::size_t i = 0;
  for (int k = 0; k < count; ++k) {
    const double target = along.back() * k / (count - 1);
    while (i + 1 < n && std::abs(along[i + 1] - target) <= std::abs(along[i] - target)) ++i;
    picked.push_back(i);
  }
  return picked;
}

// The midsurface at each waypoint in the world, one segment across the width (plate_sheets for
// the Bézier model; the elastica's polylines are meshed exactly).
std::vector<TriangleMesh> path_sheets(const PathFile& path, double tolerance) {
  if (!shapes_are_polylines(path.plate)) {
    std::vector<PlateState> states;
    states.reserve(path.waypoints.size());
    for (const Configuration& c : path.waypoints) states.push_back({c.shape, c.pose});
    return plate_sheets(states, path.plate.width, tolerance);
  }
  PlateMeshOptions options;
  options.width_segments = 1;
  std::vector<TriangleMesh> sheets;
  sheets.reserve(path.waypoints.size());
  for (const Configuration& c : path.waypoints)
    sheets.push_back(transformed(shape_mesh(path.plate, c.shape, options), c.pose));
  return sheets;
}

}  // namespace

void check_sweep_request(const SweepRequest& request) {
  require_range("offset", request.offset, 0.0, limits::kMaxCoordinate, "must be from 0 to 1e6 m");
  require_range("alpha", request.alpha, 0.0, limits::kMaxCoordinate, "must be from 0 to 1e6 m");
}

SweepPlan plan_sweep(const Scene& scene, const PathFile& path, const SweepRequest& request,
                     const std::string& path_source) {
  check_sweep_request(request);
  SweepPlan plan;
  plan.resolution = parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace)
                        .options.resolution;
  const double step_travel = longest_step_travel(path, plan.resolution, path_source);
  plan.tolerance = kSheetTolerancePerResolution * plan.resolution;
  plan.options.margin =
      plate_sweep_margin(request.offset, path.plate.thickness, step_travel, plan.tolerance);
  plan.options.alpha = request.alpha;
  const double least_alpha = kMinAlphaPerMargin * plan.options.margin;
  if (request.alpha > 0.0 && request.alpha < least_alpha)
    throw InputError("", "alpha", number_text(request.alpha),
                     "must be 0 (automatic) or at least " + number_text(least_alpha) +
                         " m, 0.3 of the margin " + number_text(plan.options.margin) + " m");
  return plan;
}

PathSweep sweep_path(const PathFile& path, const SweepPlan& plan) {
  PathSweep result;
  result.resolution = plan.resolution;
  result.required_margin = plan.options.margin;
  const auto started = std::chrono::steady_clock::now();
  result.swept = swept_volume(path_sheets(path, plan.tolerance), plan.options);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result.volume = enclosed_volume(result.swept.mesh);
  return result;
}

PathSweep sweep_path(const Scene& scene, const PathFile& path, const SweepRequest& request,
                     const std::string& path_source) {
  return sweep_path(path, plan_sweep(scene, path, request, path_source));
}

std::vector<TriangleMesh> plate_frames(const PathFile& path, int count) {
  PlateMeshOptions options;
  options.solid = true;
  options.thickness = path.plate.thickness;
  std::vector<TriangleMesh> frames;
  for (std::size_t index : evenly_spaced(path, count)) {
    const Configuration& c = path.waypoints[index];
    frames.push_back(transformed(shape_mesh(path.plate, c.shape, options), c.pose));
  }
  return frames;
}

}  // namespace fprm
