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

double displacement_bound(const Plate& plate, const Configuration& a, const Configuration& b) {
  const Eigen::Matrix3d ra = rotation_matrix(a.pose.rotation);
  const Eigen::Matrix3d rb = rotation_matrix(b.pose.rotation);
  const Eigen::Vector3d edge = Eigen::Vector3d::UnitY() * (0.5 * plate.width);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.shape.cols(); ++i) {
    const Eigen::Vector3d pa(a.shape(0, i), 0.0, a.shape(1, i));
    const Eigen::Vector3d pb(b.shape(0, i), 0.0, b.shape(1, i));
    for (const double side : {-1.0, 1.0}) {
      const Eigen::Vector3d wa = ra * (pa + side * edge) + a.pose.translation;
      const Eigen::Vector3d wb = rb * (pb + side * edge) + b.pose.translation;
      worst = std::max(worst, (wb - wa).norm());
    }
  }
  return worst;
}

double max_control_point_distance(const ControlPoints& a, const ControlPoints& b) {
  return (a - b).colwise().norm().maxCoeff();
}

}  // namespace fprm
