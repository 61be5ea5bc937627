#include "fprm/planning/plate_move_chains.hpp"

#include <gtest/gtest.h>

#include <array>

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/planning/random_streams.hpp"
#include "tests/planning/planner_parts.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

using PlateMoveChainsTest = test::PlannerPartsTest;

// World position of the second grasped edge, (x1, 0, x3) in the plate frame.
Eigen::Vector3d second_edge_in_world(const Configuration& c) {
  return isometry(c.pose) * Eigen::Vector3d(c.grasp.x1, 0.0, c.grasp.x3);
}

TEST_F(PlateMoveChainsTest, SlidesReplayAndFollowThePlate) {
  const PlateMoveChains moves(context);
  const Configuration origin = start();
  for (std::size_t k = 0; k < kSlideKinds; ++k) {
    const std::vector<Configuration> chain = moves.slide(origin, slide_kind(k), {});
    ASSERT_FALSE(chain.empty()) << "kind " << k;
    expect_replays(origin, {chain, {}});
    // The start is nearly flat along its x1 axis, so both leads move it along that axis, the
    // way slide_kind() says.
    const Eigen::Vector3d x1_axis = rotation_matrix(origin.pose.rotation).col(0);
    const double along = (chain.back().pose.translation - origin.pose.translation).dot(x1_axis);
    EXPECT_GT(along * slide_kind(k).direction, 0.0) << "kind " << k;
  }
  EXPECT_GT(moves.solves(), 0u);
}

TEST_F(PlateMoveChainsTest, EdgeTurnsKeepTheOtherEdgeInPlaceAndTurnBothWays) {
  const PlateMoveChains moves(context);
  const Configuration origin = start();
  std::array<double, PlateMoveChains::kEdgeTurns> turned{};
  for (std::size_t turn = 0; turn < PlateMoveChains::kEdgeTurns; ++turn) {
    const MoveChain move = moves.edge_turn(origin, turn, {});
    ASSERT_FALSE(move.configurations.empty()) << "turn " << turn;
    ASSERT_FALSE(move.slides.empty()) << "turn " << turn;
    expect_replays(origin, move);
    for (const Configuration& c : move.configurations) {
      if (turn < 2)  // the first edge turns: the second stays where it is in the world
        EXPECT_TRUE(test::near(second_edge_in_world(c), second_edge_in_world(origin), 1e-9));
      else  // the second edge turns: the plate frame, at the first, stays put
        EXPECT_TRUE(test::near(c.pose.translation, origin.pose.translation, 1e-9));
    }
    turned[turn] = move.configurations.back().grasp.theta - origin.grasp.theta;
  }
  EXPECT_LT(turned[0] * turned[1], 0.0);
  EXPECT_LT(turned[2] * turned[3], 0.0);
}

TEST_F(PlateMoveChainsTest, OneHandedWalksReplayEndInSlidesAndRepeatForTheSameStream) {
  const PlateMoveChains moves(context);
  const Configuration origin = start();
  std::mt19937_64 engine = random_stream(options.seed, kWalkStream, 0);
  const MoveChain walk = moves.one_handed_walk(origin, engine, {});
  ASSERT_FALSE(walk.configurations.empty());
  expect_replays(origin, walk);
  ASSERT_EQ(walk.slides.size(), kSlideKinds);
  for (const MoveChain::Slide& slide : walk.slides)
    EXPECT_EQ(slide.at, walk.configurations.size() - 1);
  std::mt19937_64 again = random_stream(options.seed, kWalkStream, 0);
  const MoveChain repeated = moves.one_handed_walk(origin, again, {});
  ASSERT_EQ(repeated.configurations.size(), walk.configurations.size());
  EXPECT_TRUE(
      test::near(repeated.configurations.back().shape, walk.configurations.back().shape, 0.0));
}

}  // namespace
}  // namespace fprm
