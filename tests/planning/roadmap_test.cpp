#include "fprm/planning/roadmap.hpp"

#include <gtest/gtest.h>

namespace fprm {
namespace {

Configuration at(double x) {
  Configuration c;
  c.pose.translation << x, 0.0, 0.0;
  return c;
}

TEST(Roadmap, ComponentsMergeIncrementally) {
  Roadmap roadmap{ConfigurationMetric(1.0)};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(roadmap.add_node(at(i)), std::size_t(i));
  EXPECT_EQ(roadmap.component_count(), 6u);
  roadmap.add_edge(0, 1);
  roadmap.add_edge(2, 3);
  EXPECT_EQ(roadmap.component_count(), 4u);
  EXPECT_TRUE(roadmap.same_component(1, 0));
  EXPECT_FALSE(roadmap.same_component(1, 2));
  roadmap.add_edge(3, 1);
  roadmap.add_edge(2, 0);  // a cycle: no merge
  EXPECT_EQ(roadmap.component_count(), 3u);
  EXPECT_TRUE(roadmap.same_component(0, 3));
  EXPECT_FALSE(roadmap.same_component(0, 4));
  EXPECT_EQ(roadmap.edge_count(), 4u);
}

TEST(Roadmap, ShortestPathPrefersShortEdgesAndKeepsDirection) {
  Roadmap roadmap{ConfigurationMetric(1.0)};
  for (const double x : {0.0, 1.0, 2.0, 10.0}) roadmap.add_node(at(x));
  roadmap.add_edge(0, 3);  // 10 m
  roadmap.add_edge(3, 2);  // 8 m
  roadmap.add_edge(1, 0);  // 1 m, validated from 1 to 0
  roadmap.add_edge(1, 2);  // 1 m
  const auto path = roadmap.shortest_path(0, 2);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 2u);
  EXPECT_EQ((*path)[0].from, 1u);  // travelled 0 -> 1 against its validation direction
  EXPECT_EQ((*path)[0].to, 0u);
  EXPECT_EQ((*path)[1].to, 2u);
  roadmap.add_node(at(5.0));
  EXPECT_FALSE(roadmap.shortest_path(0, 4));
}

TEST(Roadmap, NearestExcludesAndTriedPairsAreUnordered) {
  Roadmap roadmap{ConfigurationMetric(1.0)};
  for (int i = 0; i < 10; ++i) roadmap.add_node(at(i));
  const std::vector<std::size_t> near = roadmap.nearest(at(4.2), 3, 4);
  EXPECT_EQ(near, (std::vector<std::size_t>{5, 3, 6}));
  EXPECT_TRUE(roadmap.mark_tried(2, 7));
  EXPECT_FALSE(roadmap.mark_tried(7, 2));
  roadmap.record_attempt(2, 7, false);
  roadmap.record_attempt(2, 3, true);
  EXPECT_EQ(roadmap.node(2).attempts, 2u);
  EXPECT_EQ(roadmap.node(2).failures, 1u);
  roadmap.clear();
  EXPECT_EQ(roadmap.node_count(), 0u);
  EXPECT_TRUE(roadmap.mark_tried(2, 7));
}

TEST(Roadmap, ARestoredNodeKeepsItsCountersAndIsFoundLikeAnyOther) {
  Roadmap built{ConfigurationMetric(1.0)}, restored{ConfigurationMetric(1.0)};
  for (int i = 0; i < 5; ++i) built.add_node(at(i));
  built.record_attempt(1, 2, false);
  built.record_attempt(1, 3, true);
  built.add_edge(1, 3);
  // Restoring = the nodes with their counters in order, then the edges in order.
  for (std::size_t i = 0; i < built.node_count(); ++i) restored.add_node(built.node(i));
  for (const RoadmapEdge& edge : built.edges()) restored.add_edge(edge.from, edge.to);
  EXPECT_EQ(restored.node(1).attempts, 2u);
  EXPECT_EQ(restored.node(1).failures, 1u);
  EXPECT_EQ(restored.node(2).failures, 1u);
  EXPECT_EQ(restored.node(0).attempts, 0u);
  EXPECT_EQ(restored.component_count(), built.component_count());
  EXPECT_TRUE(restored.same_component(1, 3));
  EXPECT_EQ(restored.nearest(at(2.2), 3), built.nearest(at(2.2), 3));
  EXPECT_EQ(restored.edges().front().length, built.edges().front().length);
}

}  // namespace
}  // namespace fprm
