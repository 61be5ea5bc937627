#pragma once
/// The random walks of f-PRM's enhancement step (paper section 3.1 step 3, after its
/// reference [9]; docs/planner.md, step 4).

#include <atomic>
#include <cstdint>
#include <random>

#include "fprm/planning/move_chain.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm {

/// A walk is up to max_reflections + 1 straight legs in a random direction of the 9-D space (6-D
/// for the rigid baseline), each max_walk_steps steps of kWalkStepFraction resolutions long at
/// most and followed with LocalPlanner::extend() until blocked; every leg end the local planner
/// replays joins the chain; after a blocked leg the next direction is mirrored away from it.
/// walk() is thread-safe; it counts legs and the equilibria they solved.
class RandomWalk {
 public:
  explicit RandomWalk(const MoveContext& context) : context_(context) {}

  /// A walk from `origin` drawing its directions from `engine` (no slides); the time budget is
  /// checked between legs.
  MoveChain walk(const Configuration& origin, std::mt19937_64& engine,
                 const TerminationCondition& condition) const;

  std::uint64_t legs() const { return legs_.load(); }
  std::uint64_t solves() const { return solves_.load(); }
  void reset_counts() { legs_ = solves_ = 0; }

 private:
  MoveContext context_;
  mutable std::atomic<std::uint64_t> legs_{0}, solves_{0};
};

}  // namespace fprm
