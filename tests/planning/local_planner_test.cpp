#include "fprm/planning/local_planner.hpp"

#include <gtest/gtest.h>

#include "fprm/planning/box_world_validator.hpp"
#include "tests/planning/toy_shape_solver.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

class LocalPlannerTest : public ::testing::Test {
 protected:
  Plate plate = test::test_plate();
  test::ToyShapeSolver solver{plate};
  LocalPlannerOptions options{0.004, 4e-4, 0.004 / 64};

  Configuration node(Grasp grasp, Eigen::Vector3d translation, Eigen::Vector3d rotation,
                     const ControlPoints* branch_from = nullptr) const {
    Configuration c;
    c.grasp = grasp;
    c.pose.translation = translation;
    c.pose.rotation = rotation;
    c.shape = branch_from ? solver.solve(grasp, *branch_from).shape : solver.solve(grasp).shape;
    return c;
  }

  static BoxWorld open_world() {
    BoxWorld world;
    world.workspace =
        Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2));
    return world;
  }

  void expect_dense_and_valid(const LocalPath& path, const ConfigurationValidator& validator,
                              const Configuration& from, const Configuration& to) const {
    ASSERT_GE(path.configurations.size(), 2u);
    EXPECT_TRUE(test::near(path.configurations.front().shape, from.shape, 0.0));
    EXPECT_TRUE(test::near(path.configurations.back().shape, to.shape, 0.0));
    EXPECT_TRUE(test::near(path.configurations.back().pose.translation, to.pose.translation, 0.0));
    for (std::size_t i = 1; i < path.configurations.size(); ++i) {
      EXPECT_LE(displacement_bound(plate, path.configurations[i - 1], path.configurations[i]),
                options.resolution);
      EXPECT_TRUE(validator.is_valid(path.configurations[i]));
    }
  }
};

TEST_F(LocalPlannerTest, FreeSpaceSucceedsWithinResolution) {
  const BoxWorldValidator validator(plate, open_world());
  const LocalPlanner planner(plate, solver, validator, options);
  const Configuration from = node({0.38, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0});
  const Configuration to = node({0.30, 0.05, 0.4}, {0.1, -0.05, 0.2}, {0.3, -0.2, 0.5});
  const std::uint64_t solves = solver.solves();
  const LocalPath path = planner.plan(from, to);
  ASSERT_TRUE(path.success()) << to_string(path.outcome);
  expect_dense_and_valid(path, validator, from, to);
  // Every solve is counted on the path, and each is either kept as a sample or rejected (a
  // smaller step retried); steps scaled by the measured motion reject few.
  EXPECT_EQ(path.solves, solver.solves() - solves);
  std::size_t deformed = 0;
  for (std::size_t i = 1; i < path.configurations.size(); ++i)
    deformed += path.configurations[i].grasp.x1 != path.configurations[i - 1].grasp.x1;
  // Each kept sample costs its solve and the reversibility check's solve back.
  EXPECT_GE(path.solves, 2 * deformed);
  EXPECT_LE(path.solves, 2 * (deformed + deformed / 4 + 1));
  // The rigid phase comes first: the grasp does not change before the pose has arrived.
  for (const Configuration& c : path.configurations) {
    if (c.grasp.x1 != from.grasp.x1) {
      EXPECT_TRUE(test::near(c.pose.rotation, to.pose.rotation, 1e-12));
    }
  }
  // Reversed, the path is a valid path from `to` to `from` as well (same bound).
  const LocalPath back = planner.plan(to, from);
  ASSERT_TRUE(back.success()) << to_string(back.outcome);
  expect_dense_and_valid(back, validator, to, from);
}

// The planner's deadline reaches into a grasp phase: once it has passed, plan() and extend()
// stop before their next grasp step, extend() keeping what it had checked; a limit that is not
// reached changes nothing.
TEST_F(LocalPlannerTest, AGraspPhaseStopsAtThePlannersDeadline) {
  const BoxWorldValidator validator(plate, open_world());
  const LocalPlanner planner(plate, solver, validator, options);
  const Configuration from = node({0.38, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0});
  const Configuration to = node({0.30, 0.05, 0.4}, {0.1, -0.05, 0.2}, {0.3, -0.2, 0.5});
  const TerminationCondition passed = TerminationCondition::after_seconds(0.0);
  const LocalPath stopped = planner.plan(from, to, &passed);
  EXPECT_EQ(stopped.outcome, LocalPlanOutcome::stopped) << to_string(stopped.outcome);
  EXPECT_EQ(stopped.solves, 0u);
  const LocalPath extended = planner.extend(from, to.grasp, to.pose, &passed);
  EXPECT_EQ(extended.outcome, LocalPlanOutcome::stopped);
  ASSERT_GE(extended.configurations.size(), 2u);  // the rigid phase's poses, all checked
  EXPECT_TRUE(test::near(extended.configurations.back().shape, from.shape, 0.0));
  EXPECT_TRUE(validator.is_valid(extended.configurations.back()));
  const TerminationCondition later = TerminationCondition::after_seconds(3600.0);
  const LocalPath planned = planner.plan(from, to, &later);
  ASSERT_TRUE(planned.success()) << to_string(planned.outcome);
  EXPECT_EQ(planned.configurations.size(), planner.plan(from, to).configurations.size());
}

bool same_grasp(const Grasp& a, const Grasp& b) {
  return a.x1 == b.x1 && a.x3 == b.x3 && a.theta == b.theta;
}

// Records the grasp steps' continuations (not the branch tests) of a ToyShapeSolver.
class RecordingSolver final : public ShapeSolver {
 public:
  struct Step {
    Grasp grasp, warm_grasp;
    bool has_earlier = false;
    Grasp earlier_grasp;
    ControlPoints earlier_shape;
  };
  explicit RecordingSolver(const Plate& plate) : inner_(plate) {}
  mutable std::vector<Step> steps;

 protected:
  ShapeResult compute(const Grasp& grasp, const ControlPoints* warm_start) const override {
    return warm_start ? inner_.solve(grasp, *warm_start) : inner_.solve(grasp);
  }
  ShapeResult compute_continued(const Grasp& grasp, const ControlPoints& warm_start,
                                const Grasp& warm_grasp,
                                const EarlierShape* earlier) const override {
    Step step{grasp, warm_grasp, earlier != nullptr, {}, {}};
    if (earlier) {
      step.earlier_grasp = earlier->grasp;
      step.earlier_shape = earlier->shape;
    }
    steps.push_back(step);
    return inner_.solve(grasp, warm_start, warm_grasp);
  }
  bool compute_continues_to(const Grasp& grasp, const ControlPoints& warm_start,
                            const Grasp& warm_grasp, const ControlPoints& expected,
                            double tolerance) const override {
    return inner_.continues_to(grasp, warm_start, warm_grasp, expected, tolerance);
  }

 private:
  test::ToyShapeSolver inner_;
};

// A grasp phase's first step continues from the start alone; every later one also gets the
// equilibrium before the one it continues from: the path's configuration just before, on the
// same straight grasp line.
TEST_F(LocalPlannerTest, GraspStepsAfterTheFirstKnowTheEquilibriumBefore) {
  const BoxWorldValidator validator(plate, open_world());
  const RecordingSolver recording(plate);
  const LocalPlanner planner(plate, recording, validator, options);
  const Configuration from = node({0.38, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0});
  const Configuration to = node({0.30, 0.05, 0.4}, {0.1, -0.05, 0.2}, {0.3, -0.2, 0.5});
  const LocalPath path = planner.plan(from, to);
  ASSERT_TRUE(path.success()) << to_string(path.outcome);
  const std::vector<RecordingSolver::Step>& steps = recording.steps;
  ASSERT_GE(steps.size(), 5u);
  EXPECT_FALSE(steps.front().has_earlier);
  std::size_t with_earlier = 0;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const RecordingSolver::Step& step = steps[i];
    if (!step.has_earlier) continue;
    ++with_earlier;
    // The warm start's configuration and the one before it, consecutive on the path.
    std::size_t k = 1;
    while (k < path.configurations.size() &&
           !same_grasp(path.configurations[k].grasp, step.warm_grasp))
      ++k;
    ASSERT_LT(k, path.configurations.size()) << "step " << i;
    const Configuration& before = path.configurations[k - 1];
    EXPECT_TRUE(same_grasp(before.grasp, step.earlier_grasp)) << "step " << i;
    EXPECT_TRUE(test::near(before.shape, step.earlier_shape, 0.0)) << "step " << i;
    const Eigen::Vector3d back(step.earlier_grasp.x1 - step.warm_grasp.x1,
                               step.earlier_grasp.x3 - step.warm_grasp.x3,
                               step.earlier_grasp.theta - step.warm_grasp.theta);
    const Eigen::Vector3d ahead(step.grasp.x1 - step.warm_grasp.x1,
                                step.grasp.x3 - step.warm_grasp.x3,
                                step.grasp.theta - step.warm_grasp.theta);
    EXPECT_LT(back.cross(ahead).norm(), 1e-12 * back.norm() * ahead.norm()) << "step " << i;
    EXPECT_LT(back.dot(ahead), 0.0) << "step " << i;
  }
  EXPECT_EQ(with_earlier, steps.size() - 1);
}

TEST_F(LocalPlannerTest, RigidMotionThroughWallFailsBeforeAnyMechanics) {
  BoxWorld world = open_world();
  world.obstacles.emplace_back(Eigen::Vector3d(0.6, -1, -1), Eigen::Vector3d(0.65, 1, 1));
  const BoxWorldValidator validator(plate, world);
  const LocalPlanner planner(plate, solver, validator, options);
  const Configuration from = node({0.38, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0});
  const Configuration to = node({0.30, 0.0, 0.3}, {0.8, 0, 0}, {0, 0, 0});
  ASSERT_TRUE(validator.is_valid(from));
  ASSERT_TRUE(validator.is_valid(to));
  const std::uint64_t solves = solver.solves();
  std::uint64_t checks = validator.checks();
  const LocalPath path = planner.plan(from, to);
  EXPECT_EQ(path.outcome, LocalPlanOutcome::rigid_motion_invalid);
  EXPECT_EQ(solver.solves(), solves);  // no equilibrium computed
  const std::uint64_t plan_checks = validator.checks() - checks;
  // extend() keeps what it validated, which stops just short of the wall: the plate's far end
  // at x < 0.6.
  checks = validator.checks();
  const LocalPath prefix = planner.extend(from, to.grasp, to.pose);
  const std::uint64_t extend_checks = validator.checks() - checks;
  EXPECT_EQ(prefix.outcome, LocalPlanOutcome::rigid_motion_invalid);
  EXPECT_LT(prefix.configurations.back().pose.translation.x() + from.shape(0, 7), 0.6);
  EXPECT_GT(prefix.configurations.back().pose.translation.x() + from.shape(0, 7), 0.6 - 0.005);
  // plan() needs the whole motion: the last pose and the middle, where the wall is, are met
  // after a few checks. extend() certifies the 0.22 m of free motion before the wall by
  // bisection from margins instead of checking its 55 poses one by one.
  EXPECT_LE(extend_checks, 20u);
  EXPECT_LE(plan_checks, 3u);
}

TEST_F(LocalPlannerTest, DeformationIntoObstacleFails) {
  BoxWorld world = open_world();
  // A block above the plate that only the bent plate (x3 up to ~0.1) reaches.
  world.obstacles.emplace_back(Eigen::Vector3d(0.1, -1, 0.05), Eigen::Vector3d(0.3, 1, 0.3));
  const BoxWorldValidator validator(plate, world);
  const LocalPlanner planner(plate, solver, validator, options);
  const Configuration from = node({0.399, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0});
  const Configuration to = node({0.25, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0});
  ASSERT_TRUE(validator.is_valid(from));
  EXPECT_EQ(planner.plan(from, to).outcome, LocalPlanOutcome::deformation_invalid);
}

TEST_F(LocalPlannerTest, DetectsSnapThroughAndBranchMismatch) {
  const BoxWorldValidator validator(plate, open_world());
  const LocalPlanner planner(plate, solver, validator, options);
  // Bowed left at theta = 0.5; at theta = 0.7 the left branch is gone, the plate bows right.
  const Configuration left = node({0.3, 0.0, 0.5}, {0, 0, 0}, {0, 0, 0});
  const Configuration right = node({0.3, 0.0, 0.7}, {0, 0, 0}, {0, 0, 0});
  ASSERT_GT(test::ToyShapeSolver::branch_of(left.shape), 0.0);
  ASSERT_LT(test::ToyShapeSolver::branch_of(right.shape), 0.0);
  EXPECT_EQ(planner.plan(left, right).outcome, LocalPlanOutcome::snap_through);
  // Going back, the right branch continues smoothly to theta = 0.5, but that is not `left`.
  EXPECT_EQ(planner.plan(right, left).outcome, LocalPlanOutcome::shape_mismatch);
  // On one branch, the same grasp change is fine.
  const Configuration right_low = node({0.3, 0.0, 0.5}, {0, 0, 0}, {0, 0, 0}, &right.shape);
  EXPECT_EQ(planner.plan(right, right_low).outcome, LocalPlanOutcome::success);
}

// A fold whose jump is smaller than the resolution: with the grasped edges 0.99995 L apart the
// toy's bow is 1.4 mm, so the jump from the left to the right branch at theta = 0.6 moves the
// plate by less than the 4 mm resolution and the shape-change test alone would pass it. The
// reversibility check finds it.
TEST_F(LocalPlannerTest, FoldWithAJumpBelowTheResolutionIsFound) {
  const BoxWorldValidator validator(plate, open_world());
  const LocalPlanner planner(plate, solver, validator, options);
  const double x1 = 0.99995 * plate.length;
  Configuration before, after;
  before.grasp = after.grasp = Grasp{x1, 0.0, test::ToyShapeSolver::kFoldTheta};
  before.shape = solver.shape(before.grasp, 1.0);
  after.shape = solver.shape(after.grasp, -1.0);
  ASSERT_LT(displacement_bound(plate, before, after), options.resolution);
  ASSERT_GT(max_control_point_distance(before.shape, after.shape), options.shape_match_tolerance);
  const Configuration left = node({x1, 0.0, 0.55}, {0, 0, 0}, {0, 0, 0});
  const Configuration right = node({x1, 0.0, 0.65}, {0, 0, 0}, {0, 0, 0});
  ASSERT_GT(test::ToyShapeSolver::branch_of(left.shape), 0.0);
  ASSERT_LT(test::ToyShapeSolver::branch_of(right.shape), 0.0);
  EXPECT_EQ(planner.plan(left, right).outcome, LocalPlanOutcome::snap_through);
}

TEST_F(LocalPlannerTest, InadmissibleGraspOnTheWayFails) {
  const BoxWorldValidator validator(plate, open_world());
  const LocalPlanner planner(plate, solver, validator, options);
  // Both ends keep the chord above the toy's minimum (0.14 m); halfway it is 0.12 m, too tight.
  const Configuration a = node({0.12, 0.10, 0.0}, {0, 0, 0}, {0, 0, 0});
  const Configuration b = node({0.12, -0.10, 0.0}, {0, 0, 0}, {0, 0, 0});
  ASSERT_TRUE(solver.solve(a.grasp).admissible);
  ASSERT_TRUE(solver.solve(b.grasp).admissible);
  EXPECT_EQ(planner.plan(a, b).outcome, LocalPlanOutcome::inadmissible);
}

}  // namespace
}  // namespace fprm
