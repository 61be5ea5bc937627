// The OMPL pieces of the bridge on the analytic slot world with the toy solver: states carry
// configurations exactly, distances are fprm's metric, samples are admissible equilibria, and
// the motion validator says what the local planner says.

#include "fprm/bridges/ompl/plate_state_space.hpp"

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include "fprm/bridges/ompl/local_planner_motion_validator.hpp"
#include "fprm/bridges/ompl/plate_problem.hpp"
#include "fprm/planning/box_world_validator.hpp"
#include "tests/planning/slot_world.hpp"
#include "tests/planning/toy_shape_solver.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

namespace ob = ompl::base;
using ompl_bridge::PlateStateSpace;

PlannerOptions slot_options(const Plate& plate, const BoxWorld& world) {
  PlannerOptions options;
  options.workspace = world.workspace;
  options.seed = 7;
  return resolved(options, plate);
}

class PlateStateSpaceTest : public ::testing::Test {
 protected:
  const PlateStateSpace& space() const { return *si->getStateSpace()->as<PlateStateSpace>(); }

  Configuration solved(Configuration c) const {
    c.shape = solver.solve(c.grasp).shape;
    return c;
  }

  Plate plate = test::test_plate();
  test::ToyShapeSolver solver{plate};
  BoxWorld world = test::slot_world();
  BoxWorldValidator validator{plate, world};
  PlannerOptions options = slot_options(plate, world);
  LocalPlanner local_planner{plate, solver, validator, local_planner_options(options)};
  ob::SpaceInformationPtr si =
      ompl_bridge::make_space_information(plate, solver, validator, local_planner, options);
};

TEST_F(PlateStateSpaceTest, StatesHoldConfigurationsAndShapes) {
  Configuration c = solved(test::slot_start());
  c.pose.rotation << 0.3, -0.2, 0.5;
  ob::ScopedState<> state(si), copy(si);
  space().set_configuration(state.get(), c, true);
  const Configuration back = space().configuration(state.get());
  EXPECT_TRUE(test::near(back.pose.translation, c.pose.translation, 1e-15));
  EXPECT_TRUE(test::near(back.pose.rotation, c.pose.rotation, 1e-12));
  EXPECT_EQ(back.grasp.theta, c.grasp.theta);
  EXPECT_EQ(back.shape, c.shape);
  si->copyState(copy.get(), state.get());
  EXPECT_TRUE(si->equalStates(copy.get(), state.get()));
  EXPECT_EQ(space().configuration(copy.get()).shape, c.shape);
}

TEST_F(PlateStateSpaceTest, DistanceIsTheConfigurationMetric) {
  ob::ScopedState<> a(si), b(si);
  const ConfigurationMetric metric(plate.length);
  auto sampler = si->allocStateSampler();
  for (int i = 0; i < 20; ++i) {
    sampler->sampleUniform(a.get());
    sampler->sampleUniform(b.get());
    const double expected =
        metric.distance(space().configuration(a.get()), space().configuration(b.get()));
    EXPECT_NEAR(si->distance(a.get(), b.get()), expected, 1e-12 * (1.0 + expected));
    EXPECT_LE(si->distance(a.get(), b.get()), space().getMaximumExtent());
  }
}

TEST_F(PlateStateSpaceTest, UniformSamplesAreAdmissibleEquilibriaInTheBounds) {
  auto sampler = si->allocStateSampler();
  ob::ScopedState<> state(si);
  for (int i = 0; i < 50; ++i) {
    sampler->sampleUniform(state.get());
    const auto* s = state->as<PlateStateSpace::StateType>();
    ASSERT_TRUE(s->admissible);
    ASSERT_TRUE(si->satisfiesBounds(state.get()));
    const Configuration c = space().configuration(state.get());
    EXPECT_TRUE(test::near(solver.solve(c.grasp).shape, c.shape, 1e-12));
  }
}

TEST_F(PlateStateSpaceTest, NearSamplesStayOnTheBranchOfTheirCenter) {
  // The right (-1) branch of the toy solver is reached only by warm starts: cold solves and the
  // left branch's fold at kFoldTheta lead to the left one for small angles.
  Configuration center = test::slot_start();
  center.shape = solver.shape(center.grasp, -1.0);
  ob::ScopedState<> near(si), state(si);
  space().set_configuration(near.get(), center, true);
  auto sampler = si->allocStateSampler();
  for (int i = 0; i < 20; ++i) {
    sampler->sampleUniformNear(state.get(), near.get(), 0.01);
    EXPECT_LE(si->distance(state.get(), near.get()), 0.01 * std::sqrt(9.0));
    EXPECT_EQ(test::ToyShapeSolver::branch_of(state->as<PlateStateSpace::StateType>()->shape),
              -1.0);
  }
}

TEST_F(PlateStateSpaceTest, InadmissibleStatesAreInvalid) {
  Configuration c = solved(test::slot_start());
  ob::ScopedState<> state(si);
  space().set_configuration(state.get(), c, true);
  EXPECT_TRUE(si->isValid(state.get()));
  space().set_configuration(state.get(), c, false);
  EXPECT_FALSE(si->isValid(state.get()));
  c.pose.translation.x() = 0.0;  // inside the wall
  space().set_configuration(state.get(), c, true);
  EXPECT_FALSE(si->isValid(state.get()));
}

TEST_F(PlateStateSpaceTest, MotionValidatorSaysWhatTheLocalPlannerSays) {
  auto sampler = si->allocStateSampler();
  ob::ScopedState<> a(si), b(si), last(si);
  int valid = 0, invalid = 0;
  for (int i = 0; i < 40; ++i) {
    sampler->sampleUniform(a.get());
    if (!si->isValid(a.get())) continue;
    // Half the pairs nearby (often valid), half across the world (often blocked).
    if (i % 2)
      sampler->sampleUniformNear(b.get(), a.get(), 0.05);
    else
      sampler->sampleUniform(b.get());
    const Configuration from = space().configuration(a.get());
    const Configuration to = space().configuration(b.get());
    const bool expected = si->isValid(b.get()) && local_planner.plan(from, to).success();
    EXPECT_EQ(si->checkMotion(a.get(), b.get()), expected) << "pair " << i;
    std::pair<ob::State*, double> last_valid(last.get(), 0.0);
    EXPECT_EQ(si->getMotionValidator()->checkMotion(a.get(), b.get(), last_valid), expected);
    ++(expected ? valid : invalid);
    if (!expected && last_valid.second > 0.0) {
      // The partial motion it reports is itself a valid motion from `from`.
      EXPECT_TRUE(local_planner.plan(from, space().configuration(last.get())).success());
      EXPECT_LE(last_valid.second, 1.0);
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(invalid, 0);
}

}  // namespace
}  // namespace fprm
