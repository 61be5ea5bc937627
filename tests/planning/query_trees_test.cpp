#include "fprm/planning/query_trees.hpp"

#include <gtest/gtest.h>

#include "fprm/planning/random_streams.hpp"
#include "tests/planning/planner_parts.hpp"

namespace fprm {
namespace {

class QueryTreesTest : public test::PlannerPartsTest {
 protected:
  ConfigurationMetric metric{plate.length};

  // A bent start (the slot scene's start is straight, where the elastica is not fitted).
  Configuration bent() const {
    Configuration c = start();
    c.grasp = Grasp{0.9 * plate.length, 0.05, 0.4};
    c.shape = solver.solve(c.grasp).shape;
    return c;
  }

  // A plate bent into an arc: no end force, so a change of moment alone turns the end by up to
  // sqrt 3 steps.
  Configuration arc() const {
    const double turn = 1.0;
    Configuration c = start();
    c.grasp = Grasp{plate.length * std::sin(turn) / turn,
                    plate.length * (1.0 - std::cos(turn)) / turn, turn};
    c.shape = solver.solve(c.grasp).shape;
    return c;
  }
};

TEST_F(QueryTreesTest, WrenchStepsGoWhereTheChangedWrenchLeads) {
  // Whole wrench steps end at the grasp of the elastica integrated from the fitted wrench changed
  // by the round's draw, halved while too long, not on the line toward the target's grasp: from a
  // compressed bent plate and from an arc, where some draws are halved.
  options.tree_steps = TreeSteps::wrench;
  const QueryTrees trees(context);
  const WrenchStep wrench(plate, trees.range());
  int whole = 0, whole_halved = 0;
  for (const Configuration& from : {bent(), arc()}) {
    const std::optional<StartWrench> start = wrench.fit(from.grasp, from.shape);
    ASSERT_TRUE(start);
    for (std::uint64_t round = 0; round < 40; ++round) {
      std::mt19937_64 engine = random_stream(3, kTreeTargetStream, round);
      const Configuration target = trees.target(engine);
      std::mt19937_64 copy = engine;
      Eigen::Vector3d draw;
      for (int i = 0; i < 3; ++i) draw[i] = uniform(copy, -1.0, 1.0);
      Grasp aim = wrench.aim(*start, draw);
      int halvings = 0;
      for (;
           halvings < 6 && metric.distance(from, Configuration{aim, from.pose, {}}) > trees.range();
           ++halvings) {
        draw *= 0.5;
        aim = wrench.aim(*start, draw);
      }
      const std::optional<Configuration> reached = trees.explore(from, target, engine, metric);
      if (!reached) continue;
      const Grasp& g = reached->grasp;
      if (std::abs(g.x1 - aim.x1) + std::abs(g.x3 - aim.x3) + std::abs(g.theta - aim.theta) >=
          1e-12)
        continue;
      ++whole;
      whole_halved += halvings > 0;
    }
  }
  EXPECT_GE(whole, 20) << "of 80 rounds";
  EXPECT_GE(whole_halved, 2) << "of 80 rounds";
}

TEST_F(QueryTreesTest, StepsMoveTheGraspAtMostAStep) {
  // From the arc as well as the compressed plate: some draws must be longer than a step before
  // they are halved.
  int too_long = 0;
  for (const Configuration& from : {bent(), arc()}) {
    const QueryTrees trees(context);
    const WrenchStep wrench(plate, trees.range());
    const std::optional<StartWrench> start = wrench.fit(from.grasp, from.shape);
    ASSERT_TRUE(start);
    for (std::uint64_t round = 0; round < 40; ++round) {
      std::mt19937_64 engine = random_stream(5, kTreeTargetStream, round);
      trees.target(engine);
      Eigen::Vector3d draw;
      for (int i = 0; i < 3; ++i) draw[i] = uniform(engine, -1.0, 1.0);
      too_long += metric.distance(from, Configuration{wrench.aim(*start, draw), from.pose, {}}) >
                  trees.range();
    }
  }
  EXPECT_GE(too_long, 4);
  for (const TreeSteps steps : {TreeSteps::wrench, TreeSteps::straight}) {
    options.tree_steps = steps;
    const QueryTrees trees(context);
    for (const Configuration& from : {bent(), arc()})
      for (std::uint64_t round = 0; round < 40; ++round) {
        std::mt19937_64 engine = random_stream(5, kTreeTargetStream, round);
        const Configuration target = trees.target(engine);
        const std::optional<Configuration> reached = trees.explore(from, target, engine, metric);
        if (!reached) continue;
        EXPECT_LE(metric.distance(from, Configuration{reached->grasp, from.pose, {}}),
                  trees.range() * (1.0 + 1e-12))
            << to_string(steps) << " round " << round;
      }
  }
}

TEST_F(QueryTreesTest, StraightStepsStayOnTheLineTowardTheTarget) {
  options.tree_steps = TreeSteps::straight;
  const QueryTrees trees(context);
  const Configuration from = bent();
  std::mt19937_64 engine = random_stream(9, kTreeTargetStream, 0);
  const Configuration target = trees.target(engine);
  const std::optional<Configuration> reached = trees.explore(from, target, engine, metric);
  ASSERT_TRUE(reached);
  // theta moves in proportion to x1 along the straight grasp line.
  const double s = (reached->grasp.x1 - from.grasp.x1) / (target.grasp.x1 - from.grasp.x1);
  EXPECT_NEAR(reached->grasp.theta, from.grasp.theta + s * (target.grasp.theta - from.grasp.theta),
              1e-9);
}

}  // namespace
}  // namespace fprm
