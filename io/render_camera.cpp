#include "io/render_camera.hpp"

#include <algorithm>
#include <cmath>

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

Camera frame_camera(const Eigen::AlignedBox3d& box, double aspect, const FramingOptions& options) {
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

  // A corner at offset p from the centre, seen from distance D, sits at depth D - p.towards_eye
  // and must satisfy |p.right| <= (D - depth offset) tan(half angle) / margin; the least D
  // meeting this for all eight corners and both axes frames the box.
  const double tan_y = std::tan(options.vertical_field_of_view / 2) / options.margin;
  const double tan_x = tan_y * aspect;
  const Eigen::Vector3d centre = box.center();
  double distance = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p =
        box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)) - centre;
    const double along = p.dot(towards_eye);
    distance = std::max({distance, along + std::abs(p.dot(camera.right)) / tan_x,
                         along + std::abs(p.dot(camera.up)) / tan_y});
  }
  // A box of one point still needs a camera in front of it.
  distance = std::max(distance, 1e-3);
  camera.eye = centre + distance * towards_eye;
  return camera;
}

}  // namespace fprm
