#include "fprm/planning/flexible_prm.hpp"

#include <gtest/gtest.h>

#include <tbb/global_control.h>
#include <functional>

#include "fprm/geometry/input_error.hpp"
#include "fprm/planning/box_world_validator.hpp"
#include "tests/planning/planner_test_options.hpp"
#include "tests/planning/slot_world.hpp"
#include "tests/planning/toy_shape_solver.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

using test::test_options;

class FlexiblePrmTest : public ::testing::Test {
 protected:
  Plate plate = test::test_plate();
  test::ToyShapeSolver solver{plate};
  BoxWorld world = test::slot_world();
  BoxWorldValidator validator{plate, world};

  static constexpr std::uint64_t kStrategySeeds = 6;

  // The slot world planned with `strategy` for seeds 1 .. kStrategySeeds within 40 basic steps:
  // how many solved, every path checked and every run's stats handed to `check`.
  std::uint64_t solve_slot_world(
      PlannerStrategy strategy,
      const std::function<void(const PlannerStats&, std::uint64_t)>& check) const {
    std::uint64_t solved = 0;
    for (std::uint64_t seed = 1; seed <= kStrategySeeds; ++seed) {
      PlannerOptions options = test_options(seed, world);
      options.strategy = strategy;
      FlexiblePrm planner(plate, solver, validator, options);
      planner.set_query(test::slot_start(), test::slot_goal());
      if (planner.solve(TerminationCondition().with_max_steps(40)) == PlannerStatus::solved) {
        ++solved;
        expect_valid_path(planner);
      }
      check(planner.stats(), seed);
    }
    return solved;
  }

  // The slot world with its hole closed: the goal cannot be reached.
  BoxWorld closed_world() const {
    BoxWorld closed = world;
    closed.obstacles.emplace_back(Eigen::Vector3d(-0.02, -1, -1), Eigen::Vector3d(0.02, 1, 1));
    return closed;
  }

  // Determinism: node for node the same roadmap after `steps` basic steps in `scene`, whatever
  // the thread count (whether or not it is solved by then).
  void expect_same_roadmap_for_one_and_two_threads(const PlannerOptions& options,
                                                   const BoxWorld& scene, std::size_t steps) const {
    const BoxWorldValidator scene_validator(plate, scene);
    std::vector<Configuration> nodes[2];
    std::size_t edges[2] = {0, 0};
    for (int threads : {1, 2}) {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      FlexiblePrm planner(plate, solver, scene_validator, options);
      planner.set_query(test::slot_start(), test::slot_goal());
      planner.solve(TerminationCondition().with_max_steps(steps));
      for (std::size_t i = 0; i < planner.roadmap().node_count(); ++i)
        nodes[threads - 1].push_back(planner.roadmap().node(i).configuration);
      edges[threads - 1] = planner.roadmap().edge_count();
    }
    EXPECT_EQ(edges[0], edges[1]);
    ASSERT_EQ(nodes[0].size(), nodes[1].size());
    ASSERT_GT(nodes[0].size(), 2u);
    for (std::size_t i = 0; i < nodes[0].size(); ++i) {
      ASSERT_TRUE(test::near(nodes[0][i].pose.translation, nodes[1][i].pose.translation, 0.0)) << i;
      ASSERT_TRUE(test::near(nodes[0][i].shape, nodes[1][i].shape, 0.0)) << i;
    }
  }

  // Every property fprm-path promises: ends, density, validity, equilibrium on one branch.
  void expect_valid_path(const FlexiblePrm& planner) const {
    const std::vector<Configuration>& path = planner.path();
    ASSERT_GE(path.size(), 2u);
    EXPECT_TRUE(
        test::near(path.front().pose.translation, test::slot_start().pose.translation, 0.0));
    EXPECT_TRUE(test::near(path.back().pose.translation, test::slot_goal().pose.translation, 0.0));
    EXPECT_EQ(path.back().grasp.theta, test::slot_goal().grasp.theta);
    const double resolution = planner.options().resolution;
    for (std::size_t i = 0; i < path.size(); ++i) {
      ASSERT_TRUE(validator.is_valid(path[i])) << "waypoint " << i;
      const ShapeResult again = solver.solve(path[i].grasp, path[i].shape);
      ASSERT_TRUE(again.admissible) << "waypoint " << i;
      ASSERT_TRUE(test::near(again.shape, path[i].shape, 1e-3 * plate.length)) << "waypoint " << i;
      if (i > 0) {
        ASSERT_LE(displacement_bound(plate, path[i - 1], path[i]), resolution) << "waypoint " << i;
      }
    }
  }
};

TEST_F(FlexiblePrmTest, SolvesSlotWorldForMostSeeds) {
  const std::uint64_t seeds = 10;
  std::uint64_t solved = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    FlexiblePrm planner(plate, solver, validator, test_options(seed, world));
    planner.set_query(test::slot_start(), test::slot_goal());
    const PlannerStatus status = planner.solve(TerminationCondition().with_max_steps(40));
    if (status != PlannerStatus::solved) continue;
    ++solved;
    expect_valid_path(planner);
  }
  EXPECT_GE(solved, 9u) << "of " << seeds << " seeds";
}

TEST_F(FlexiblePrmTest, PaperStrategySolvesSlotWorldWithoutFprmMoves) {
  // The paper's f-PRM alone: sampling, connection to the K nearest, random walks from difficult
  // nodes. It must solve the slot world (its pocket is reached by bending through the hole) for
  // most seeds, and never slide, turn an edge, walk one-handed or skip a plan by the memo.
  const std::uint64_t solved =
      solve_slot_world(PlannerStrategy::paper, [](const PlannerStats& stats, std::uint64_t seed) {
        EXPECT_EQ(stats.slides, 0u) << "seed " << seed;
        EXPECT_EQ(stats.edge_turns, 0u) << "seed " << seed;
        EXPECT_EQ(stats.one_handed_walks, 0u) << "seed " << seed;
        EXPECT_EQ(stats.move_nodes, 0u) << "seed " << seed;
        EXPECT_EQ(stats.local_plans_skipped, 0u) << "seed " << seed;
      });
  EXPECT_GE(solved, 4u) << "of " << kStrategySeeds << " seeds";
}

TEST_F(FlexiblePrmTest, TreesStrategyGrowsOnlyTheQueryTreesAndSolvesSlotWorld) {
  // The start's and goal's components grown toward random targets and each other: every node is
  // in one of the two (no sampled node, no walk), every path valid, and most seeds solve.
  const std::uint64_t solved =
      solve_slot_world(PlannerStrategy::trees, [](const PlannerStats& stats, std::uint64_t seed) {
        EXPECT_EQ(stats.grasps_sampled, 0u) << "seed " << seed;
        EXPECT_EQ(stats.walks, 0u) << "seed " << seed;
        EXPECT_EQ(stats.slides, 0u) << "seed " << seed;
        EXPECT_LE(stats.components, 2u) << "seed " << seed;
        EXPECT_EQ(stats.move_nodes + 2, stats.nodes) << "seed " << seed;
      });
  EXPECT_GE(solved, 4u) << "of " << kStrategySeeds << " seeds";
}

TEST_F(FlexiblePrmTest, TreesStrategyGrowsTheSameRoadmapForOneAndTwoThreads) {
  PlannerOptions options = test_options(4, world);
  options.strategy = PlannerStrategy::trees;
  expect_same_roadmap_for_one_and_two_threads(options, world, 3);
}

std::vector<Configuration> plan_with_threads(const Plate& plate, const ShapeSolver& solver,
                                             const ConfigurationValidator& validator,
                                             const BoxWorld& world, int threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  FlexiblePrm planner(plate, solver, validator, test_options(3, world));
  planner.set_query(test::slot_start(), test::slot_goal());
  EXPECT_EQ(planner.solve(TerminationCondition().with_max_steps(40)), PlannerStatus::solved);
  return planner.path();
}

TEST_F(FlexiblePrmTest, SameSeedSamePathForOneAndTwoThreads) {
  const std::vector<Configuration> one = plan_with_threads(plate, solver, validator, world, 1);
  const std::vector<Configuration> two = plan_with_threads(plate, solver, validator, world, 2);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_FALSE(one.empty());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_TRUE(test::near(one[i].pose.translation, two[i].pose.translation, 0.0)) << i;
    ASSERT_TRUE(test::near(one[i].pose.rotation, two[i].pose.rotation, 0.0)) << i;
    ASSERT_TRUE(test::near(one[i].shape, two[i].shape, 0.0)) << i;
    ASSERT_EQ(one[i].grasp.x1, two[i].grasp.x1) << i;
  }
}

TEST_F(FlexiblePrmTest, PaperStrategyGrowsTheSameRoadmapForOneAndTwoThreads) {
  PlannerOptions options = test_options(2, world);
  options.strategy = PlannerStrategy::paper;
  expect_same_roadmap_for_one_and_two_threads(options, world, 6);
}

TEST_F(FlexiblePrmTest, QueryTreesOfTheDefaultGrowTheSameRoadmapForOneAndTwoThreads) {
  // Without the hole the goal cannot be reached, so every basic step runs every part, the
  // query trees' share included (a few random walks keep it short).
  PlannerOptions options = test_options(2, closed_world());
  options.enhancement_nodes = 10;
  expect_same_roadmap_for_one_and_two_threads(options, closed_world(), 2);
}

TEST_F(FlexiblePrmTest, DefaultStrategyKeepsTheQueryTreesWithinTheirShare) {
  // The trees take rounds while their work is below tree_share of all work: at the end of
  // each of their phases (the last round before another part reports) they have reached it,
  // and tree_share 0 runs none.
  const BoxWorld closed = closed_world();
  const BoxWorldValidator closed_validator(plate, closed);
  for (const double share : {0.0, 0.25, 0.5}) {
    PlannerOptions options = test_options(3, closed);
    options.enhancement_nodes = 10;
    options.tree_share = share;
    FlexiblePrm planner(plate, solver, closed_validator, options);
    planner.set_query(test::slot_start(), test::slot_goal());
    std::vector<PlannerStats> reports;
    planner.solve(TerminationCondition().with_max_steps(3),
                  [&](const PlannerStats& stats) { reports.push_back(stats); });
    const PlannerStats stats = planner.stats();
    if (share == 0.0) {
      EXPECT_EQ(stats.tree_rounds, 0u);
      EXPECT_EQ(stats.tree_work, 0u);
      continue;
    }
    EXPECT_GT(stats.tree_rounds, 0u) << "share " << share;
    std::size_t phases = 0;
    for (std::size_t k = 1; k + 1 < reports.size(); ++k) {
      const bool round_ended = reports[k].tree_rounds > reports[k - 1].tree_rounds;
      if (!round_ended || reports[k + 1].tree_rounds != reports[k].tree_rounds) continue;
      ++phases;
      const double work = double(reports[k].collision_checks + reports[k].equilibria);
      EXPECT_GE(double(reports[k].tree_work), share * work)
          << "share " << share << ", report " << k;
    }
    EXPECT_GE(phases, 2u) << "share " << share;
    EXPECT_LT(double(stats.tree_work), double(stats.collision_checks + stats.equilibria));
  }
}

TEST_F(FlexiblePrmTest, UnreachableGoalExhaustsTheBudget) {
  const BoxWorld closed = closed_world();
  const BoxWorldValidator closed_validator(plate, closed);
  FlexiblePrm planner(plate, solver, closed_validator, test_options(1, closed));
  EXPECT_EQ(planner.solve(TerminationCondition()), PlannerStatus::no_query);
  planner.set_query(test::slot_start(), test::slot_goal());
  EXPECT_EQ(planner.solve(TerminationCondition().with_max_steps(3)),
            PlannerStatus::budget_exhausted);
  EXPECT_TRUE(planner.path().empty());
  const PlannerStats stats = planner.stats();
  EXPECT_EQ(stats.basic_steps, 3u);
  EXPECT_GT(stats.nodes, 2u);
  EXPECT_GT(stats.local_plans, 0u);
  EXPECT_GT(stats.collision_checks, 0u);
  EXPECT_GE(stats.components, 2u);
  const std::size_t nodes = stats.nodes;
  EXPECT_EQ(planner.solve(TerminationCondition().with_max_nodes(nodes)),
            PlannerStatus::budget_exhausted);
  EXPECT_EQ(planner.stats().nodes, nodes);
}

TEST_F(FlexiblePrmTest, BadStartOrGoalIsReportedBeforePlanning) {
  FlexiblePrm planner(plate, solver, validator, test_options(1, world));
  Configuration in_wall = test::slot_start();
  in_wall.pose.translation << -0.1, 0.0, 0.15;  // crosses the wall above the hole
  try {
    planner.set_query(in_wall, test::slot_goal());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "start");
    EXPECT_NE(e.reason().find("collision"), std::string::npos) << e.reason();
  }
  Configuration too_bent = test::slot_goal();
  too_bent.grasp.theta = 1.4;  // beyond the toy's limit
  try {
    planner.set_query(test::slot_start(), too_bent);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "goal");
  }
  Configuration outside = test::slot_goal();
  outside.pose.translation.x() = 0.32;
  try {
    planner.set_query(test::slot_start(), outside);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "goal");
    EXPECT_NE(e.reason().find("workspace"), std::string::npos) << e.reason();
  }
  EXPECT_EQ(planner.stats().nodes, 0u);
}

TEST_F(FlexiblePrmTest, RoadmapServesANewQueryAfterClearQuery) {
  FlexiblePrm planner(plate, solver, validator, test_options(2, world));
  planner.set_query(test::slot_start(), test::slot_goal());
  ASSERT_EQ(planner.solve(TerminationCondition().with_max_steps(40)), PlannerStatus::solved);
  const std::size_t nodes = planner.stats().nodes;
  planner.clear_query();
  EXPECT_TRUE(planner.path().empty());
  Configuration goal = test::slot_goal();
  goal.pose.translation.y() = 0.03;
  planner.set_query(test::slot_start(), goal);
  ASSERT_EQ(planner.solve(TerminationCondition().with_max_steps(40)), PlannerStatus::solved);
  // The start, unchanged, is the old start node; the moved goal is a new one.
  EXPECT_GE(planner.stats().nodes, nodes + 1);
  planner.clear();
  EXPECT_EQ(planner.stats().nodes, 0u);
  EXPECT_EQ(planner.stats().local_plans, 0u);
}

TEST_F(FlexiblePrmTest, RigidBaselineCannotEnterThePocket) {
  PlannerOptions options = test_options(1, world);
  options.rigid = true;
  FlexiblePrm planner(plate, solver, validator, options);
  planner.set_query(test::slot_start(), test::slot_goal());
  EXPECT_EQ(planner.solve(TerminationCondition().with_max_steps(10)),
            PlannerStatus::goal_infeasible);
}

TEST_F(FlexiblePrmTest, RigidBaselineWithoutPocketKeepsTheStartShape) {
  BoxWorld open = world;
  open.obstacles.pop_back();  // the back wall
  const BoxWorldValidator open_validator(plate, open);
  // Off to the side of the hole, so the straight motion hits the wall and the planner must grow.
  Configuration start = test::slot_start();
  start.pose.translation.y() = 0.2;
  for (const PlannerStrategy strategy : {PlannerStrategy::fprm, PlannerStrategy::trees}) {
    PlannerOptions options = test_options(4, open);
    options.rigid = true;
    options.strategy = strategy;
    FlexiblePrm planner(plate, solver, open_validator, options);
    planner.set_query(start, test::slot_goal());
    ASSERT_EQ(planner.solve(TerminationCondition().with_max_steps(40)), PlannerStatus::solved)
        << to_string(strategy);
    for (const Configuration& c : planner.path()) {
      ASSERT_EQ(c.grasp.x1, test::slot_start().grasp.x1) << to_string(strategy);
      ASSERT_EQ(c.grasp.theta, test::slot_start().grasp.theta) << to_string(strategy);
      ASSERT_TRUE(open_validator.is_valid(c));
    }
    EXPECT_TRUE(test::near(planner.path().back().pose.translation,
                           test::slot_goal().pose.translation, 0.0));
  }
}

}  // namespace
}  // namespace fprm
