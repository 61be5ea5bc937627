#pragma once
// The slot world of slot_world.hpp with the toy solver, resolved planner options and a local
// planner, for tests of the planner's parts (sampler, connector, moves).

#include <gtest/gtest.h>

#include "fprm/planning/box_world_validator.hpp"
#include "fprm/planning/local_planner.hpp"
#include "fprm/planning/move_chain.hpp"
#include "fprm/planning/planner_options.hpp"
#include "tests/planning/planner_test_options.hpp"
#include "tests/planning/slot_world.hpp"
#include "tests/planning/toy_shape_solver.hpp"

namespace fprm::test {

class PlannerPartsTest : public ::testing::Test {
 protected:
  Plate plate = test_plate();
  ToyShapeSolver solver{plate};
  BoxWorld world = slot_world();
  BoxWorldValidator validator{plate, world};
  PlannerOptions options = resolved(test_options(7, world), plate);
  LocalPlanner local_planner{plate, solver, validator, local_planner_options(options)};
  MoveContext context{plate, local_planner, options};

  // The slot scene's start with its equilibrium shape.
  Configuration start() const {
    Configuration c = slot_start();
    c.shape = solver.solve(c.grasp).shape;
    return c;
  }

  // What the planner relies on when it adds a move to the roadmap: every configuration of the
  // chain (and of each slide off it) is reached from the one before by a local plan that
  // succeeds, so the roadmap's edges replay when a path is built.
  void expect_replays(const Configuration& origin, const MoveChain& move) const {
    const auto expect_chain = [&](const Configuration& from,
                                  const std::vector<Configuration>& chain) {
      const Configuration* previous = &from;
      for (std::size_t i = 0; i < chain.size(); ++i) {
        EXPECT_TRUE(local_planner.plan(*previous, chain[i]).success()) << "configuration " << i;
        previous = &chain[i];
      }
    };
    expect_chain(origin, move.configurations);
    for (const MoveChain::Slide& slide : move.slides) {
      ASSERT_LT(slide.at, move.configurations.size());
      expect_chain(move.configurations[slide.at], slide.configurations);
    }
  }
};

}  // namespace fprm::test
