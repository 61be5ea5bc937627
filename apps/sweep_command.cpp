// fprm sweep: the swept volume of a planned path as one closed mesh for CAD review, and
// optionally the plate at evenly spaced configurations along it (docs/sweep.md).

#include <algorithm>
#include <cctype>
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
#include "fprm/api/sweep_path.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/mesh_file.hpp"
#include "fprm/io/output_file.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/scene_file.hpp"

namespace fprm::cli {

namespace {

// One frame per output file: more than a thousand is a typo, not an animation (render's bound).
constexpr int kMaxFrames = 1000;

struct SweepFlags {
  std::string scene, path, out, frames_dir;
  double offset = 0.0;
  double alpha = 0.0;
  int frame_count = 10;
  bool json = false;
};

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
  const std::vector<TriangleMesh> frames = plate_frames(path, flags.frame_count);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    std::ostringstream name;
    name << "frame_" << std::setw(3) << std::setfill('0') << k << ".ply";
    write_mesh((std::filesystem::path(flags.frames_dir) / name.str()).string(), frames[k]);
  }
}

int run_sweep(const SweepFlags& flags) {
  // The wrap cannot be interrupted, and nothing is worth keeping: a signal ends the run at once.
  const Cancellation cancellation(Cancellation::Mode::immediate);
  const SweepRequest request{flags.offset, flags.alpha};
  // Flag values are refused before the files are read; plan_sweep checks them again.
  as_flags([&] { check_sweep_request(request); });
  if (!flags.frames_dir.empty()) require_count("--frame-count", flags.frame_count, 2, kMaxFrames);
  const Scene scene = read_scene(flags.scene);
  const PathFile path = read_path_file(flags.path);
  std::vector<std::string> inputs = {flags.scene, flags.path};
  for (const ObstaclePart& part : scene.obstacles) inputs.push_back(part.path);
  require_safe_output(flags.out, "--out", inputs);
  require_mesh_extension(flags.out);
  const SweepPlan plan = as_flags([&] { return plan_sweep(scene, path, request, flags.path); });
  if (!flags.frames_dir.empty()) create_frames_directory(flags.frames_dir);
  const PathSweep sweep = sweep_path(path, plan);
  const SweptVolume& swept = sweep.swept;
  if (!flags.frames_dir.empty()) write_frames(path, flags);
  write_mesh(flags.out, swept.mesh);

  if (flags.json) {
    std::cout << nlohmann::json{{"out", flags.out},
                                {"triangles", swept.mesh.faces.rows()},
                                {"vertices", swept.mesh.vertices.rows()},
                                {"volume", sweep.volume},
                                {"required_margin", sweep.required_margin},
                                {"margin", swept.margin},
                                {"offset", swept.offset},
                                {"alpha", swept.alpha},
                                {"attempts", swept.attempts},
                                {"waypoints", path.waypoints.size()},
                                {"input_triangles", swept.input_triangles},
                                {"resolution", sweep.resolution},
                                {"seconds", sweep.seconds}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << std::setprecision(4) << "wrote " << swept.mesh.faces.rows() << " triangles to "
              << flags.out << ": swept volume of " << path.waypoints.size() << " waypoints, "
              << sweep.volume << " m^3; contains every point within " << swept.margin
              << " m of the sampled plates (needed " << sweep.required_margin << " m: offset "
              << flags.offset << " + thickness/2 + resolution/2 + meshing); " << sweep.seconds
              << " s\n";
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
