#include "fprm/planning/random_walk.hpp"

#include <gtest/gtest.h>

#include "fprm/planning/random_streams.hpp"
#include "tests/planning/planner_parts.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

using RandomWalkTest = test::PlannerPartsTest;

TEST_F(RandomWalkTest, WalksReplayAndRepeatForTheSameStream) {
  const RandomWalk walker(context);
  const Configuration origin = start();
  std::size_t moved = 0;
  for (std::uint64_t index = 0; index < 4; ++index) {
    std::mt19937_64 engine = random_stream(options.seed, kWalkStream, index);
    const MoveChain walk = walker.walk(origin, engine, {});
    EXPECT_TRUE(walk.slides.empty());
    EXPECT_LE(walk.configurations.size(), options.max_reflections + 1);
    expect_replays(origin, walk);
    moved += !walk.configurations.empty();
    std::mt19937_64 again = random_stream(options.seed, kWalkStream, index);
    const MoveChain repeated = walker.walk(origin, again, {});
    ASSERT_EQ(repeated.configurations.size(), walk.configurations.size());
    for (std::size_t i = 0; i < walk.configurations.size(); ++i)
      EXPECT_TRUE(test::near(repeated.configurations[i].pose.translation,
                             walk.configurations[i].pose.translation, 0.0));
  }
  EXPECT_GT(moved, 0u);
  EXPECT_EQ(walker.legs(), 2 * 4 * (options.max_reflections + 1));
}

TEST_F(RandomWalkTest, RigidBaselineKeepsTheGraspAndShape) {
  options.rigid = true;
  const RandomWalk walker(context);
  const Configuration origin = start();
  std::mt19937_64 engine = random_stream(options.seed, kWalkStream, 0);
  const MoveChain walk = walker.walk(origin, engine, {});
  ASSERT_FALSE(walk.configurations.empty());
  for (const Configuration& c : walk.configurations) {
    EXPECT_EQ(c.grasp.x1, origin.grasp.x1);
    EXPECT_EQ(c.grasp.theta, origin.grasp.theta);
    EXPECT_TRUE(test::near(c.shape, origin.shape, 1e-12));
  }
}

}  // namespace
}  // namespace fprm
