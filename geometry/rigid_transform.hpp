#pragma once
/// Rigid transforms of the plate and the obstacles (docs/geometry.md, "Frames and poses"): a
/// plate-frame point p is at R(r) p + t in the world, with r a rotation vector (unit axis times
/// angle, radians).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fprm {

/// A rigid pose: translation t (m) and rotation vector r (axis * angle, rad).
struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
};

/// R(r) by Rodrigues' formula. Uses the Taylor series of sin(a)/a and (1 - cos a)/a^2 for
/// angles below 1e-4 rad, so it is accurate to rounding for any r, including r = 0.
Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& rotation_vector);

/// The inverse of rotation_matrix: the rotation vector of angle in [0, pi] of a proper rotation
/// matrix. Accurate near angle 0 (uses the skew part) and near pi (uses the symmetric part,
/// where the skew part vanishes); at exactly pi either sign of the axis is a valid answer.
/// Precondition: `rotation` is orthonormal with determinant +1 (to rounding).
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& rotation);

/// The isometry x -> R(r) x + t of `pose`.
Eigen::Isometry3d isometry(const Pose& pose);

/// Geodesic distance on SO(3) between R(r1) and R(r2): the angle of R(r1)^T R(r2), in [0, pi].
double rotation_distance(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2);

}  // namespace fprm
