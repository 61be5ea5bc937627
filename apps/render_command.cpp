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
#include "apps/flag_values.hpp"
#include "fprm/api/render_scene.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/output_file.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/png_file.hpp"
#include "fprm/io/scene_file.hpp"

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
  if (size.width < 1 || size.height < 1 || size.width > kMaxImageSide ||
      size.height > kMaxImageSide)
    throw InputError("", "--size", text,
                     "each side must be 1 to " + std::to_string(kMaxImageSide) + " pixels");
  return size;
}

int run_render(const RenderFlags& flags) {
  const ImageSize size = size_flag(flags.size);
  RenderRequest request;
  request.width = size.width;
  request.height = size.height;
  request.frames = flags.frames;
  request.each_frame = !flags.each_frame.empty();
  as_flags([&] { check_render_request(request); });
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

  const Rendering rendering = render_scene(scene, path ? &*path : nullptr, request);
  for (std::size_t i = 0; i < rendering.frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03zu.png", i);
    write_png((fs::path(flags.each_frame) / name).string(), rendering.frames[i]);
  }
  write_png(flags.out, rendering.picture);
  const std::size_t plates = rendering.plates;
  std::cout << "wrote " << flags.out << " (" << size.width << "x" << size.height << ", " << plates
            << " plates)";
  if (!flags.each_frame.empty())
    std::cout << " and " << plates << " frames in " << flags.each_frame;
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
