// fprm render: a ray-traced picture of a scene's obstacles and the plate at the start, the goal
// and evenly spaced configurations of a path in between (the paper's Figures 3 and 4).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>

#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/output_file.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/png_file.hpp"
#include "fprm/io/render_camera.hpp"
#include "fprm/io/render_frames.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/io/scene_renderer.hpp"
#include "fprm/mechanics/equilibrium.hpp"

namespace fprm::cli {

namespace {

namespace fs = std::filesystem;

struct RenderFlags {
  std::string scene;
  std::string path;
  std::string out;
  std::string size = "1280x960";
  std::string each_frame;
  int frames = 3;
};

// Larger pictures are a typo, not a figure: 8192 x 8192 is already 200 MB of pixels.
constexpr int max_image_side = 8192;

struct ImageSize {
  int width = 0;
  int height = 0;
};

ImageSize size_flag(const std::string& text) {
  static const std::regex pattern("([0-9]{1,5})x([0-9]{1,5})");
  std::smatch match;
  if (!std::regex_match(text, match, pattern))
    throw InputError("", "--size", text, "must be WIDTHxHEIGHT in pixels, e.g. 1280x960");
  const ImageSize size{std::stoi(match[1]), std::stoi(match[2])};
  if (size.width < 1 || size.height < 1 || size.width > max_image_side ||
      size.height > max_image_side)
    throw InputError("", "--size", text,
                     "each side must be 1 to " + std::to_string(max_image_side) + " pixels");
  return size;
}

struct Snapshot {
  Pose pose;
  ControlPoints shape;
};

Snapshot solved(const EquilibriumSolver& solver, const ConfigurationSpec& spec,
                const std::string& name) {
  const Equilibrium equilibrium = spec.control_points
                                      ? solver.solve(spec.grasp, *spec.control_points)
                                      : solver.solve(spec.grasp);
  if (!equilibrium.converged)
    throw std::runtime_error("the equilibrium solver did not converge at the " + name);
  return {spec.pose, equilibrium.control_points};
}

int run_render(const RenderFlags& flags) {
  const ImageSize size = size_flag(flags.size);
  if (flags.frames < 0 || flags.frames > 1000)
    throw InputError("", "--frames", std::to_string(flags.frames), "must be 0 to 1000");
  const Scene scene = read_scene(flags.scene);
  const std::optional<PathFile> path =
      flags.path.empty() ? std::nullopt : std::optional<PathFile>(read_path_file(flags.path));
  std::vector<std::string> inputs = {flags.scene, flags.path};
  for (const ObstaclePart& part : scene.obstacles) inputs.push_back(part.path);
  require_safe_output(flags.out, "--out", inputs);
  if (!flags.each_frame.empty()) {
    std::error_code error;
    fs::create_directories(flags.each_frame, error);
    if (error || !fs::is_directory(flags.each_frame))
      throw InputError("", "--each-frame", flags.each_frame,
                       "cannot create the directory: " + error.message());
  }

  double width = scene.plate.width;
  std::vector<Snapshot> snapshots;
  if (path) {
    width = path->plate.width;
    for (std::size_t index : frame_indices(path->waypoints.size(), flags.frames))
      snapshots.push_back({path->waypoints[index].pose, path->waypoints[index].shape});
  } else {
    const EquilibriumSolver solver(scene.plate);
    snapshots = {solved(solver, scene.start, "start"), solved(solver, scene.goal, "goal")};
  }

  std::vector<ColouredMesh> plates;
  Eigen::Index vertex_count = 0;
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    const double s = snapshots.size() == 1 ? 0.0 : double(i) / double(snapshots.size() - 1);
    plates.push_back(
        {transformed(triangulate_plate(BezierCurve(snapshots[i].shape), width), snapshots[i].pose),
         path_colour(s)});
    vertex_count += plates.back().mesh.vertices.rows();
  }
  // The camera frames every vertex of every drawn plate: the plate's motion, not the assembly.
  Eigen::Matrix3Xd motion(3, vertex_count);
  Eigen::Index column = 0;
  for (const ColouredMesh& plate : plates) {
    motion.middleCols(column, plate.mesh.vertices.rows()) = plate.mesh.vertices.transpose();
    column += plate.mesh.vertices.rows();
  }
  const Camera camera = frame_camera(motion, double(size.width) / size.height);
  const SceneRenderer renderer(ObstacleAssembly::load(scene.obstacles).mesh());

  if (!flags.each_frame.empty()) {
    for (std::size_t i = 0; i < plates.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03zu.png", i);
      write_png((fs::path(flags.each_frame) / name).string(),
                renderer.render({plates[i]}, camera, size.width, size.height));
    }
  }
  write_png(flags.out, renderer.render(plates, camera, size.width, size.height));
  std::cout << "wrote " << flags.out << " (" << size.width << "x" << size.height << ", "
            << plates.size() << " plates)";
  if (!flags.each_frame.empty())
    std::cout << " and " << plates.size() << " frames in " << flags.each_frame;
  std::cout << "\n";
  return exit_code::ok;
}

}  // namespace

void add_render_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* command = app.add_subcommand(
      "render",
      "Ray-traced PNG of the obstacles and the plate at the start, the goal and intermediate "
      "configurations of a path (exit 0, 2 bad input)");
  command->add_option("scene", flags->scene, "Scene file (fprm-scene JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--path", flags->path,
                      "Path file (fprm-path JSON); without it the scene's start and goal");
  command->add_option("--out", flags->out, "PNG to write")->required();
  command
      ->add_option("--frames", flags->frames,
                   "Intermediate configurations drawn between start and goal")
      ->capture_default_str();
  command->add_option("--size", flags->size, "Image size WIDTHxHEIGHT in pixels")
      ->capture_default_str();
  command->add_option("--each-frame", flags->each_frame,
                      "Also write one PNG per drawn configuration here (frame_000.png, ...)");
  command->callback([flags, &action] { action = [flags] { return run_render(*flags); }; });
}

}  // namespace fprm::cli
