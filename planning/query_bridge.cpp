#include "fprm/planning/query_bridge.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>

namespace fprm {

std::array<std::vector<std::size_t>, 2> query_component_nodes(const Roadmap& roadmap,
                                                              std::size_t start, std::size_t goal,
                                                              std::size_t first) {
  std::array<std::vector<std::size_t>, 2> sides;
  for (std::size_t i = first; i < roadmap.node_count(); ++i) {
    if (roadmap.same_component(i, goal)) sides[0].push_back(i);
    if (roadmap.same_component(i, start)) sides[1].push_back(i);
  }
  return sides;
}

void QueryBridge::bridge(std::size_t start, std::size_t goal,
                         const TerminationCondition& condition) {
  // The query's two components grow toward each other (slides, one-handed walks), but their
  // nodes' K candidates are mostly the many small components of free-space samples. So nodes
  // each component gained since the last bridge, evenly spaced, try the nearest nodes of the
  // other query component directly, as RRT-Connect joins its two trees.
  const std::array<std::vector<std::size_t>, 2> gained =
      query_component_nodes(roadmap_, start, goal, offered_);
  offered_ = roadmap_.node_count();
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t other = side == 0 ? start : goal;
    const std::size_t count = std::min(gained[side].size(), planner_tuning::kBridgeNodes);
    for (std::size_t k = 1; k <= count; ++k) {
      const std::size_t v = gained[side][gained[side].size() * k / count - 1];
      for (const std::size_t u : connector_.nearest_matching(
               v, planner_tuning::kBridgeCandidates,
               [&](std::size_t w) { return roadmap_.same_component(w, other); }))
        if (roadmap_.mark_tried(u, v)) pairs.emplace_back(v, u);
    }
  }
  const std::size_t wave_size = planner_tuning::kConnectionWave;
  for (std::size_t begin = 0;
       begin < pairs.size() && !roadmap_.same_component(start, goal) && !condition.out_of_time();
       begin += wave_size) {
    const std::size_t end = std::min(pairs.size(), begin + wave_size);
    std::vector<LocalPlanOutcome> outcome(end - begin);
    tbb::parallel_for(begin, end, [&](std::size_t i) {
      outcome[i - begin] =
          edges_.plan(roadmap_, pairs[i].first, pairs[i].second, &condition).outcome;
    });
    for (std::size_t i = begin; i < end; ++i) {
      // A plan cut short by the deadline says nothing about the pair.
      if (outcome[i - begin] == LocalPlanOutcome::stopped) continue;
      const bool success = outcome[i - begin] == LocalPlanOutcome::success;
      roadmap_.record_attempt(pairs[i].first, pairs[i].second, success);
      if (success) roadmap_.add_edge(pairs[i].first, pairs[i].second);
    }
  }
}

}  // namespace fprm
