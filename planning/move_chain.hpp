#pragma once
/// What the planner's expansion moves (docs/planner.md, steps 1 and 4) work with and return: the
/// chain of configurations a move reached from a roadmap node and the slides branching off it.
/// The planner adds a chain to the roadmap as nodes joined by edges from the move's origin.

#include <cstddef>
#include <vector>

#include "fprm/mechanics/plate.hpp"
#include "fprm/planning/configuration.hpp"
#include "fprm/planning/local_planner.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/plate_moves.hpp"

namespace fprm {

/// What a move follows its targets with; all three must outlive the move.
struct MoveContext {
  const Plate& plate;
  const LocalPlanner& planner;
  const PlannerOptions& options;
};

/// One of the kSlideKinds slides tried from a configuration: slide_kind(0 ... kSlideKinds - 1),
/// both ways with a straight lead, then both ways on the circle.
struct SlideKind {
  double direction;  ///< +1: toward Pn, -1: toward P0
  SlideLead lead;
};
inline constexpr std::size_t kSlideKinds = 4;
inline SlideKind slide_kind(std::size_t k) {
  // Both ways along the plate, the leading edge continuing on its circle (along a curved
  // channel) or straight (out of a bend into the open: measured 2.9x shorter paths out of
  // meshes/box and 1.3x out of meshes/pipes than circles alone).
  return {k % 2 == 0 ? 1.0 : -1.0, (k / 2) % 2 == 0 ? SlideLead::straight : SlideLead::on_circle};
}

/// A move from a roadmap node (a random or one-handed walk, an edge turn) and the slides
/// branching off it: `slides[k]` starts at `configurations[slides[k].at]`. Every configuration
/// is reached from the one before it (the origin, for the first) by a local plan that replays.
struct MoveChain {
  struct Slide {
    std::size_t at = 0;
    SlideKind kind{};
    std::vector<Configuration> configurations;
  };
  std::vector<Configuration> configurations;
  std::vector<Slide> slides;
};

}  // namespace fprm
