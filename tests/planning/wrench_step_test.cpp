#include "fprm/planning/wrench_step.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fprm/mechanics/equilibrium.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

// The grasp of the plate bent into a circular arc turning by `turn` rad (no end force).
Grasp arc_grasp(double length, double turn) {
  return {length * std::sin(turn) / turn, length * (1.0 - std::cos(turn)) / turn, turn};
}

class WrenchStepTest : public ::testing::Test {
 protected:
  Plate plate = test::spring_steel_belt();
  EquilibriumSolver solver{plate};
  double length = 0.05;  // m, the trees' step on the generated scenes' belt
  WrenchStep step{plate, length};

  ControlPoints shape_of(const Grasp& grasp) const {
    const Equilibrium e = solver.solve(grasp);
    EXPECT_TRUE(e.converged && e.stable);
    return e.control_points;
  }
};

TEST_F(WrenchStepTest, ScalesComeFromTheStepAndThePlate) {
  const double L = plate.length;
  EXPECT_DOUBLE_EQ(step.curvature_scale(), length / (L * L));
  EXPECT_DOUBLE_EQ(step.force_scale(), 3.0 * plate.bending_stiffness() * length / (L * L * L));
}

TEST_F(WrenchStepTest, NoChangeAimsAtTheGraspItself) {
  // The elastica fitted to an equilibrium of the Bézier model ends where it is grasped, to the
  // Bézier model's accuracy against the exact one (about 1e-4 L at 16 points).
  for (const Grasp grasp : {arc_grasp(plate.length, 1.0), Grasp{0.8 * plate.length, 0.05, 0.3},
                            Grasp{0.6 * plate.length, -0.02, -0.8}}) {
    const std::optional<StartWrench> start = step.fit(grasp, shape_of(grasp));
    ASSERT_TRUE(start);
    const Grasp aim = step.aim(*start, Eigen::Vector3d::Zero());
    EXPECT_NEAR(aim.x1, grasp.x1, 1e-4 * plate.length);
    EXPECT_NEAR(aim.x3, grasp.x3, 1e-4 * plate.length);
    EXPECT_NEAR(aim.theta, grasp.theta, 1e-3);
  }
}

TEST_F(WrenchStepTest, TheFlatPlateAtFullExtensionIsFittedWithoutWrench) {
  // The planner's flat starts: no moment and no force, so a draw bends the plate from rest.
  const Grasp flat{plate.length, 0.0, 0.0};
  const std::optional<StartWrench> start = step.fit(flat, shape_of(flat));
  ASSERT_TRUE(start);
  EXPECT_NEAR(start->curvature, 0.0, 1e-9 / plate.length);
  EXPECT_NEAR(start->force.norm(), 0.0, 1e-9 * step.force_scale());
}

TEST_F(WrenchStepTest, AChangeOfMomentAloneBendsAnArcIntoAnotherArc) {
  // An arc carries no end force, so changing only the start curvature keeps it an arc, whose
  // turn grows by the change times L.
  const double turn = 0.8;
  const Grasp grasp = arc_grasp(plate.length, turn);
  const std::optional<StartWrench> start = step.fit(grasp, shape_of(grasp));
  ASSERT_TRUE(start);
  for (const double draw : {1.0, -0.5}) {
    const Grasp aim = step.aim(*start, Eigen::Vector3d(draw, 0.0, 0.0));
    const double expected_turn =
        turn + std::sqrt(3.0) * draw * step.curvature_scale() * plate.length;
    const Grasp expected = arc_grasp(plate.length, expected_turn);
    EXPECT_NEAR(aim.theta, expected.theta, 1e-3) << draw;
    EXPECT_NEAR(aim.x1, expected.x1, 2e-4 * plate.length) << draw;
    EXPECT_NEAR(aim.x3, expected.x3, 2e-4 * plate.length) << draw;
  }
}

TEST_F(WrenchStepTest, AChangeOfForceMovesTheEndByAboutTheStep) {
  // A transverse force at an unchanged start moment deflects the arc's end: by F L^3 / (6 B)
  // for a straight plate, so by about half the step at the largest draw.
  const Grasp grasp = arc_grasp(plate.length, 0.3);
  const std::optional<StartWrench> start = step.fit(grasp, shape_of(grasp));
  ASSERT_TRUE(start);
  const Grasp aim = step.aim(*start, Eigen::Vector3d(0.0, 0.0, 1.0));
  const double moved = std::hypot(aim.x1 - grasp.x1, aim.x3 - grasp.x3);
  EXPECT_GT(moved, 0.25 * length);
  EXPECT_LT(moved, 2.0 * length);
}

}  // namespace
}  // namespace fprm
