#pragma once
/// fprm's expansion moves (docs/planner.md, steps 1 and 4): the fitter's moves of
/// plate_moves.hpp (follow-the-leader slides, one-handed steps) followed with the local planner
/// into chains from a roadmap node, as slides, one-handed walks and edge turns.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "fprm/planning/move_chain.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm {

/// Each step of a move is LocalPlanner::extend() toward its target, and a move ends at the first
/// blocked step; the time budget is checked between steps. Thread-safe; counts the equilibria
/// its steps solved.
class PlateMoveChains {
 public:
  explicit PlateMoveChains(const MoveContext& context) : context_(context) {}

  /// A slide of `kind` from `origin`, in steps of slide_step_length(), up to
  /// kSlideLengthFraction L.
  std::vector<Configuration> slide(const Configuration& origin, SlideKind kind,
                                   const TerminationCondition& condition) const;
  /// kOneHandedLegs legs of one-handed steps, each of a random edge in a random direction of its
  /// planar motion (d1, d3, turn), drawn from `engine`; its end then slides, all kSlideKinds.
  MoveChain one_handed_walk(const Configuration& origin, std::mt19937_64& engine,
                            const TerminationCondition& condition) const;

  /// Edge turns of a configuration: turn(0 ... kEdgeTurns - 1) turns the first edge, then the
  /// second, each both ways.
  static constexpr std::size_t kEdgeTurns = 4;
  /// One edge of `origin` turns in place by up to kEdgeTurn in one-handed steps, the other edge
  /// staying put; the plate slides, all kSlideKinds, from kEdgeTurnSlidePoints evenly spaced
  /// configurations of the turn, its last included.
  MoveChain edge_turn(const Configuration& origin, std::size_t turn,
                      const TerminationCondition& condition) const;

  std::uint64_t solves() const { return solves_.load(); }
  void reset_counts() { solves_ = 0; }

 private:
  /// One step: a local plan toward `target` from `current`; on success `current` becomes the
  /// reached configuration and joins `chain`.
  bool step_toward(const SlideTarget& target, Configuration& current,
                   std::vector<Configuration>& chain) const;
  /// Up to `steps` one-handed steps of `edge`, each by (d1, d3, turn) (see one_handed_target),
  /// from the last configuration of `chain` (or `origin` if it is empty) until one is blocked.
  void one_handed_leg(const Configuration& origin, GraspedEdge edge, const Eigen::Vector3d& step,
                      std::size_t steps, std::vector<Configuration>& chain,
                      const TerminationCondition& condition) const;
  /// Slides of kinds 0 ... kinds - 1 (slide_kind()) from `points` evenly spaced configurations
  /// of `move`, its last included.
  void slide_along(MoveChain& move, std::size_t points, std::size_t kinds,
                   const TerminationCondition& condition) const;

  MoveContext context_;
  mutable std::atomic<std::uint64_t> solves_{0};
};

}  // namespace fprm
