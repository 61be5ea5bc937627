#include "fprm/planning/motion_certificate.hpp"

#include <gtest/gtest.h>

#include <random>

#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/configuration_motion.hpp"
#include "fprm/planning/random_streams.hpp"
#include "tests/geometry/test_meshes.hpp"
#include "tests/planning/toy_shape_solver.hpp"

namespace fprm {
namespace {

// A 10 cm cube at the origin, the plate of the toy solver, the exact validator.
struct CubeScene {
  Plate plate = test::test_plate();
  test::ToyShapeSolver solver{plate};
  CollisionWorld world{ObstacleAssembly::from_meshes({ObstacleMesh{
      "cube", test::box_mesh(Eigen::Vector3d::Constant(-0.05), Eigen::Vector3d::Constant(0.05)),
      Pose{}}})};
  ValidityRules rules = [] {
    ValidityRules r;
    r.workspace =
        Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-2.0), Eigen::Vector3d::Constant(2.0));
    r.clearance = 0.002;
    return r;
  }();
  CollisionValidator validator{plate, world, rules};
  double cap = 0.05;
};

Eigen::Vector3d direction3(std::mt19937_64& engine) {
  return Eigen::Vector3d(uniform_direction(engine, 3));
}

Configuration random_near_cube(const CubeScene& scene, std::mt19937_64& engine) {
  Configuration c;
  c.grasp =
      Grasp{uniform(engine, 0.3, 0.39), uniform(engine, -0.05, 0.05), uniform(engine, -0.5, 0.5)};
  c.shape = scene.solver.solve(c.grasp).shape;
  c.pose.rotation = uniform_rotation_vector(engine);
  // The plate's middle somewhere around the cube, a few centimetres off it.
  const Eigen::Vector3d middle =
      rotation_matrix(c.pose.rotation) * Eigen::Vector3d(c.shape.col(c.shape.cols() / 2).x(), 0.0,
                                                         c.shape.col(c.shape.cols() / 2).y());
  const Eigen::Vector3d direction = direction3(engine);
  c.pose.translation = direction * uniform(engine, 0.07, 0.2) - middle;
  return c;
}

Configuration step_from(const Configuration& a, const CubeScene& scene, std::mt19937_64& engine,
                        double size) {
  Configuration b = a;
  b.grasp.theta = std::clamp(a.grasp.theta + uniform(engine, -0.05, 0.05), -0.55, 0.55);
  b.shape = scene.solver.solve(b.grasp, a.shape).shape;
  b.pose.translation += size * direction3(engine);
  b.pose.rotation = rotation_vector(rotation_matrix(a.pose.rotation) *
                                    rotation_matrix(direction3(engine) * size / 0.4));
  return b;
}

// Every certified motion, sampled at 64 sub-steps, has no configuration whose computed margin
// is below the certified bound by more than twice the mesh's chordal tolerance (the computed
// margin of a configuration is within that of its true margin, which the bound bounds).
TEST(MotionCertificateTest, DenseSamplingNeverBeatsTheBound) {
  const CubeScene scene;
  std::mt19937_64 engine = random_stream(21, 0, 0);
  const double slack = 2.0 * scene.rules.mesh.chordal_tolerance + 1e-9;
  int certified = 0, refused = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Configuration a = random_near_cube(scene, engine);
    const Configuration b = step_from(a, scene, engine, uniform(engine, 0.005, 0.08));
    const double ma = scene.validator.margin(a, scene.cap);
    const double mb = scene.validator.margin(b, scene.cap);
    if (ma < 0.0 || mb < 0.0) continue;
    CertificateOptions options;
    options.cap = scene.cap;
    const MotionCertificate proof =
        certify_motion(scene.plate, scene.validator, a, ma, b, mb, options);
    if (!proof.certified) {
      ++refused;
      continue;
    }
    ++certified;
    EXPECT_GE(proof.least_margin, 0.0);
    for (int k = 0; k <= 64; ++k) {
      const double m = scene.validator.margin(interpolate(a, b, k / 64.0), scene.cap);
      EXPECT_GE(m, proof.least_margin - slack) << "trial " << trial << " s " << k / 64.0;
    }
  }
  EXPECT_GE(certified, 30);
  EXPECT_GE(refused, 1);  // some steps pass close to or through the cube
}

// A motion whose two ends are far from the cube but whose straight translation crosses it is
// refused, and the certificate says where.
TEST(MotionCertificateTest, MotionThroughTheObstacleIsRefused) {
  const CubeScene scene;
  Configuration a;
  a.grasp = Grasp{0.399, 0.0, 0.0};
  a.shape = scene.solver.solve(a.grasp).shape;
  a.pose.translation = Eigen::Vector3d(-0.2, 0.0, 0.1);
  Configuration b = a;
  b.pose.translation = Eigen::Vector3d(-0.2, 0.0, -0.1);
  const double ma = scene.validator.margin(a, scene.cap), mb = scene.validator.margin(b, scene.cap);
  ASSERT_GE(ma, 0.0);
  ASSERT_GE(mb, 0.0);
  CertificateOptions options;
  options.cap = scene.cap;
  const MotionCertificate proof =
      certify_motion(scene.plate, scene.validator, a, ma, b, mb, options);
  EXPECT_FALSE(proof.certified);
  EXPECT_TRUE(proof.invalid_sample);
  EXPECT_NEAR(proof.where, 0.5, 0.26);
}

// A motion that grazes the cube: certified when the gap is larger than the clearance, refused
// when the solid would come closer than the clearance, with no collision at any waypoint.
TEST(MotionCertificateTest, GrazingWithinTheClearanceIsRefused) {
  const CubeScene scene;
  const double h = scene.plate.thickness;
  for (const double gap : {0.004, 0.0015}) {
    Configuration a;
    a.grasp = Grasp{0.399, 0.0, 0.0};
    a.shape = scene.solver.solve(a.grasp).shape;
    // The flat plate above the cube's top face; it slides over it along x.
    a.pose.translation = Eigen::Vector3d(-0.5, 0.0, 0.05 + 0.5 * h + gap);
    Configuration b = a;
    b.pose.translation.x() = 0.1;
    const double ma = scene.validator.margin(a, scene.cap),
                 mb = scene.validator.margin(b, scene.cap);
    CertificateOptions options;
    options.cap = scene.cap;
    const MotionCertificate proof =
        certify_motion(scene.plate, scene.validator, a, ma, b, mb, options);
    EXPECT_EQ(proof.certified, gap > scene.rules.clearance + scene.rules.mesh.chordal_tolerance)
        << gap;
  }
}

// The grazing slide certified 4 mm above the cube needs halvings; with the planner's deadline
// passed the bisection gives up at its first, not certified and saying why.
TEST(MotionCertificateTest, APassedDeadlineStopsTheBisection) {
  const CubeScene scene;
  Configuration a;
  a.grasp = Grasp{0.399, 0.0, 0.0};
  a.shape = scene.solver.solve(a.grasp).shape;
  a.pose.translation = Eigen::Vector3d(-0.5, 0.0, 0.05 + 0.5 * scene.plate.thickness + 0.004);
  Configuration b = a;
  b.pose.translation.x() = 0.1;
  const double ma = scene.validator.margin(a, scene.cap), mb = scene.validator.margin(b, scene.cap);
  CertificateOptions options;
  options.cap = scene.cap;
  const MotionCertificate proof =
      certify_motion(scene.plate, scene.validator, a, ma, b, mb, options);
  ASSERT_TRUE(proof.certified);
  ASSERT_GT(proof.evaluations, 0u);
  EXPECT_FALSE(proof.stopped);
  const TerminationCondition passed = TerminationCondition::after_seconds(0.0);
  options.stop = &passed;
  const MotionCertificate cut = certify_motion(scene.plate, scene.validator, a, ma, b, mb, options);
  EXPECT_FALSE(cut.certified);
  EXPECT_TRUE(cut.stopped);
  EXPECT_FALSE(cut.invalid_sample);
  EXPECT_EQ(cut.evaluations, 0u);
}

TEST(MotionCertificateTest, BlendedSelfDistance) {
  ControlPoints flat(2, 5);
  flat << 0, 0.1, 0.2, 0.3, 0.4, 0, 0, 0, 0, 0;
  EXPECT_EQ(blended_self_distance(flat, 0.01, flat, 0.01), std::numeric_limits<double>::infinity());
  ControlPoints u(2, 5);
  u << 0, 0.2, 0.3, 0.2, 0, 0, 0, 0.05, 0.1, 0.1;
  ControlPoints v = u;
  v(1, 2) += 0.001;
  EXPECT_NEAR(blended_self_distance(u, 0.1, v, 0.08), 0.09 - 0.001, 1e-12);
}

}  // namespace
}  // namespace fprm
