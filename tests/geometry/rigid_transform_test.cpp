#include "fprm/geometry/rigid_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d random_axis(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

TEST(RigidTransform, MatchesEigenAngleAxis) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d axis = random_axis(rng);
    const double a = angle(rng);
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(a, axis).toRotationMatrix();
    EXPECT_TRUE(test::near(rotation_matrix(a * axis), expected, 1e-14));
  }
}

TEST(RigidTransform, RoundTripsRandomRotations) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d r = angle(rng) * random_axis(rng);
    EXPECT_TRUE(test::near(rotation_vector(rotation_matrix(r)), r, 1e-12));
  }
}

TEST(RigidTransform, IsExactNearZero) {
  std::mt19937 rng(3);
  EXPECT_TRUE(
      test::near(rotation_matrix(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity(), 0.0));
  EXPECT_TRUE(
      test::near(rotation_vector(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero(), 0.0));
  for (double a : {1e-300, 1e-20, 1e-12, 1e-8, 9.9e-5, 1e-4, 1.01e-4, 1e-3}) {
    const Eigen::Vector3d r = a * random_axis(rng);
    // Relative accuracy of the tiny rotation vector itself, not just absolute.
    EXPECT_TRUE(test::relatively_near(rotation_vector(rotation_matrix(r)), r, 1e-10)) << a;
    // First order: R = I + [r]x + O(a^2).
    const Eigen::Matrix3d first_order =
        Eigen::Matrix3d::Identity() +
        (Eigen::Matrix3d() << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0).finished();
    EXPECT_TRUE(test::near(rotation_matrix(r), first_order, a * a));
  }
}

TEST(RigidTransform, IsWellBehavedNearPi) {
  std::mt19937 rng(5);
  for (double gap : {0.0, 1e-12, 1e-8, 1e-6, 1e-4, 1e-2}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Vector3d axis = random_axis(rng);
      const Eigen::Vector3d r = (kPi - gap) * axis;
      const Eigen::Vector3d back = rotation_vector(rotation_matrix(r));
      EXPECT_NEAR(back.norm(), kPi - gap, 1e-9) << gap;
      // At exactly pi the axis sign is free; otherwise the vector must be recovered.
      if (gap == 0.0)
        EXPECT_TRUE(test::near(rotation_matrix(back), rotation_matrix(r), 1e-12));
      else
        EXPECT_TRUE(test::near(back, r, 1e-8)) << gap;
    }
  }
  // Angles just over pi wrap to the equivalent rotation of angle 2 pi - a about -axis.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  EXPECT_TRUE(test::near(rotation_vector(rotation_matrix((kPi + 0.1) * axis)),
                         (-(kPi - 0.1) * axis).eval(), 1e-12));
}

TEST(RigidTransform, IsometryAppliesRotationThenTranslation) {
  // docs/geometry.md: a plate-frame point p is at R(r) p + t. A quarter turn about z maps x to y.
  Pose pose;
  pose.translation = Eigen::Vector3d(1.0, 2.0, 3.0);
  pose.rotation = Eigen::Vector3d(0.0, 0.0, kPi / 2);
  const Eigen::Vector3d p(1.0, 0.0, 0.0);
  EXPECT_TRUE(test::near(isometry(pose) * p, Eigen::Vector3d(1.0, 3.0, 3.0), 1e-15));
  EXPECT_TRUE(test::near(isometry(pose).linear(), rotation_matrix(pose.rotation), 0.0));
}

TEST(RigidTransform, RotationDistanceIsTheGeodesicAngle) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d axis = random_axis(rng);
    const double a = angle(rng), b = angle(rng);
    // Rotations about the same axis: the distance is the difference of angles (mod 2 pi).
    const double expected = std::min(std::abs(a - b), 2 * kPi - std::abs(a - b));
    EXPECT_NEAR(rotation_distance(a * axis, b * axis), expected, 1e-12);
    // Left-invariance: d(Q R1, Q R2) = d(R1, R2).
    const Eigen::Vector3d r1 = angle(rng) * random_axis(rng), r2 = angle(rng) * random_axis(rng);
    const Eigen::Matrix3d q = rotation_matrix(angle(rng) * random_axis(rng));
    EXPECT_NEAR(rotation_distance(rotation_vector(q * rotation_matrix(r1)),
                                  rotation_vector(q * rotation_matrix(r2))),
                rotation_distance(r1, r2), 1e-10);
  }
  EXPECT_NEAR(rotation_distance(Eigen::Vector3d(0.3, 0.2, 0.1), Eigen::Vector3d(0.3, 0.2, 0.1)),
              0.0, 1e-15);
}

}  // namespace
}  // namespace fprm
