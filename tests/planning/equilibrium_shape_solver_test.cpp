#include "fprm/planning/equilibrium_shape_solver.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "fprm/planning/box_world_validator.hpp"
#include "fprm/planning/local_planner.hpp"
#include "tests/planning/toy_shape_solver.hpp"

namespace fprm {
namespace {

// A thin spring-steel belt (curvature limit 60 1/m) so that the buckled shapes below stay
// within the elastic limits up to and past the fold.
Plate thin_belt() {
  Plate plate;
  plate.length = 0.5;
  plate.width = 0.06;
  plate.thickness = 2e-4;
  plate.material = *material_preset("spring_steel");
  plate.control_points = 10;
  return plate;
}

// Quasi-static continuation in theta from the cold (buckled-up) solve at theta = 0.
ControlPoints continued(const ShapeSolver& solver, double x1, double theta) {
  ControlPoints shape = solver.solve(Grasp{x1, 0.0, 0.0}).shape;
  for (double t = 0.02; t < theta; t += 0.02) shape = solver.solve(Grasp{x1, 0.0, t}, shape).shape;
  return solver.solve(Grasp{x1, 0.0, theta}, shape).shape;
}

TEST(EquilibriumShapeSolver, AdmissibilityFollowsTheMechanics) {
  const Plate plate = thin_belt();
  const EquilibriumShapeSolver solver(plate);
  const ShapeResult flat = solver.solve(Grasp{0.5, 0.0, 0.0});
  EXPECT_TRUE(flat.admissible);
  EXPECT_LT(flat.shape.row(1).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_FALSE(solver.solve(Grasp{0.6, 0.0, 0.0}).admissible);  // would have to stretch 20 %
  // A U-turn (x1 = 0, x3 = 2L/pi, theta = pi: a half circle of curvature pi/L = 6.3 1/m) is
  // within the thin belt's curvature limit 60 1/m, not within that of a 5 mm plate (2.4 1/m).
  const Grasp u_turn{0.0, 2.0 * 0.5 / std::numbers::pi, std::numbers::pi};
  EXPECT_TRUE(solver.solve(u_turn).admissible);
  Plate thick = plate;
  thick.thickness = 5e-3;
  EXPECT_FALSE(EquilibriumShapeSolver(thick).solve(u_turn).admissible);
  EXPECT_EQ(solver.solves(), 3u);  // the thick plate has its own counter
  // Buckled down, warm-started, stays down: the warm start selects the branch.
  const ShapeResult up = solver.solve(Grasp{0.45, 0.0, 0.0});
  ControlPoints mirrored = up.shape;
  mirrored.row(1) *= -1.0;
  const ShapeResult down = solver.solve(Grasp{0.45, 0.0, 0.0}, mirrored);
  ASSERT_TRUE(up.admissible && down.admissible);
  EXPECT_GT(up.shape(1, 5), 0.05);
  EXPECT_LT(down.shape(1, 5), -0.05);
}

// The continuation overload is one counted solve with the plain warm start's result; a solver
// without a predictor (the toy) falls back to the plain warm start.
TEST(EquilibriumShapeSolver, ContinuationFromTheLastGraspIsThePlainWarmStartsBranch) {
  const Plate plate = thin_belt();
  const EquilibriumShapeSolver solver(plate);
  const Grasp from{0.45, 0.0, 0.3}, to{0.446, 0.0, 0.32};
  const ShapeResult start = solver.solve(from);
  const ShapeResult plain = solver.solve(to, start.shape);
  const ShapeResult continued = solver.solve(to, start.shape, from);
  EXPECT_EQ(solver.solves(), 3u);
  ASSERT_TRUE(start.admissible && plain.admissible && continued.admissible);
  EXPECT_LT((continued.shape - plain.shape).cwiseAbs().maxCoeff(), 1e-7 * plate.length);

  const test::ToyShapeSolver toy(test::test_plate());
  const ShapeResult toy_start = toy.solve(Grasp{0.3, 0.05, 0.2});
  const Grasp next{0.29, 0.05, 0.25};
  EXPECT_EQ(toy.solve(next, toy_start.shape, Grasp{0.3, 0.05, 0.2}).shape,
            toy.solve(next, toy_start.shape).shape);
  EXPECT_EQ(toy.solves(), 3u);
}

TEST(EquilibriumShapeSolver, LocalPlannerDetectsTheRealSnapThrough) {
  const Plate plate = thin_belt();
  const EquilibriumShapeSolver solver(plate);
  BoxWorld open;
  open.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
  const BoxWorldValidator validator(plate, open);
  const LocalPlanner planner(plate, solver, validator,
                             LocalPlannerOptions{0.005, 5e-4, 0.005 / 64});
  // Turning the second edge of an arch buckled upwards: the arch folds near theta = 1.53 and
  // the plate snaps to a shape bowed downwards.
  Configuration before, after, near_fold;
  before.grasp = Grasp{0.45, 0.0, 1.3};
  before.shape = continued(solver, 0.45, 1.3);
  near_fold.grasp = Grasp{0.45, 0.0, 1.5};
  near_fold.shape = continued(solver, 0.45, 1.5);
  after.grasp = Grasp{0.45, 0.0, 1.6};
  after.shape = continued(solver, 0.45, 1.6);
  ASSERT_GT(before.shape(1, 4), 0.05);
  ASSERT_GT(near_fold.shape(1, 4), 0.05);
  ASSERT_LT(after.shape(1, 4), -0.02);  // snapped
  EXPECT_EQ(planner.plan(before, after).outcome, LocalPlanOutcome::snap_through);
  const LocalPath smooth = planner.plan(before, near_fold);
  ASSERT_TRUE(smooth.success()) << to_string(smooth.outcome);
  for (std::size_t i = 1; i < smooth.configurations.size(); ++i)
    EXPECT_LE(displacement_bound(plate, smooth.configurations[i - 1], smooth.configurations[i]),
              0.005);
}

}  // namespace
}  // namespace fprm
