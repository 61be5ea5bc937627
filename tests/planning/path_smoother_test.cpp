#include "fprm/planning/path_smoother.hpp"

#include <gtest/gtest.h>

#include "fprm/planning/box_world_validator.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

// A detour through free space: start -> a far, more bent configuration -> goal. The direct
// motion is valid, so smoothing must find a much shorter and less bent path.
class PathSmootherTest : public ::testing::Test {
 protected:
  Plate plate{0.4, 0.05, 5e-4, *material_preset("spring_steel"), 8};
  EquilibriumShapeSolver solver{plate};
  BoxWorldValidator validator{plate, open_world()};
  LocalPlanner planner{plate, solver, validator, LocalPlannerOptions{0.004, 4e-4, 0.004 / 64}};

  static BoxWorld open_world() {
    BoxWorld world;
    world.workspace =
        Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2));
    world.obstacles.push_back(
        Eigen::AlignedBox3d(Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(1, 1.2, 1)));
    return world;
  }

  Configuration node(Grasp grasp, Eigen::Vector3d translation, Eigen::Vector3d rotation) const {
    return Configuration{grasp, Pose{translation, rotation}, solver.solve(grasp).shape};
  }

  std::vector<Configuration> detour() const {
    const Configuration start = node({0.4, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0});
    const Configuration middle = node({0.34, 0.05, 0.6}, {0.2, 0.3, 0.1}, {0, 0, 0.8});
    const Configuration goal = node({0.38, 0.0, 0.0}, {0.15, 0, 0}, {0, 0, 0.2});
    std::vector<Configuration> path = planner.plan(start, middle).configurations;
    const std::vector<Configuration> back = planner.plan(middle, goal).configurations;
    EXPECT_GE(path.size(), 2u);
    EXPECT_GE(back.size(), 2u);
    path.insert(path.end(), back.begin() + 1, back.end());
    return path;
  }
};

TEST_F(PathSmootherTest, ShortensADetourAndKeepsEveryGuarantee) {
  const std::vector<Configuration> path = detour();
  const SmoothingResult result = smooth_path(path, plate, planner, solver);
  EXPECT_GT(result.shortcuts, 0u);
  EXPECT_LT(result.after.cost, result.before.cost);
  EXPECT_LT(result.after.length, 0.6 * result.before.length);
  EXPECT_LE(result.after.max_energy, result.before.max_energy);
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_TRUE(test::near(result.path.front().shape, path.front().shape, 0.0));
  EXPECT_TRUE(test::near(result.path.back().shape, path.back().shape, 0.0));
  EXPECT_TRUE(test::near(result.path.back().pose.translation, path.back().pose.translation, 0.0));
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    EXPECT_TRUE(validator.is_valid(result.path[i])) << "waypoint " << i;
    if (i + 1 < result.path.size()) {
      EXPECT_LE(displacement_bound(plate, result.path[i], result.path[i + 1]),
                planner.options().resolution)
          << "step " << i;
    }
  }
  const PathQuality again = path_quality(result.path, plate, solver, 1.0);
  EXPECT_NEAR(again.cost, result.after.cost, 1e-12 * result.after.cost);
}

TEST_F(PathSmootherTest, IsDeterministicAndNeverWorsensAPath) {
  const std::vector<Configuration> path = detour();
  const SmoothingResult first = smooth_path(path, plate, planner, solver);
  const SmoothingResult second = smooth_path(path, plate, planner, solver);
  ASSERT_EQ(first.path.size(), second.path.size());
  for (std::size_t i = 0; i < first.path.size(); ++i)
    EXPECT_TRUE(test::near(first.path[i].shape, second.path[i].shape, 0.0));
  // Smoothing an already smoothed path keeps it at least as good.
  const SmoothingResult twice = smooth_path(first.path, plate, planner, solver);
  EXPECT_LE(twice.after.cost, first.after.cost * (1 + 1e-12));
}

}  // namespace
}  // namespace fprm
