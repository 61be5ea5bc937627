#pragma once
/// Ray-traced pictures of an obstacle assembly and plates in it (`fprm render`, like the paper's
/// Figures 3 and 4): opaque plates, lightly transparent obstacles, Lambert + ambient shading under
/// a headlight, dark plate outlines. Embree lives behind this wall.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "fprm/geometry/triangle_mesh.hpp"
#include "fprm/io/png_file.hpp"
#include "fprm/io/render_camera.hpp"

namespace fprm {

/// A mesh drawn opaque in one colour (RGB in [0, 1], shaded and written to the PNG without gamma
/// conversion), world frame.
struct ColouredMesh {
  TriangleMesh mesh;
  Eigen::Vector3d colour = Eigen::Vector3d(0.5, 0.5, 0.5);
};

/// Looks of a rendering; every default is the documented one (docs/render.md).
struct ShadingOptions {
  /// Vertical background gradient, top to bottom: neutral light greys.
  Eigen::Vector3d background_top = Eigen::Vector3d(0.96, 0.96, 0.97);
  Eigen::Vector3d background_bottom = Eigen::Vector3d(0.80, 0.81, 0.83);
  Eigen::Vector3d obstacle_colour = Eigen::Vector3d(0.62, 0.64, 0.68);
  /// Opacity of one obstacle surface crossed by a ray; a plate behind the two walls of one pipe
  /// keeps (1 - 0.35)^2 = 42 % of its light, enough to read its colour.
  double obstacle_alpha = 0.35;
  /// Surfaces seen edge-on are made more opaque, by up to this much, so obstacle outlines read.
  double obstacle_rim = 0.4;
  double ambient = 0.35;   ///< light on a surface seen edge-on
  double diffuse = 0.65;   ///< extra light, times |n . view|, from the headlight
  double specular = 0.15;  ///< white highlight on plates, times |n . view|^shininess
  double shininess = 30.0;
  /// Plate outlines: a pixel whose centre ray meets a different plate (or none) than one of its
  /// four neighbours is blended this much towards outline_colour, so overlapping plates of
  /// neighbouring colours stay apart.
  double outline = 0.7;
  Eigen::Vector3d outline_colour = Eigen::Vector3d(0.08, 0.08, 0.10);
  /// Regular sub-pixel grid per axis (2: four rays per pixel); deterministic anti-aliasing.
  int samples_per_axis = 2;
  /// Obstacle surfaces composited along one ray before the rest is taken as seen through.
  int max_layers = 32;
};

/// Renders pictures of one obstacle assembly with varying plates. The obstacles' ray-tracing
/// structure is built once in the constructor. render() is const and thread-safe; it runs rows in
/// parallel (TBB) and its output does not depend on the thread count.
class SceneRenderer {
 public:
  /// `obstacles` in the world frame (may be empty). Throws std::runtime_error if Embree fails.
  explicit SceneRenderer(const TriangleMesh& obstacles, const ShadingOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;

  /// A width x height picture of the obstacles and `plates` through `camera` (camera.aspect is
  /// used as given; pass width / height for square pixels). Plates are two-sided.
  /// Throws std::invalid_argument unless width, height >= 1.
  RgbImage render(const std::vector<ColouredMesh>& plates, const Camera& camera, int width,
                  int height) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fprm
