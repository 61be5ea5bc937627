#include "fprm/planning/path_validator.hpp"

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/planning/box_world_validator.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "tests/geometry/test_meshes.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

bool mentions(const PathReport& report, std::size_t waypoint, const std::string& words) {
  for (const PathProblem& problem : report.problems)
    if (problem.waypoint == waypoint && problem.what.find(words) != std::string::npos) return true;
  return false;
}

std::string all_problems(const PathReport& report) {
  std::string text;
  for (const PathProblem& problem : report.problems)
    text += std::to_string(problem.waypoint) + ": " + problem.what + "\n";
  return text;
}

// The flat belt standing in the y-z plane, its midline pointing down (plate x1 -> world -z,
// x2 -> y, x3 -> x), its lower edge at height `tip_z`, at world x = `x`.
Configuration standing_belt(const Plate& plate, const EquilibriumSolver& solver, double x,
                            double tip_z) {
  Configuration c;
  c.grasp = Grasp{plate.length, 0.0, 0.0};
  c.shape = solver.solve(c.grasp).control_points;
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitZ();
  r.col(1) = Eigen::Vector3d::UnitY();
  r.col(2) = Eigen::Vector3d::UnitX();
  c.pose.rotation = rotation_vector(r);
  c.pose.translation = Eigen::Vector3d(x, 0.0, tip_z + plate.length);
  return c;
}

// A 2 mm cube at the origin; the belt's lower edge passes over it from x = -2.5 mm to +2.5 mm
// in one step of 5 mm (the resolution), `gap` above its top face. Both waypoints are 1.5 mm
// and more from the cube, valid; between them the edge passes `gap` over the cube.
struct GrazingScene {
  Plate plate = test::spring_steel_belt();
  EquilibriumSolver solver{plate, validation_solve_options(plate)};
  CollisionWorld world{ObstacleAssembly::from_meshes({ObstacleMesh{
      "cube", test::box_mesh(Eigen::Vector3d::Constant(-0.001), Eigen::Vector3d::Constant(0.001)),
      Pose{}}})};
  ValidityRules rules = [] {
    ValidityRules r;
    r.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2));
    return r;
  }();
  CollisionValidator validator{plate, world, rules};
  PathRules path_rules = [] {
    PathRules p;
    p.resolution = 0.005;
    return p;
  }();

  PathReport validate(double gap) const {
    const Configuration a = standing_belt(plate, solver, -0.0025, 0.001 + gap);
    const Configuration b = standing_belt(plate, solver, 0.0025, 0.001 + gap);
    return validate_path({a, b}, a, b, solver, validator, path_rules);
  }
};

// Found by fuzz_configuration_check: a path whose one step jumps far (here 0.5 m, 100 times the
// resolution) to another grasp spent minutes in the branch check; the step is refused for its
// length, and no equilibrium is followed along it.
TEST(PathValidator, AStepBeyondTheResolutionIsRefusedWithoutABranchCheck) {
  const GrazingScene scene;
  const Configuration a = standing_belt(scene.plate, scene.solver, -0.0025, 0.01);
  Configuration b = standing_belt(scene.plate, scene.solver, 0.4975, 0.01);
  b.grasp = Grasp{0.9 * scene.plate.length, 0.0, 0.0};
  b.shape = scene.solver.solve(b.grasp).control_points;
  const PathReport report =
      validate_path({a, b}, a, b, scene.solver, scene.validator, scene.path_rules);
  EXPECT_FALSE(report.valid());
  EXPECT_TRUE(mentions(report, 0, "more than the resolution")) << all_problems(report);
  EXPECT_EQ(report.branch_solves, 0u);
}

// The belt with no obstacle in a 4 m workspace, its path resolution `resolution_lengths` L:
// the mechanical checks of a path alone.
struct EmptyWorld {
  explicit EmptyWorld(double resolution_lengths) {
    rules.resolution = resolution_lengths * plate.length;
  }
  Plate plate = test::spring_steel_belt();
  EquilibriumSolver solver{plate, validation_solve_options(plate)};
  BoxWorld empty = [] {
    BoxWorld w;
    w.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2));
    return w;
  }();
  BoxWorldValidator validator{plate, empty};
  PathRules rules;
};

TEST(PathValidator, GrazingBetweenWaypointsIsRejectedNamingTheStep) {
  const GrazingScene scene;
  // Within h/2 = 0.25 mm: the solid touches the cube halfway, though no waypoint does.
  const PathReport close = scene.validate(0.0002);
  EXPECT_FALSE(close.valid());
  EXPECT_TRUE(mentions(close, 0, "the step to waypoint 1")) << all_problems(close);
  EXPECT_FALSE(mentions(close, 1, "")) << all_problems(close);  // the waypoints themselves pass
  // Through the cube: a sampled configuration collides.
  const PathReport through = scene.validate(-0.0005);
  EXPECT_FALSE(through.valid());
  EXPECT_TRUE(mentions(through, 0, "is not valid at s = 0.5")) << all_problems(through);
  // 2 mm above: certified, and the certified clearance is below the true least gap (1.75 mm
  // of the solid) but not by more than the mesh error and the certificate's slack.
  const PathReport clear = scene.validate(0.002);
  EXPECT_TRUE(clear.valid()) << all_problems(clear);
  EXPECT_LE(clear.certified_clearance, 0.002 - 0.5 * scene.plate.thickness + 1e-9);
  EXPECT_GE(clear.certified_clearance, 0.0);
}

TEST(PathValidator, WaypointWithinHalfTheThicknessIsRejected) {
  const GrazingScene scene;
  // The edge 0.17 mm from the cube's side: the midsurface is clear, the 0.5 mm solid is not.
  const Configuration a = standing_belt(scene.plate, scene.solver, -0.001 - 0.00017, -0.01);
  const PathReport report =
      validate_path({a}, a, a, scene.solver, scene.validator, scene.path_rules);
  EXPECT_FALSE(report.valid());
  EXPECT_TRUE(mentions(report, 0, "solid")) << all_problems(report);
}

TEST(PathValidator, RigidSlideInFreeSpaceIsValid) {
  const GrazingScene scene;
  std::vector<Configuration> path;
  for (int k = 0; k <= 10; ++k)
    path.push_back(standing_belt(scene.plate, scene.solver, 0.2 + 0.004 * k, 0.0));
  const PathReport report = validate_path(path, path.front(), path.back(), scene.solver,
                                          scene.validator, scene.path_rules);
  EXPECT_TRUE(report.valid()) << all_problems(report);
  EXPECT_NEAR(report.largest_step, 0.004, 1e-9);
  EXPECT_EQ(report.branch_solves, 0u);  // rigid steps: one equilibrium, nothing to continue
}

// Waypoints and steps are checked in parallel; the report must not depend on the thread count,
// and its problems stay in waypoint order, a waypoint's own before its step's, the start's and
// the goal's first at their waypoints.
TEST(PathValidator, TheReportIsTheSameOnOneThreadAndOnSeveral) {
  const GrazingScene scene;
  std::vector<Configuration> path;
  for (int k = 0; k <= 12; ++k)
    path.push_back(standing_belt(scene.plate, scene.solver, 0.2 + 0.004 * k, 0.0));
  path[4].pose.translation.x() += 0.02;  // the steps to and from it exceed the resolution
  path[7].shape(1, 5) += 0.002;          // not an equilibrium
  path.back().shape(1, 6) += 0.002;      // nor the last waypoint
  Configuration start = path.front(), goal = path.back();
  start.pose.translation.z() += 0.01;
  goal.pose.translation.z() += 0.01;
  const auto validate = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return validate_path(path, start, goal, scene.solver, scene.validator, scene.path_rules);
  };
  const PathReport one = validate(1);
  const PathReport several = validate(3);
  ASSERT_EQ(all_problems(one), all_problems(several));
  EXPECT_EQ(one.largest_step, several.largest_step);
  EXPECT_EQ(one.length, several.length);
  EXPECT_EQ(one.largest_equilibrium_drift, several.largest_equilibrium_drift);
  EXPECT_EQ(one.largest_energy, several.largest_energy);
  EXPECT_EQ(one.least_self_distance, several.least_self_distance);
  EXPECT_EQ(one.certificate_evaluations, several.certificate_evaluations);
  EXPECT_EQ(one.branch_solves, several.branch_solves);
  EXPECT_EQ(one.certified_clearance, several.certified_clearance);

  const std::vector<PathProblem>& problems = one.problems;
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems.front().waypoint, 0u);
  EXPECT_NE(problems.front().what.find("not the scene's start"), std::string::npos);
  for (std::size_t i = 1; i < problems.size(); ++i)
    EXPECT_LE(problems[i - 1].waypoint, problems[i].waypoint) << all_problems(one);
  EXPECT_TRUE(mentions(one, 3, "the step to waypoint 4 moves")) << all_problems(one);
  EXPECT_TRUE(mentions(one, 4, "the step to waypoint 5 moves")) << all_problems(one);
  EXPECT_TRUE(mentions(one, 7, "is not an equilibrium")) << all_problems(one);
  const std::size_t last = path.size() - 1;
  const auto at_last = std::find_if(problems.begin(), problems.end(),
                                    [&](const PathProblem& p) { return p.waypoint == last; });
  ASSERT_NE(at_last, problems.end());
  EXPECT_NE(at_last->what.find("not the scene's goal"), std::string::npos) << all_problems(one);
  EXPECT_TRUE(mentions(one, last, "is not an equilibrium")) << all_problems(one);
}

// The belt buckled between grasps 0.95 L apart, its second edge turned step by step: at some
// angle the buckle snaps to the other side. Two waypoints just before and just after the snap
// are both stable equilibria, and their step moves the plate less than the (generous)
// resolution; the branch check must still find that they lie on different branches.
TEST(PathValidator, FoldCrossedBetweenWaypointsIsRejected) {
  const EmptyWorld world(0.5);
  const Plate& plate = world.plate;
  const EquilibriumSolver& solver = world.solver;
  const BoxWorldValidator& validator = world.validator;
  const PathRules& rules = world.rules;

  for (const double direction : {1.0, -1.0}) {
    Grasp grasp{0.95 * plate.length, 0.0, 0.0};
    Equilibrium current = solver.solve(grasp);
    ASSERT_TRUE(current.converged && current.stable);
    double last_change = 0.0;
    for (int k = 1; k <= 150; ++k) {
      Grasp next = grasp;
      next.theta = direction * 0.01 * k;
      const Equilibrium solved = solver.solve(next, current.control_points, grasp);
      if (!solved.converged || !solved.stable) break;
      const double change =
          max_control_point_distance(solved.control_points, current.control_points);
      if (k > 3 && change > 8.0 * last_change && change > 0.01 * plate.length) {
        Configuration a, b;
        a.grasp = grasp;
        a.shape = current.control_points;
        b.grasp = next;
        b.shape = solved.control_points;
        b.pose = a.pose;
        const PathReport report = validate_path({a, b}, a, b, solver, validator, rules);
        EXPECT_LE(report.largest_step, rules.resolution);
        EXPECT_FALSE(report.valid());
        EXPECT_TRUE(mentions(report, 0, "one equilibrium branch")) << all_problems(report);
        // The same two grasps with the plate on one branch (solved back from b) are accepted.
        Configuration b_back = b;
        a.shape = solver.solve(a.grasp, b.shape, b.grasp).control_points;
        const PathReport same = validate_path({a, b_back}, a, b_back, solver, validator, rules);
        EXPECT_TRUE(same.valid()) << all_problems(same);
        return;
      }
      last_change = change;
      grasp = next;
      current = solved;
    }
  }
  FAIL() << "no snap-through found by turning the second edge of the buckled belt";
}

// The belt buckled up and buckled down at one grasp (mirror images, both admissible): the blend
// between them passes through the straight midline 0.1 L short of its length, a strain far
// beyond the yield strain, though neither waypoint leaves the limits.
TEST(PathValidator, StepWhoseBlendLeavesTheElasticLimitsIsRejectedNamingTheStep) {
  const EmptyWorld world(1.0);
  const Plate& plate = world.plate;
  const EquilibriumSolver& solver = world.solver;
  const BoxWorldValidator& validator = world.validator;
  const PathRules& rules = world.rules;
  Configuration up, down;
  up.grasp = down.grasp = Grasp{0.9 * plate.length, 0.0, 0.0};
  up.shape = solver.solve(up.grasp).control_points;
  down.shape = up.shape;
  down.shape.row(1) *= -1.0;
  for (const Configuration* waypoint : {&up, &down}) {
    const PathReport alone =
        validate_path({*waypoint}, *waypoint, *waypoint, solver, validator, rules);
    ASSERT_TRUE(alone.valid()) << all_problems(alone);
  }
  const PathReport report = validate_path({up, down}, up, down, solver, validator, rules);
  EXPECT_FALSE(report.valid());
  EXPECT_TRUE(mentions(report, 0, "the step to waypoint 1 may leave the elastic limits"))
      << all_problems(report);
  EXPECT_TRUE(mentions(report, 0, "strain up to")) << all_problems(report);
}

}  // namespace
}  // namespace fprm
