#include "fprm/planning/roadmap_connector.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "fprm/planning/random_streams.hpp"

namespace fprm {

namespace {

// Hash of what the grasp phase of a local plan depends on at one end: the grasp and the shape,
// rounded to cells of `quantum` metres (theta: quantum / L radians). Nodes sampled from one
// grasp share a cell exactly; nodes along a slide of a flat or circular plate, whose grasp and
// shape agree to rounding, share one too.
std::uint64_t mechanical_key(const Configuration& c, double quantum, double length) {
  const auto cell = [&](double x, double q) {
    return static_cast<std::uint64_t>(std::llround(x / q));
  };
  std::uint64_t h = splitmix64(cell(c.grasp.x1, quantum));
  h = splitmix64(h ^ cell(c.grasp.x3, quantum));
  h = splitmix64(h ^ cell(c.grasp.theta, quantum / length));
  for (Eigen::Index i = 0; i < c.shape.size(); ++i)
    h = splitmix64(h ^ cell(c.shape.data()[i], quantum));
  return h;
}

// Outcomes of a local plan decided by the grasp phase's mechanics alone, not by the pose.
bool mechanical_failure(LocalPlanOutcome outcome) {
  return outcome == LocalPlanOutcome::inadmissible || outcome == LocalPlanOutcome::snap_through ||
         outcome == LocalPlanOutcome::shape_mismatch;
}

}  // namespace

RoadmapConnector::RoadmapConnector(Roadmap& roadmap, const EdgeValidator& edges,
                                   const PlannerOptions& options, double plate_length)
    : roadmap_(roadmap), edges_(edges), options_(options), plate_length_(plate_length) {}

void RoadmapConnector::clear() {
  mechanical_failures_.clear();
  skipped_ = 0;
}

std::vector<std::size_t> RoadmapConnector::nearest_matching(
    std::size_t v, std::size_t k, const std::function<bool(std::size_t)>& accept) const {
  // The nearest K * kConnectionSearchFactor nodes, widened (doubling, up to
  // kConnectionSearchLimit times K) while fewer than k are accepted: a node inside a dense chain
  // of its own component may have hundreds of those nearest. A node closer than
  // kCandidateSpacing resolutions to one of its component already chosen is left out: the chains
  // of slides and walks put nodes a few resolutions apart, and consecutive nodes of one chain
  // would fail (or succeed) alike.
  const double spacing = planner_tuning::kCandidateSpacing * options_.resolution;
  const std::size_t K = options_.neighbors;
  std::vector<std::size_t> chosen;
  for (std::size_t wanted = K * planner_tuning::kConnectionSearchFactor;; wanted *= 2) {
    chosen.clear();
    const std::vector<std::size_t> near =
        roadmap_.nearest(roadmap_.node(v).configuration, wanted, v);
    for (const std::size_t u : near) {
      if (chosen.size() == k) break;
      if (!accept(u)) continue;
      const Configuration& c = roadmap_.node(u).configuration;
      const bool crowded = std::any_of(chosen.begin(), chosen.end(), [&](std::size_t w) {
        return roadmap_.same_component(u, w) &&
               roadmap_.metric().distance(c, roadmap_.node(w).configuration) < spacing;
      });
      if (!crowded) chosen.push_back(u);
    }
    if (chosen.size() >= k || near.size() < wanted ||
        wanted >= K * planner_tuning::kConnectionSearchLimit)
      return chosen;
  }
}

std::vector<std::size_t> RoadmapConnector::candidates(std::size_t v) const {
  // The paper: the K nearest nodes, those of other components tried (connect() drops the
  // others as components merge).
  if (paper()) return roadmap_.nearest(roadmap_.node(v).configuration, options_.neighbors, v);
  // K nodes of other components, the nearest node of each other component first (cheap
  // merging), then the others by distance.
  const std::vector<std::size_t> near = nearest_matching(
      v, options_.neighbors, [&](std::size_t u) { return !roadmap_.same_component(u, v); });
  std::vector<std::size_t> firsts, others;
  for (const std::size_t u : near) {
    const bool seen = std::any_of(firsts.begin(), firsts.end(),
                                  [&](std::size_t f) { return roadmap_.same_component(u, f); });
    (seen ? others : firsts).push_back(u);
  }
  firsts.insert(firsts.end(), others.begin(), others.end());
  return firsts;
}

void RoadmapConnector::connect_fresh(const std::vector<std::size_t>& fresh,
                                     const TerminationCondition& condition,
                                     std::size_t basic_steps) {
  // Fresh samples come in groups sharing a grasp and shape (N poses each). First the local plans
  // inside groups: rigid motions only, no equilibrium to solve. Then the others, which follow a
  // grasp path (on the bundled scenes ~100 solves each), from at most K of each component's
  // fresh nodes' attempts: one success merges the whole group, so trying every node of a group
  // (the paper's step 2) spent the box scene's entire budget in its first basic step.
  if (paper()) {
    connect(fresh, condition, basic_steps);
    return;
  }
  connect(fresh, condition, basic_steps, Scope::same_shape);
  connect(fresh, condition, basic_steps, Scope::per_component_budget);
}

void RoadmapConnector::connect(const std::vector<std::size_t>& nodes,
                               const TerminationCondition& condition, std::size_t basic_steps,
                               Scope scope) {
  // Each node tries its candidates in waves of a fixed size evaluated in parallel and merged in
  // order; before each wave, candidates already in the node's component are dropped (they would
  // only add a cycle). Fixed waves keep the result independent of threads; the time budget is
  // checked between waves, as one node's waves can take seconds of grasp phases.
  const std::size_t wave_size = planner_tuning::kConnectionWave;
  // Attempts spent per component (by a representative node), for per_component_budget.
  std::vector<std::pair<std::size_t, std::size_t>> spent;
  for (const std::size_t v : nodes) {
    if (condition.reached(roadmap_.node_count(), basic_steps)) return;
    std::size_t* attempts = nullptr;
    if (scope == Scope::per_component_budget) {
      auto it = std::find_if(spent.begin(), spent.end(), [&](const auto& entry) {
        return roadmap_.same_component(entry.first, v);
      });
      if (it == spent.end()) it = spent.insert(spent.end(), {v, 0});
      if (it->second >= options_.neighbors) continue;
      attempts = &it->second;
    }
    const std::vector<std::size_t> to_try = candidates(v);
    const auto key_of = [&](std::size_t node) {
      return mechanical_key(roadmap_.node(node).configuration, options_.shape_match_tolerance,
                            plate_length_);
    };
    const std::uint64_t from_key = key_of(v);
    std::size_t next = 0;
    while (next < to_try.size() && !condition.out_of_time()) {
      std::vector<std::size_t> wave;
      std::vector<std::uint64_t> keys;
      for (; next < to_try.size() && wave.size() < wave_size; ++next) {
        const std::size_t u = to_try[next];
        const std::uint64_t to_key = key_of(u);
        if (scope == Scope::same_shape && to_key != from_key) continue;
        if (roadmap_.same_component(u, v) || !roadmap_.mark_tried(u, v)) continue;
        // A grasp phase that failed mechanically between these two (grasp, shape) cells fails
        // at every pose, and almost surely between the cells' other members: skip it (the
        // memo only removes edges, never adds one).
        const std::uint64_t key = splitmix64(from_key ^ splitmix64(to_key));
        if (!paper() && mechanical_failures_.contains(key)) {
          roadmap_.record_attempt(v, u, false);
          ++skipped_;
          continue;
        }
        wave.push_back(u);
        keys.push_back(key);
      }
      if (attempts) *attempts += wave.size();
      std::vector<LocalPlanOutcome> outcome(wave.size());
      tbb::parallel_for(std::size_t{0}, wave.size(), [&](std::size_t i) {
        outcome[i] = edges_.plan(roadmap_, v, wave[i], &condition).outcome;
      });
      // The memo is written in order after each wave, so what a wave sees is thread-independent.
      for (std::size_t i = 0; i < wave.size(); ++i) {
        // A plan cut short by the deadline says nothing about the pair.
        if (outcome[i] == LocalPlanOutcome::stopped) continue;
        const bool success = outcome[i] == LocalPlanOutcome::success;
        roadmap_.record_attempt(v, wave[i], success);
        if (success) roadmap_.add_edge(v, wave[i]);
        if (!paper() && mechanical_failure(outcome[i])) mechanical_failures_.insert(keys[i]);
      }
    }
  }
}

}  // namespace fprm
