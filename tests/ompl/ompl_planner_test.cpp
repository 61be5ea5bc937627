// OMPL planners through the bridge on the analytic slot world with the toy solver: RRTConnect
// solves it for most seeds within a budget of motion checks, and every path, whichever planner
// found it, has what an fprm path promises.

#include "fprm/bridges/ompl/ompl_planner.hpp"

#include <gtest/gtest.h>

#include <ompl/util/Console.h>
#include <optional>
#include <stdexcept>
#if FPRM_TEST_SANITIZED
#include <sanitizer/lsan_interface.h>
#endif

#include "fprm/bridges/ompl/planner_names.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/planning/box_world_validator.hpp"
#include "tests/planning/slot_world.hpp"
#include "tests/planning/toy_shape_solver.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

using ompl_bridge::OmplPlanner;

class OmplPlannerTest : public ::testing::Test {
 protected:
  OmplPlannerTest() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }

  PlannerOptions options(std::uint64_t seed) const {
    PlannerOptions o;
    o.seed = seed;
    o.workspace = world.workspace;
    return o;
  }

  // Ends, density, validity and equilibrium on one branch, as FlexiblePrm's paths.
  void expect_valid_path(const OmplPlanner& planner) const {
    const std::vector<Configuration>& path = planner.path();
    ASSERT_GE(path.size(), 2u);
    EXPECT_TRUE(test::near(path.front().pose.translation, test::slot_start().pose.translation, 0));
    EXPECT_TRUE(test::near(path.back().pose.translation, test::slot_goal().pose.translation, 0));
    EXPECT_EQ(path.back().grasp.theta, test::slot_goal().grasp.theta);
    for (std::size_t i = 0; i < path.size(); ++i) {
      ASSERT_TRUE(validator.is_valid(path[i])) << "waypoint " << i;
      const ShapeResult again = solver.solve(path[i].grasp, path[i].shape);
      ASSERT_TRUE(again.admissible) << "waypoint " << i;
      ASSERT_TRUE(test::near(again.shape, path[i].shape, 1e-3 * plate.length)) << "waypoint " << i;
      if (i > 0) {
        ASSERT_LE(displacement_bound(plate, path[i - 1], path[i]), planner.options().resolution)
            << "waypoint " << i;
      }
    }
  }

  Plate plate = test::test_plate();
  test::ToyShapeSolver solver{plate};
  BoxWorld world = test::slot_world();
  BoxWorldValidator validator{plate, world};
};

TEST_F(OmplPlannerTest, RrtConnectSolvesSlotWorldForMostSeeds) {
  const std::uint64_t seeds = 6;
  std::uint64_t solved = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    OmplPlanner planner(plate, solver, validator, options(seed), "RRTConnect");
    planner.set_query(test::slot_start(), test::slot_goal());
    if (planner.solve(TerminationCondition().with_max_steps(4000)) != PlannerStatus::solved)
      continue;
    ++solved;
    expect_valid_path(planner);
    EXPECT_GE(planner.stats().solution_states, 2u);
    EXPECT_GT(planner.stats().equilibria, 0u);
  }
  EXPECT_GE(solved, 5u) << "of " << seeds << " seeds";
}

#if FPRM_TEST_SANITIZED
// OMPL 1.5's LazyPRM::solve leaks the states it clones (docs/testing.md, "Sanitizers"; LazyPRMstar
// inherits it). Under LeakSanitizer what those two planners allocate while solving is not
// leak-checked; every other planner's run is.
bool leaks_inside_ompl(const std::string& planner) {
  return planner == "LazyPRM" || planner == "LazyPRMstar";
}
#endif

TEST_F(OmplPlannerTest, EveryPlannerRunsAndItsPathsAreValid) {
  for (const std::string& name : ompl_bridge::planner_names()) {
    SCOPED_TRACE(name);
    OmplPlanner planner(plate, solver, validator, options(2), name);
    planner.set_query(test::slot_start(), test::slot_goal());
#if FPRM_TEST_SANITIZED
    std::optional<__lsan::ScopedDisabler> known_ompl_leak;
    if (leaks_inside_ompl(name)) known_ompl_leak.emplace();
#endif
    const PlannerStatus status = planner.solve(TerminationCondition().with_max_steps(300));
#if FPRM_TEST_SANITIZED
    known_ompl_leak.reset();
#endif
    EXPECT_TRUE(status == PlannerStatus::solved || status == PlannerStatus::budget_exhausted);
    EXPECT_GT(planner.stats().motions_checked, 0u);
    if (status == PlannerStatus::solved) expect_valid_path(planner);
  }
}

TEST_F(OmplPlannerTest, RefusesUnknownPlannersAndBadQueries) {
  EXPECT_THROW(OmplPlanner(plate, solver, validator, options(1), "NoSuchPlanner"),
               std::invalid_argument);
  OmplPlanner planner(plate, solver, validator, options(1), "RRTConnect");
  EXPECT_EQ(planner.solve(TerminationCondition().with_max_steps(10)), PlannerStatus::no_query);
  Configuration inside_wall = test::slot_start();
  inside_wall.pose.translation.x() = 0.0;
  EXPECT_THROW(planner.set_query(inside_wall, test::slot_goal()), InputError);
}

// A parameter given is what the planner runs with; the others keep OMPL's defaults, derived
// from the space at setup (RRTConnect's range: 0.2 of the space's extent).
TEST_F(OmplPlannerTest, PlannerParametersAreSetAndReported) {
  OmplPlanner with_default(plate, solver, validator, options(1), "RRTConnect");
  with_default.set_query(test::slot_start(), test::slot_goal());
  const double default_range = std::stod(with_default.planner_settings().at("range"));
  EXPECT_GT(default_range, 0.0);
  OmplPlanner with_range(plate, solver, validator, options(1), "RRTConnect",
                         {{"range", "0.0123"}, {"intermediate_states", "0"}});
  with_range.set_query(test::slot_start(), test::slot_goal());
  EXPECT_EQ(std::stod(with_range.planner_settings().at("range")), 0.0123);
  EXPECT_EQ(with_range.planner_settings().size(), with_default.planner_settings().size());
}

TEST(OmplPlannerParameters, ErrorsNameTheParameterWithoutAScene) {
  EXPECT_EQ(ompl_bridge::planner_parameters_error("RRTConnect", {{"range", "0.1"}}), "");
  EXPECT_EQ(ompl_bridge::planner_parameters_error("PRM", {}), "");
  EXPECT_NE(ompl_bridge::planner_parameters_error("PRM", {{"range", "0.1"}}).find("'range'"),
            std::string::npos);
  EXPECT_NE(ompl_bridge::planner_parameters_error("KPIECE1", {{"goal_bias", "x"}}).find("'x'"),
            std::string::npos);
}

TEST_F(OmplPlannerTest, UnknownParametersAndRefusedValuesThrowNamingThem) {
  try {
    OmplPlanner(plate, solver, validator, options(1), "RRTConnect", {{"rnge", "0.1"}});
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("'rnge'"), std::string::npos) << what;
    EXPECT_NE(what.find("range"), std::string::npos) << what;  // the known ones are listed
  }
  try {
    OmplPlanner(plate, solver, validator, options(1), "PRM", {{"max_nearest_neighbors", "many"}});
    ADD_FAILURE() << "a value that is not a number was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'many'"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace fprm
