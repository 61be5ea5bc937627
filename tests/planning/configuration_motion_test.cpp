#include "fprm/planning/configuration_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fprm/planning/random_streams.hpp"
#include "tests/support/eigen_compare.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

// A random smooth-ish shape of the plate (not an equilibrium: the bounds hold for any).
ControlPoints random_shape(const Plate& plate, std::mt19937_64& engine) {
  std::normal_distribution<double> wobble(0.0, 0.02 * plate.length);
  const int n = plate.control_points - 1;
  ControlPoints shape(2, n + 1);
  for (int j = 0; j <= n; ++j)
    shape.col(j) << plate.length * j / n + wobble(engine), wobble(engine);
  return shape;
}

Configuration random_configuration(const Plate& plate, std::mt19937_64& engine, double spread) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Configuration c;
  c.shape = random_shape(plate, engine);
  c.pose.translation = spread * Eigen::Vector3d(unit(engine), unit(engine), unit(engine));
  c.pose.rotation = uniform_rotation_vector(engine);
  return c;
}

// A configuration near `a`: a small random step of every kind.
Configuration nearby(const Configuration& a, const Plate& plate, std::mt19937_64& engine,
                     double size) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Configuration b = a;
  for (Eigen::Index j = 0; j < b.shape.cols(); ++j)
    b.shape.col(j) += size * Eigen::Vector2d(unit(engine), unit(engine));
  b.pose.translation += size * Eigen::Vector3d(unit(engine), unit(engine), unit(engine));
  const Eigen::Vector3d turn = Eigen::Vector3d(unit(engine), unit(engine), unit(engine));
  b.pose.rotation = rotation_vector(rotation_matrix(a.pose.rotation) *
                                    rotation_matrix(turn * (size / plate.length)));
  return b;
}

// World position of the plate point (u, x2) in configuration c.
Eigen::Vector3d point(const Configuration& c, double u, double x2) {
  const Eigen::Vector2d m = BezierCurve(c.shape).evaluate(u);
  return rotation_matrix(c.pose.rotation) * Eigen::Vector3d(m.x(), x2, m.y()) + c.pose.translation;
}

TEST(ConfigurationMotion, InterpolateHitsBothEnds) {
  const Plate plate = test::spring_steel_belt();
  std::mt19937_64 engine = random_stream(3, 0, 0);
  const Configuration a = random_configuration(plate, engine, 0.5);
  const Configuration b = random_configuration(plate, engine, 0.5);
  EXPECT_TRUE(test::near(interpolate(a, b, 0.0).shape, a.shape, 1e-15));
  EXPECT_TRUE(test::near(interpolate(a, b, 1.0).shape, b.shape, 1e-15));
  EXPECT_TRUE(test::near(rotation_matrix(interpolate(a, b, 1.0).pose.rotation),
                         rotation_matrix(b.pose.rotation), 1e-12));
}

// The tight displacement bound is never below the densely sampled largest displacement, and
// at most a few percent above it; the control-point bound is never below it either.
TEST(ConfigurationMotion, LargestDisplacementIsTightUpperBound) {
  const Plate plate = test::spring_steel_belt();
  std::mt19937_64 engine = random_stream(5, 0, 0);
  double worst_ratio = 0.0;
  for (int trial = 0; trial < 60; ++trial) {
    const Configuration a = random_configuration(plate, engine, 0.3);
    const Configuration b = nearby(a, plate, engine, 0.005);
    double sampled = 0.0;
    for (int k = 0; k <= 400; ++k)
      for (const double x2 : {-0.5 * plate.width, 0.5 * plate.width}) {
        const double u = k / 400.0;
        sampled = std::max(sampled, (point(b, u, x2) - point(a, u, x2)).norm());
      }
    const double bound = largest_displacement(plate, a, b);
    EXPECT_GE(bound, sampled * (1 - 1e-12));
    EXPECT_GE(displacement_bound(plate, a, b), sampled * (1 - 1e-12));
    worst_ratio = std::max(worst_ratio, bound / sampled);
  }
  EXPECT_LT(worst_ratio, 1.05);
}

// A shape change whose control vectors alternate in direction (as between two wiggly
// equilibria) has a large second hodograph, so the sampled bound exceeds the control-point hull
// bound; the tight bound is then the hull's, which the planner steps by and which is the true
// largest displacement here (reached where the curve meets its end control vectors).
TEST(ConfigurationMotion, LargestDisplacementNeverExceedsTheControlPointBound) {
  const Plate plate = test::spring_steel_belt();
  std::mt19937_64 engine = random_stream(7, 0, 0);
  const Configuration a = random_configuration(plate, engine, 0.3);
  Configuration b = a;
  constexpr double kWiggle = 0.004;
  for (Eigen::Index j = 0; j < b.shape.cols(); ++j) b.shape(1, j) += j % 2 ? -kWiggle : kWiggle;
  EXPECT_NEAR(displacement_bound(plate, a, b), kWiggle, 1e-15);
  EXPECT_NEAR(largest_displacement(plate, a, b), kWiggle, 1e-15);
  for (int trial = 0; trial < 60; ++trial) {
    const Configuration c = random_configuration(plate, engine, 0.3);
    const Configuration d = nearby(c, plate, engine, 0.005);
    // The two differ in rounding: world points subtracted, or their motion summed.
    EXPECT_LE(largest_displacement(plate, c, d), displacement_bound(plate, c, d) * (1 + 1e-12))
        << trial;
  }
}

// Along the motion no point moves faster than the speed bound: sampled at 64 sub-steps, every
// sub-step's largest point motion is at most the bound times its length.
TEST(ConfigurationMotion, SpeedBoundHoldsAlongTheMotion) {
  const Plate plate = test::spring_steel_belt();
  std::mt19937_64 engine = random_stream(11, 0, 0);
  for (int trial = 0; trial < 40; ++trial) {
    const Configuration a = random_configuration(plate, engine, 0.3);
    // Steps of every size, up to a large rotation, so the second-order term is exercised.
    const Configuration b = nearby(a, plate, engine, trial < 20 ? 0.005 : 0.2);
    const double speed = motion_speed_bound(plate, a, b);
    double fastest = 0.0;
    constexpr int kSteps = 64;
    for (int k = 0; k < kSteps; ++k) {
      const Configuration c0 = interpolate(a, b, double(k) / kSteps);
      const Configuration c1 = interpolate(a, b, double(k + 1) / kSteps);
      for (int i = 0; i <= 64; ++i)
        for (const double x2 : {-0.5 * plate.width, 0.5 * plate.width})
          fastest = std::max(fastest,
                             kSteps * (point(c1, i / 64.0, x2) - point(c0, i / 64.0, x2)).norm());
    }
    EXPECT_GE(speed, fastest * (1 - 1e-9)) << "trial " << trial;
    // Tight for small steps: within 5 % of the true speed.
    if (trial < 20) {
      EXPECT_LT(speed, 1.05 * fastest) << "trial " << trial;
    }
  }
}

TEST(ConfigurationMotion, PureTranslationSpeedIsTheDisplacement) {
  const Plate plate = test::spring_steel_belt();
  std::mt19937_64 engine = random_stream(2, 0, 0);
  const Configuration a = random_configuration(plate, engine, 0.3);
  Configuration b = a;
  b.pose.translation += Eigen::Vector3d(0.003, -0.001, 0.002);
  EXPECT_NEAR(motion_speed_bound(plate, a, b), Eigen::Vector3d(0.003, -0.001, 0.002).norm(), 1e-12);
  EXPECT_NEAR(largest_displacement(plate, a, b), Eigen::Vector3d(0.003, -0.001, 0.002).norm(),
              1e-12);
}

}  // namespace
}  // namespace fprm
