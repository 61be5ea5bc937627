#pragma once
/// A ray-traced picture of a scene's obstacles and the plate at the start, the goal and evenly
/// spaced configurations of a path in between (`fprm render`, docs/render.md; the paper's
/// Figures 3 and 4).

#include <vector>

#include "fprm/io/path_file.hpp"
#include "fprm/io/png_file.hpp"
#include "fprm/io/scene_file.hpp"

namespace fprm {

/// Largest side of a picture (pixels): larger is a typo, not a figure; 8192 x 8192 is already
/// 200 MB of pixels.
inline constexpr int kMaxImageSide = 8192;

/// What to draw; every default is the command's.
struct RenderRequest {
  int width = 1280, height = 960;  ///< pixels, 1 to kMaxImageSide each
  int frames = 3;                  ///< intermediate configurations of the path, 0 to 1000
  bool each_frame = false;         ///< also one picture per drawn configuration
};

/// The picture, and one per drawn plate when asked. Plain value.
struct Rendering {
  RgbImage picture;
  std::vector<RgbImage> frames;
  std::size_t plates = 0;  ///< plates drawn
};

/// Throws InputError naming the field (width, height, frames) when out of range.
void check_render_request(const RenderRequest& request);

/// Renders `scene` with the plate along `path` (its start, `frames` waypoints evenly spaced in
/// index, its goal), or at the scene's start and goal (solved from their control points) when
/// `path` is null. The camera frames the plates' motion. Throws InputError naming the request's
/// field (size, frames) when out of range, std::runtime_error when the start or goal cannot be
/// solved.
Rendering render_scene(const Scene& scene, const PathFile* path, const RenderRequest& request);

}  // namespace fprm
