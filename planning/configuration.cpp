#include "fprm/planning/configuration.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace fprm {

namespace {

Eigen::Quaterniond quaternion_of(const Eigen::Vector3d& rotation_vector) {
  return Eigen::Quaterniond(rotation_matrix(rotation_vector));
}

}  // namespace

Pose interpolate(const Pose& a, const Pose& b, double s) {
  Pose out;
  // Each coordinate stays between the ends' even after rounding, so a box (the workspace)
  // containing both ends contains every intermediate translation (the motion certificate relies
  // on it instead of checking them).
  out.translation = (a.translation + s * (b.translation - a.translation))
                        .cwiseMax(a.translation.cwiseMin(b.translation))
                        .cwiseMin(a.translation.cwiseMax(b.translation));
  const Eigen::Quaterniond q = quaternion_of(a.rotation).slerp(s, quaternion_of(b.rotation));
  out.rotation = rotation_vector(q.toRotationMatrix());
  return out;
}

Grasp interpolate(const Grasp& a, const Grasp& b, double s) {
  return Grasp{(1.0 - s) * a.x1 + s * b.x1, (1.0 - s) * a.x3 + s * b.x3,
               (1.0 - s) * a.theta + s * b.theta};
}

Eigen::Matrix3Xd edge_control_points(const Plate& plate, const ControlPoints& shape,
                                     const Pose& pose) {
  const Eigen::Matrix3d rotation = rotation_matrix(pose.rotation);
  const Eigen::Vector3d edge = Eigen::Vector3d::UnitY() * (0.5 * plate.width);
  Eigen::Matrix3Xd points(3, 2 * shape.cols());
  for (Eigen::Index i = 0; i < shape.cols(); ++i) {
    const Eigen::Vector3d p(shape(0, i), 0.0, shape(1, i));
    for (const int side : {0, 1}) {
      const Eigen::Vector3d world =
          rotation * (p + (side == 0 ? -1.0 : 1.0) * edge) + pose.translation;
      points.col(2 * i + side) = world;
    }
  }
  return points;
}

double largest_column_distance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    const Eigen::Vector3d d = b.col(j) - a.col(j);
    worst = std::max(worst, d.norm());
  }
  return worst;
}

double displacement_bound(const Plate& plate, const Configuration& a, const Configuration& b) {
  return largest_column_distance(edge_control_points(plate, a.shape, a.pose),
                                 edge_control_points(plate, b.shape, b.pose));
}

double max_control_point_distance(const ControlPoints& a, const ControlPoints& b) {
  return (a - b).colwise().norm().maxCoeff();
}

}  // namespace fprm
