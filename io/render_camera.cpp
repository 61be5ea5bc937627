#include "fprm/io/render_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fprm {

Eigen::Vector3d Camera::ray_direction(double px, double py, int width, int height) const {
  const double half_height = std::tan(vertical_field_of_view / 2);
  const double sx = (2 * px / width - 1) * half_height * aspect;
  const double sy = (1 - 2 * py / height) * half_height;
  return (forward + sx * right + sy * up).normalized();
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d& p, int width, int height) const {
  const Eigen::Vector3d d = p - eye;
  const double depth = d.dot(forward);
  const double half_height = std::tan(vertical_field_of_view / 2);
  const double sx = d.dot(right) / depth / (half_height * aspect);
  const double sy = d.dot(up) / depth / half_height;
  return {(sx + 1) * width / 2, (1 - sy) * height / 2};
}

namespace {

// Least distance from `target` along the view at which every point is inside the margin: a
// point at offset p from the target, seen from distance D, sits at depth D - p.towards_eye and
// must satisfy |p.right| <= (D - p.towards_eye) tan_x (likewise up), which is linear in D.
double framing_distance(const Camera& camera, const Eigen::Matrix3Xd& points,
                        const Eigen::Vector3d& target, double tan_x, double tan_y) {
  double distance = 0.0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i) - target;
    const double along = -p.dot(camera.forward);
    distance = std::max({distance, along + std::abs(p.dot(camera.right)) / tan_x,
                         along + std::abs(p.dot(camera.up)) / tan_y});
  }
  // Points that are all one point still need a camera in front of them.
  return std::max(distance, 1e-3);
}

}  // namespace

Camera frame_camera(const Eigen::Matrix3Xd& points, double aspect, const FramingOptions& options) {
  Camera camera;
  camera.vertical_field_of_view = options.vertical_field_of_view;
  camera.aspect = aspect;
  const Eigen::Vector3d towards_eye = options.view_from.normalized();
  camera.forward = -towards_eye;
  // World z is up unless the camera looks (nearly) straight along it.
  const Eigen::Vector3d world_up =
      std::abs(towards_eye.z()) > 0.99 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  camera.right = camera.forward.cross(world_up).normalized();
  camera.up = camera.right.cross(camera.forward);

  const double tan_y = std::tan(options.vertical_field_of_view / 2) / options.margin;
  const double tan_x = tan_y * aspect;
  // Aim at the box centre, then move the aim sideways by the offset of the projections' midpoint
  // (perspective makes the nearer side look larger); a few rounds centre it to well under 1 %.
  Eigen::Vector3d target = 0.5 * (points.rowwise().minCoeff() + points.rowwise().maxCoeff());
  double distance = framing_distance(camera, points, target, tan_x, tan_y);
  for (int round = 0; round < 8; ++round) {
    camera.eye = target + distance * towards_eye;
    Eigen::Array2d low = Eigen::Array2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Array2d high = -low;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const Eigen::Vector3d d = points.col(i) - camera.eye;
      const double depth = d.dot(camera.forward);
      const Eigen::Array2d s(d.dot(camera.right) / depth, d.dot(camera.up) / depth);
      low = low.min(s);
      high = high.max(s);
    }
    const Eigen::Array2d middle = 0.5 * (low + high);
    target += distance * (middle.x() * camera.right + middle.y() * camera.up);
    distance = framing_distance(camera, points, target, tan_x, tan_y);
  }
  camera.eye = target + distance * towards_eye;
  return camera;
}

Camera frame_camera(const Eigen::AlignedBox3d& box, double aspect, const FramingOptions& options) {
  Eigen::Matrix3Xd corners(3, 8);
  for (int c = 0; c < 8; ++c)
    corners.col(c) = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
  return frame_camera(corners, aspect, options);
}

}  // namespace fprm
