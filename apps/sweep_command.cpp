// fprm sweep: the swept volume of a planned path as one closed mesh for CAD review, and
// optionally the plate at evenly spaced configurations along it (issue 5, docs/sweep.md).

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "apps/cancellation.hpp"
#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/geometry/input_text.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/geometry/swept_volume.hpp"
#include "fprm/io/mesh_file.hpp"
#include "fprm/io/output_file.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/configuration.hpp"
#include "fprm/planning/configuration_motion.hpp"

namespace fprm::cli {

namespace {

// The sheets are meshed to a tenth of the resolution: the chordal error then adds 10% of the
// resolution to a margin that already holds half of it (plate_sweep_margin), while a curved
// plate needs about sqrt(10) times fewer segments than at the 0.1 mm of collision meshes.
constexpr double kSheetTolerancePerResolution = 0.1;

// The wrap's faces are about alpha across, so its size and time grow like 1/alpha^2: 0.3 of the
// margin is nine times the default's triangles (0.9 margin, docs/sweep.md), and the lower
// alphas a user may mistype (1e-7 m) would take gigabytes.
constexpr double kMinAlphaPerMargin = 0.3;

// One frame per output file: more than a thousand is a typo, not an animation (render's bound).
constexpr int kMaxFrames = 1000;

struct SweepFlags {
  std::string scene, path, out, frames_dir;
  double offset = 0.0;
  double alpha = 0.0;
  int frame_count = 10;
  bool json = false;
};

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

// Checked before the wrap, so that bad input costs no time and leaves no file (write_mesh
// decides the format by the same rule).
void require_mesh_extension(const std::string& out) {
  std::string extension = std::filesystem::path(out).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".off" && extension != ".ply")
    throw InputError("", "--out", out, "must end in .off or .ply");
}

void create_frames_directory(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw InputError("", "--frames", directory, "cannot be created: " + error.message());
}

void write_frames(const PathFile& path, const SweepFlags& flags) {
  PlateMeshOptions options;
  options.solid = true;
  options.thickness = path.plate.thickness;
  const std::vector<std::size_t> picked = evenly_spaced(path, flags.frame_count);
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const Configuration& c = path.waypoints[picked[k]];
    std::ostringstream name;
    name << "frame_" << std::setw(3) << std::setfill('0') << k << ".ply";
    write_mesh(
        (std::filesystem::path(flags.frames_dir) / name.str()).string(),
        transformed(triangulate_plate(BezierCurve(c.shape), path.plate.width, options), c.pose));
  }
}

int run_sweep(const SweepFlags& flags) {
  // The wrap cannot be interrupted, and nothing is worth keeping: a signal ends the run at once.
  const Cancellation cancellation(Cancellation::Mode::immediate);
  if (!(flags.offset >= 0.0 && flags.offset <= limits::kMaxCoordinate))
    throw InputError("", "--offset", number_text(flags.offset), "must be from 0 to 1e6 m");
  if (!(flags.alpha >= 0.0 && flags.alpha <= limits::kMaxCoordinate))
    throw InputError("", "--alpha", number_text(flags.alpha), "must be from 0 to 1e6 m");
  if (!flags.frames_dir.empty()) require_count("--frame-count", flags.frame_count, 2, kMaxFrames);
  const Scene scene = read_scene(flags.scene);
  const PathFile path = read_path_file(flags.path);
  std::vector<std::string> inputs = {flags.scene, flags.path};
  for (const ObstaclePart& part : scene.obstacles) inputs.push_back(part.path);
  require_safe_output(flags.out, "--out", inputs);
  const double resolution =
      parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace)
          .options.resolution;
  const double step_travel = longest_step_travel(path, resolution, flags.path);
  require_mesh_extension(flags.out);
  const double tolerance = kSheetTolerancePerResolution * resolution;
  SweepOptions options;
  options.margin = plate_sweep_margin(flags.offset, path.plate.thickness, step_travel, tolerance);
  options.alpha = flags.alpha;
  if (options.alpha > 0.0 && options.alpha < kMinAlphaPerMargin * options.margin)
    throw InputError("", "--alpha", number_text(flags.alpha),
                     "must be 0 (automatic) or at least " +
                         number_text(kMinAlphaPerMargin * options.margin) +
                         " m, 0.3 of the margin " + number_text(options.margin) + " m");
  if (!flags.frames_dir.empty()) create_frames_directory(flags.frames_dir);

  const auto started = std::chrono::steady_clock::now();
  std::vector<PlateState> states;
  states.reserve(path.waypoints.size());
  for (const Configuration& c : path.waypoints) states.push_back({c.shape, c.pose});
  const SweptVolume swept =
      swept_volume(plate_sheets(states, path.plate.width, tolerance), options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!flags.frames_dir.empty()) write_frames(path, flags);
  write_mesh(flags.out, swept.mesh);

  const double volume = enclosed_volume(swept.mesh);
  if (flags.json) {
    std::cout << nlohmann::json{{"out", flags.out},
                                {"triangles", swept.mesh.faces.rows()},
                                {"vertices", swept.mesh.vertices.rows()},
                                {"volume", volume},
                                {"required_margin", options.margin},
                                {"margin", swept.margin},
                                {"offset", swept.offset},
                                {"alpha", swept.alpha},
                                {"attempts", swept.attempts},
                                {"waypoints", path.waypoints.size()},
                                {"input_triangles", swept.input_triangles},
                                {"resolution", resolution},
                                {"seconds", seconds}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << std::setprecision(4) << "wrote " << swept.mesh.faces.rows() << " triangles to "
              << flags.out << ": swept volume of " << path.waypoints.size() << " waypoints, "
              << volume << " m^3; contains every point within " << swept.margin
              << " m of the sampled plates (needed " << options.margin << " m: offset "
              << flags.offset << " + thickness/2 + resolution/2 + meshing); " << seconds << " s\n";
    if (!flags.frames_dir.empty())
      std::cout << "wrote " << flags.frame_count << " frames to " << flags.frames_dir << "\n";
  }
  return exit_code::ok;
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<SweepFlags>();
  CLI::App* command = app.add_subcommand(
      "sweep",
      "Write the swept volume of a path: one closed mesh containing the plate along its whole "
      "motion, optionally grown by --offset (exit 0, 2 bad input)");
  command->add_option("scene", flags->scene, "Scene file")->required()->check(CLI::ExistingFile);
  command->add_option("path", flags->path, "Path file (fprm-path JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", flags->out, "Output mesh, .off or .ply")->required();
  command->add_option("--offset", flags->offset,
                      "Extra distance to grow the volume by, m (default 0; e.g. the clearance)");
  command->add_option("--alpha", flags->alpha,
                      "CGAL alpha wrap's alpha, m (default 0: 0.9 of the margin)");
  command->add_option("--frames", flags->frames_dir,
                      "Also write the plate at evenly spaced configurations to this directory");
  command->add_option("--frame-count", flags->frame_count,
                      "How many frames, start and goal included (default 10)");
  command->add_flag("--json", flags->json, "Print one JSON object instead of a summary");
  command->callback([flags, &action] { action = [flags] { return run_sweep(*flags); }; });
}

}  // namespace fprm::cli
