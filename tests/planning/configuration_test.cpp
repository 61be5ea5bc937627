#include "fprm/planning/configuration.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "fprm/planning/random_streams.hpp"
#include "tests/planning/toy_shape_solver.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

using test::near;

TEST(Rotation, VectorAndMatrixRoundTrip) {
  std::mt19937_64 engine = random_stream(7, 0, 0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d r = uniform_rotation_vector(engine);
    EXPECT_LE(r.norm(), std::numbers::pi + 1e-12);
    EXPECT_TRUE(
        near(rotation_matrix(rotation_vector(rotation_matrix(r))), rotation_matrix(r), 1e-12));
  }
}

TEST(Rotation, AngleBetweenIsGeodesic) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(rotation_distance(0.3 * z, 1.0 * z), 0.7, 1e-12);
  // Rotations by +3 and -3 rad about one axis are 2 pi - 6 apart, the short way round.
  EXPECT_NEAR(rotation_distance(3.0 * z, -3.0 * z), 2.0 * std::numbers::pi - 6.0, 1e-12);
}

TEST(Interpolate, PoseEndpointsAndMidpoint) {
  Pose a, b;
  a.translation << 1, 2, 3;
  b.translation << -1, 0, 5;
  b.rotation = Eigen::Vector3d(0, 0, 1.2);
  EXPECT_TRUE(near(interpolate(a, b, 0.0).rotation, a.rotation, 1e-12));
  EXPECT_TRUE(near(interpolate(a, b, 1.0).rotation, b.rotation, 1e-12));
  const Pose mid = interpolate(a, b, 0.5);
  EXPECT_TRUE(near(mid.translation, Eigen::Vector3d(0, 1, 4), 1e-12));
  EXPECT_TRUE(near(mid.rotation, Eigen::Vector3d(0, 0, 0.6), 1e-12));
}

// Slow, obvious check of the bound: dense surface samples never move more than it says.
double sampled_displacement(const Plate& plate, const Configuration& a, const Configuration& b) {
  const Eigen::Matrix2Xd ma = BezierCurve(a.shape).sample(201),
                         mb = BezierCurve(b.shape).sample(201);
  const Eigen::Matrix3d ra = rotation_matrix(a.pose.rotation),
                        rb = rotation_matrix(b.pose.rotation);
  double worst = 0.0;
  for (int i = 0; i < ma.cols(); ++i)
    for (const double y : {-0.5 * plate.width, 0.0, 0.5 * plate.width}) {
      const Eigen::Vector3d pa(ma(0, i), y, ma(1, i)), pb(mb(0, i), y, mb(1, i));
      worst =
          std::max(worst, ((rb * pb + b.pose.translation) - (ra * pa + a.pose.translation)).norm());
    }
  return worst;
}

TEST(DisplacementBound, BoundsSampledSurfaceAndIsExactForTranslation) {
  const Plate plate = test::test_plate();
  const test::ToyShapeSolver solver(plate);
  std::mt19937_64 engine = random_stream(3, 0, 0);
  for (int trial = 0; trial < 100; ++trial) {
    Configuration a, b;
    a.grasp = Grasp{uniform(engine, 0.2, 0.39), uniform(engine, -0.1, 0.1), uniform(engine, -1, 1)};
    b.grasp = Grasp{uniform(engine, 0.2, 0.39), uniform(engine, -0.1, 0.1), uniform(engine, -1, 1)};
    a.shape = solver.solve(a.grasp).shape;
    b.shape = solver.solve(b.grasp).shape;
    a.pose.rotation = uniform_rotation_vector(engine);
    b.pose.rotation = uniform_rotation_vector(engine);
    b.pose.translation << uniform(engine, -0.1, 0.1), 0.05, 0.0;
    const double bound = displacement_bound(plate, a, b);
    EXPECT_GE(bound, sampled_displacement(plate, a, b) - 1e-12);
    EXPECT_NEAR(displacement_bound(plate, a, b), displacement_bound(plate, b, a), 1e-15);
  }
  Configuration a;
  a.shape = solver.solve(Grasp{0.35, 0.02, 0.3}).shape;
  Configuration b = a;
  b.pose.translation << 0.003, -0.004, 0.0;
  EXPECT_NEAR(displacement_bound(plate, a, b), 0.005, 1e-15);
}

}  // namespace
}  // namespace fprm
