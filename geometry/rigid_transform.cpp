#include "fprm/geometry/rigid_transform.hpp"

#include <algorithm>
#include <cmath>

namespace fprm {

namespace {

// Below this angle the closed forms lose digits to cancellation (1 - cos a) and the series,
// truncated after the a^4 term, is exact to rounding: its first dropped term is a^6 / 5040.
constexpr double kSeriesAngle = 1e-4;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return k;
}

}  // namespace

Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& rotation_vector) {
  const double angle2 = rotation_vector.squaredNorm();
  const double angle = std::sqrt(angle2);
  if (angle < kSeriesAngle) {
    // R = I + a K + b K^2 with K = skew(r): a = sin(t)/t, b = (1 - cos t)/t^2 by their series.
    const double a = 1.0 - angle2 / 6.0 + angle2 * angle2 / 120.0;
    const double b = 0.5 - angle2 / 24.0 + angle2 * angle2 / 720.0;
    const Eigen::Matrix3d k = skew(rotation_vector);
    return Eigen::Matrix3d::Identity() + a * k + b * (k * k);
  }
  // The unit axis keeps every product finite for any finite r: skew(r)^2 itself overflows
  // once |r| passes 1e154 (and r / |r| does not; |r| = inf gives NaN, which callers refuse).
  const Eigen::Matrix3d k = skew(rotation_vector / angle);
  return Eigen::Matrix3d::Identity() + std::sin(angle) * k + (1.0 - std::cos(angle)) * (k * k);
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& rotation) {
  // R = cos t I + sin t [a]x + (1 - cos t) a a^T: the skew part gives sin t * a, the trace cos t.
  const Eigen::Vector3d skew_part =
      0.5 * Eigen::Vector3d(rotation(2, 1) - rotation(1, 2), rotation(0, 2) - rotation(2, 0),
                            rotation(1, 0) - rotation(0, 1));
  const double sine = skew_part.norm();
  const double cosine = std::clamp(0.5 * (rotation.trace() - 1.0), -1.0, 1.0);
  const double angle = std::atan2(sine, cosine);
  if (cosine > 0.0) {
    // angle < pi/2: the skew part is well conditioned; angle / sin(angle) by series near 0.
    const double factor = angle < kSeriesAngle
                              ? 1.0 + angle * angle / 6.0 + 7.0 * std::pow(angle, 4) / 360.0
                              : angle / sine;
    return factor * skew_part;
  }
  // angle >= pi/2: the axis comes from the symmetric part a a^T = (S - cos t I) / (1 - cos t),
  // taking its largest column; the skew part only decides the sign.
  const Eigen::Matrix3d outer =
      (0.5 * (rotation + rotation.transpose()) - cosine * Eigen::Matrix3d::Identity()) /
      (1.0 - cosine);
  Eigen::Index column = 0;
  outer.diagonal().maxCoeff(&column);
  Eigen::Vector3d axis = outer.col(column).normalized();
  if (axis.dot(skew_part) < 0.0) axis = -axis;
  return angle * axis;
}

Eigen::Isometry3d isometry(const Pose& pose) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = rotation_matrix(pose.rotation);
  transform.translation() = pose.translation;
  return transform;
}

double rotation_distance(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2) {
  return rotation_vector(rotation_matrix(r1).transpose() * rotation_matrix(r2)).norm();
}

}  // namespace fprm
