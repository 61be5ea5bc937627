#pragma once
/// Distance between plate configurations (grasp × rigid transform), weighted so that a unit of
/// each term moves the plate comparably.

#include <Eigen/Core>

#include "fprm/planning/configuration.hpp"

namespace fprm {

/// d(a, b) = sqrt(|t_a - t_b|^2 + (L alpha)^2 + (x1_a - x1_b)^2 + (x3_a - x3_b)^2
///                + (L (theta_a - theta_b))^2)   [metres]
/// where alpha is the geodesic angle between the two rotations and L the plate length. Weights:
/// every point of the plate lies within L of its frame origin (the first edge), so rotating by
/// alpha moves it at most L alpha; turning the second edge's tangent by d theta moves the part of
/// the plate near that edge by up to about L d theta; the grasp position moves the second edge by
/// its own distance. Shapes are not compared (the grasp decides them on one branch). A metric on
/// the 9-DOF space (up to grasps that differ only in shape). Immutable; thread-safe.
class ConfigurationMetric {
 public:
  /// Embedding dimension: translation (3), rotation matrix entries (9), grasp (3).
  static constexpr int kEmbeddingDimension = 15;
  using Embedding = Eigen::Matrix<double, kEmbeddingDimension, 1>;

  explicit ConfigurationMetric(double plate_length);

  double distance(const Configuration& a, const Configuration& b) const;

  /// A point in R^15 whose Euclidean distances e satisfy (2/pi) d <= e <= d: the rotation enters
  /// as (L/sqrt 2) R, whose Frobenius distance is the chord 2 L sin(alpha/2). Used for spatial
  /// indexing; exact nearest neighbours in the embedding are reranked with distance().
  Embedding embed(const Configuration& configuration) const;

  double plate_length() const { return length_; }

 private:
  double length_;
};

}  // namespace fprm
