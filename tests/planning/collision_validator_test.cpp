#include "fprm/planning/collision_validator.hpp"

#include <gtest/gtest.h>

#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/planning/box_world_validator.hpp"
#include "fprm/planning/random_streams.hpp"
#include "tests/planning/toy_shape_solver.hpp"

namespace fprm {
namespace {

// A closed, outward-oriented triangulated box.
TriangleMesh box_mesh(const Eigen::AlignedBox3d& box) {
  TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    mesh.vertices.row(i) << (i & 1 ? box.max() : box.min()).x(),
        (i & 2 ? box.max() : box.min()).y(), (i & 4 ? box.max() : box.min()).z();
  mesh.faces.resize(12, 3);
  mesh.faces << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2,
      4, 6, 1, 3, 5, 3, 7, 5;
  return mesh;
}

// The exact mesh backend against the sampled analytic one on the same box: whenever a surface
// sample is inside the box the exact check must say "collision"; overall they agree except for
// grazing contacts between samples.
TEST(CollisionValidator, AgreesWithSampledBoxWorld) {
  const Plate plate = test::test_plate();
  const test::ToyShapeSolver solver(plate);
  const Eigen::AlignedBox3d obstacle(Eigen::Vector3d(0.1, -0.1, -0.05),
                                     Eigen::Vector3d(0.3, 0.1, 0.05));
  ObstacleMesh part{"box", box_mesh(obstacle), Pose{}};
  const ObstacleAssembly assembly = ObstacleAssembly::from_meshes({part});
  const CollisionWorld world(assembly);
  ValidityRules rules;
  rules.workspace =
      Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  const CollisionValidator exact(plate, world, rules);
  BoxWorld boxes;
  boxes.obstacles = {obstacle};
  boxes.workspace = rules.workspace;
  const BoxWorldValidator sampled(plate, boxes, 201, 9);

  std::mt19937_64 engine = random_stream(9, 0, 0);
  int agree = 0, collisions = 0;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    Configuration c;
    c.grasp = Grasp{uniform(engine, 0.2, 0.39), uniform(engine, -0.1, 0.1), uniform(engine, -1, 1)};
    c.shape = solver.solve(c.grasp).shape;
    c.pose.translation << uniform(engine, -0.3, 0.4), uniform(engine, -0.2, 0.2),
        uniform(engine, -0.2, 0.2);
    c.pose.rotation = uniform_rotation_vector(engine);
    const bool exact_valid = exact.is_valid(c), sampled_valid = sampled.is_valid(c);
    if (!sampled_valid) {
      EXPECT_FALSE(exact_valid) << "trial " << trial;
    }
    agree += exact_valid == sampled_valid;
    collisions += !exact_valid;
  }
  EXPECT_GT(collisions, trials / 10);  // the test exercises both verdicts
  EXPECT_GE(agree, trials * 98 / 100);
  EXPECT_EQ(exact.checks(), std::uint64_t(trials));

  Configuration outside;
  outside.grasp = Grasp{0.38, 0.0, 0.0};
  outside.shape = solver.solve(outside.grasp).shape;
  outside.pose.translation << 0.0, 0.0, 0.6;
  EXPECT_NE(exact.explain(outside).find("workspace"), std::string::npos);
  outside.pose.translation << 0.0, 0.0, 0.0;
  EXPECT_NE(exact.explain(outside).find("collision"), std::string::npos);
}

TEST(CollisionValidator, ClearanceIsEnforced) {
  const Plate plate = test::test_plate();
  const test::ToyShapeSolver solver(plate);
  const Eigen::AlignedBox3d obstacle(Eigen::Vector3d(-1, -1, 0.2), Eigen::Vector3d(1, 1, 0.3));
  const ObstacleAssembly assembly =
      ObstacleAssembly::from_meshes({{"slab", box_mesh(obstacle), {}}});
  const CollisionWorld world(assembly);
  ValidityRules rules;
  rules.workspace =
      Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
  rules.clearance = 0.05;
  const CollisionValidator validator(plate, world, rules);
  Configuration c;
  c.grasp = Grasp{0.4, 0.0, 0.0};  // flat: the plate lies in z = translation.z
  c.shape = solver.solve(c.grasp).shape;
  c.pose.translation << 0.0, 0.0, 0.14;  // 0.06 m below the slab
  EXPECT_TRUE(validator.is_valid(c));
  c.pose.translation.z() = 0.16;  // 0.04 m: closer than the clearance
  EXPECT_FALSE(validator.is_valid(c));
  EXPECT_NE(validator.explain(c).find("clearance"), std::string::npos) << validator.explain(c);
}

}  // namespace
}  // namespace fprm

namespace fprm {
namespace {

// A shape too wild to triangulate within the chordal tolerance (a control point 8 km away) is
// invalid, and the explanation says why, instead of an error escaping the check.
TEST(CollisionValidator, AShapeThatCannotBeMeshedIsInvalid) {
  const Plate plate = test::test_plate();
  const test::ToyShapeSolver solver(plate);
  const CollisionWorld world(ObstacleAssembly::from_meshes({}));
  ValidityRules rules;
  rules.workspace =
      Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  const CollisionValidator validator(plate, world, rules);
  Configuration c;
  c.grasp = Grasp{0.39, 0.0, 0.0};
  c.shape = solver.solve(c.grasp).shape;
  ASSERT_TRUE(validator.is_valid(c));
  c.shape(1, 3) = 8000.0;
  EXPECT_FALSE(validator.is_valid(c));
  EXPECT_EQ(validator.margin(c, 0.01), ConfigurationValidator::kInvalid);
  EXPECT_NE(validator.explain(c).find("cannot be meshed"), std::string::npos)
      << validator.explain(c);
}

}  // namespace
}  // namespace fprm
