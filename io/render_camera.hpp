#pragma once
/// The pinhole camera of `fprm render` and the rule that frames the plate's motion.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fprm {

/// A pinhole camera. Plain value. `forward`, `right` and `up` form a right-handed orthonormal
/// basis (right = forward x up), as frame_camera builds them.
struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();       ///< m, world frame
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  ///< unit viewing direction
  Eigen::Vector3d right = -Eigen::Vector3d::UnitY();   ///< unit, image +x
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();       ///< unit, image +y (top)
  double vertical_field_of_view = 0.0;                 ///< full angle, rad, in (0, pi)
  double aspect = 1.0;                                 ///< image width / height, > 0

  /// Unit direction of the ray through image point (px, py) in pixels of a width x height image
  /// (pixel (0, 0) is top left, its centre at (0.5, 0.5)).
  Eigen::Vector3d ray_direction(double px, double py, int width, int height) const;

  /// Image coordinates (pixels, as for ray_direction) of world point `p`; p must lie in front of
  /// the camera.
  Eigen::Vector2d project(const Eigen::Vector3d& p, int width, int height) const;
};

/// How frame_camera places the camera. Defaults give the 3/4 view of docs/render.md.
struct FramingOptions {
  /// From the framed points towards the eye (normalized inside): +x, -y, +z, i.e. from the
  /// front right and above with world z up, a 3/4 view like the paper's Figures 3 and 4.
  Eigen::Vector3d view_from = Eigen::Vector3d(1.0, -1.6, 1.1);
  /// 30 degrees: a moderate telephoto that keeps perspective distortion of long plates small.
  double vertical_field_of_view = 0.5235987755982988;
  /// The framed points fill at most 1 / margin of the image in either direction: a border of
  /// about 8 % on each side of the tighter axis.
  double margin = 1.2;
};

/// The camera looking at `points` (3 x N, world frame, m) from direction options.view_from,
/// with world z as the image's up (or world y when the view is vertical), its field of view
/// fixed, aimed so the points' projections are centred in the image (to 1 % of its size), and
/// its distance the least at which every point projects inside the image shrunk by
/// options.margin. Preconditions: N >= 1, aspect > 0.
Camera frame_camera(const Eigen::Matrix3Xd& points, double aspect,
                    const FramingOptions& options = {});

/// frame_camera of the eight corners of `box` (not empty).
Camera frame_camera(const Eigen::AlignedBox3d& box, double aspect,
                    const FramingOptions& options = {});

}  // namespace fprm
