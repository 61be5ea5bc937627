#include "fprm/planning/roadmap_connector.hpp"

#include <gtest/gtest.h>

#include "fprm/planning/grasp_pose_sampler.hpp"
#include "tests/planning/planner_parts.hpp"

namespace fprm {
namespace {

class RoadmapConnectorTest : public test::PlannerPartsTest {
 protected:
  Roadmap roadmap{ConfigurationMetric(plate.length)};
  EdgeValidator edges{local_planner};
  RoadmapConnector connector{roadmap, edges, options, plate.length};

  // Sampled nodes, ungrouped: nothing connected yet.
  std::vector<std::size_t> add_samples(std::size_t grasps) {
    const GraspPoseSampler sampler(plate, solver, validator, options);
    std::vector<std::size_t> added;
    for (Configuration& c : sampler.sample(0, grasps, start()).configurations)
      added.push_back(roadmap.add_node(std::move(c)));
    return added;
  }
};

TEST_F(RoadmapConnectorTest, EveryEdgeReplaysAndEveryAttemptIsCounted) {
  const std::vector<std::size_t> fresh = add_samples(8);
  ASSERT_GT(fresh.size(), 10u);
  connector.connect_fresh(fresh, TerminationCondition(), 0);
  EXPECT_GT(roadmap.edge_count(), 0u);
  EXPECT_LT(roadmap.component_count(), fresh.size());
  for (const RoadmapEdge& e : roadmap.edges())
    EXPECT_TRUE(edges.plan(roadmap, e.from, e.to).success()) << e.from << " - " << e.to;
  // Each local plan, run or skipped by the memo, is recorded at both of its nodes.
  const EdgeValidator::Counts counts = edges.counts();
  std::size_t attempts = 0;
  for (std::size_t i = 0; i < roadmap.node_count(); ++i) attempts += roadmap.node(i).attempts;
  // The replays above were counted too.
  EXPECT_EQ(attempts, 2 * (counts.plans - roadmap.edge_count() + connector.skipped()));
  EXPECT_EQ(counts.successes, 2 * roadmap.edge_count());
}

TEST_F(RoadmapConnectorTest, CandidatesAreSpacedNodesOfOtherComponentsOnePerComponentFirst) {
  const std::vector<std::size_t> fresh = add_samples(8);
  connector.connect_fresh(fresh, TerminationCondition(), 0);
  const double spacing = planner_tuning::kCandidateSpacing * options.resolution;
  for (const std::size_t v : fresh) {
    const std::vector<std::size_t> candidates = connector.candidates(v);
    EXPECT_LE(candidates.size(), options.neighbors);
    bool repeats_started = false;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const std::size_t u = candidates[i];
      EXPECT_FALSE(roadmap.same_component(u, v)) << v << ": " << u;
      bool repeat = false;
      for (std::size_t k = 0; k < i; ++k) {
        if (!roadmap.same_component(u, candidates[k])) continue;
        repeat = true;
        EXPECT_GE(roadmap.metric().distance(roadmap.node(u).configuration,
                                            roadmap.node(candidates[k]).configuration),
                  spacing)
            << v << ": " << u << " crowds " << candidates[k];
      }
      // The nearest node of each other component comes before any second node of one.
      if (repeat) repeats_started = true;
      EXPECT_FALSE(repeats_started && !repeat) << v << ": " << u << " is a component's first";
    }
  }
}

}  // namespace
}  // namespace fprm
