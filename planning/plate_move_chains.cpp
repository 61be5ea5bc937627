#include "fprm/planning/plate_move_chains.hpp"

#include <tbb/parallel_for.h>

#include <cmath>

#include "fprm/planning/random_streams.hpp"

namespace fprm {

std::vector<Configuration> PlateMoveChains::slide(const Configuration& origin, SlideKind kind,
                                                  const TerminationCondition& condition) const {
  // Steps along the plate (kind.direction +1: toward Pn, -1: toward P0) until blocked or
  // kSlideLengthFraction L slid, each short enough for the local planner's rigid phase
  // (slide_step_length). Each step is a local plan toward its slide target; one that reaches it
  // is what the edge's local plan replays between the chain's nodes (as for walk legs).
  const double swing = planner_tuning::kSlideSwingFraction * context_.options.resolution;
  const double length = planner_tuning::kSlideLengthFraction * context_.plate.length;
  std::vector<Configuration> chain;
  Configuration current = origin;
  for (double slid = 0.0; slid < length && !condition.out_of_time();) {
    const double step = slide_step_length(context_.plate, current, swing);
    if (!step_toward(slide_target(context_.plate, current, kind.direction * step, kind.lead),
                     current, chain))
      break;
    slid += step;
  }
  return chain;
}

MoveChain PlateMoveChains::one_handed_walk(const Configuration& origin, std::mt19937_64& engine,
                                           const TerminationCondition& condition) const {
  // Legs in random directions of one edge's planar motion (d1, d3, L turn), each edge chosen at
  // random per leg, in steps short enough that the local planner's rigid-then-grasp order stays
  // close to the coordinated one-handed motion; a leg ends where a step is blocked.
  const double L = context_.plate.length;
  const double step = planner_tuning::kOneHandedStepFraction * context_.options.resolution;
  MoveChain walk;
  for (std::size_t leg = 0; leg < planner_tuning::kOneHandedLegs; ++leg) {
    const GraspedEdge edge =
        std::bernoulli_distribution(0.5)(engine) ? GraspedEdge::first : GraspedEdge::second;
    const Eigen::VectorXd direction = step * uniform_direction(engine, 3);
    one_handed_leg(origin, edge, Eigen::Vector3d(direction[0], direction[1], direction[2] / L),
                   planner_tuning::kOneHandedLegSteps, walk.configurations, condition);
  }
  // The end is slid from at once, both ways: re-gripping an edge and then pulling the plate
  // along itself is how a part leaves a slot it lies bent in.
  slide_along(walk, 1, kSlideKinds, condition);
  return walk;
}

MoveChain PlateMoveChains::edge_turn(const Configuration& origin, std::size_t turn,
                                     const TerminationCondition& condition) const {
  // In steps of about kOneHandedStepFraction resolutions of the far edge's travel.
  const double step_turn =
      planner_tuning::kOneHandedStepFraction * context_.options.resolution / context_.plate.length;
  const auto steps = static_cast<std::size_t>(std::ceil(planner_tuning::kEdgeTurn / step_turn));
  const GraspedEdge edge = turn / 2 == 0 ? GraspedEdge::first : GraspedEdge::second;
  const double way = turn % 2 == 0 ? 1.0 : -1.0;
  MoveChain move;
  one_handed_leg(origin, edge,
                 Eigen::Vector3d(0.0, 0.0, way * planner_tuning::kEdgeTurn / double(steps)), steps,
                 move.configurations, condition);
  slide_along(move, planner_tuning::kEdgeTurnSlidePoints, kSlideKinds, condition);
  return move;
}

void PlateMoveChains::one_handed_leg(const Configuration& origin, GraspedEdge edge,
                                     const Eigen::Vector3d& step, std::size_t steps,
                                     std::vector<Configuration>& chain,
                                     const TerminationCondition& condition) const {
  Configuration current = chain.empty() ? origin : chain.back();
  for (std::size_t k = 0; k < steps && !condition.out_of_time(); ++k)
    if (!step_toward(one_handed_target(current, edge, step[0], step[1], step[2]), current, chain))
      return;
}

void PlateMoveChains::slide_along(MoveChain& move, std::size_t points, std::size_t kinds,
                                  const TerminationCondition& condition) const {
  const std::size_t count = move.configurations.size();
  for (std::size_t k = 1; k <= points; ++k) {
    const std::size_t at = count * k / points;
    if (at == 0 || (k > 1 && at == count * (k - 1) / points)) continue;
    for (std::size_t kind = 0; kind < kinds; ++kind)
      move.slides.push_back({at - 1, slide_kind(kind), {}});
  }
  tbb::parallel_for(std::size_t{0}, move.slides.size(), [&](std::size_t k) {
    MoveChain::Slide& branch = move.slides[k];
    branch.configurations = slide(move.configurations[branch.at], branch.kind, condition);
  });
}

bool PlateMoveChains::step_toward(const SlideTarget& target, Configuration& current,
                                  std::vector<Configuration>& chain) const {
  LocalPath path = context_.planner.extend(current, target.grasp, target.pose);
  solves_.fetch_add(path.solves, std::memory_order_relaxed);
  if (!path.success()) return false;
  current = std::move(path.configurations.back());
  chain.push_back(current);
  return true;
}

}  // namespace fprm
