#pragma once
/// The bridge step of fprm's basic step (docs/planner.md, step 5): nodes the query's two
/// components gained try the other component's nearest nodes directly, as RRT-Connect joins its
/// two trees.

#include <array>
#include <cstddef>
#include <vector>

#include "fprm/planning/edge_validator.hpp"
#include "fprm/planning/roadmap.hpp"
#include "fprm/planning/roadmap_connector.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm {

/// Nodes from index `first` on in the goal's component and in the start's, in that order.
std::array<std::vector<std::size_t>, 2> query_component_nodes(const Roadmap& roadmap,
                                                              std::size_t start, std::size_t goal,
                                                              std::size_t first);

/// Remembers which nodes it has offered, so that each bridge() tries only nodes added since the
/// last. Not thread-safe.
class QueryBridge {
 public:
  /// The roadmap, connector and validator must outlive the bridge.
  QueryBridge(Roadmap& roadmap, const RoadmapConnector& connector, const EdgeValidator& edges)
      : roadmap_(roadmap), connector_(connector), edges_(edges) {}

  /// Up to planner_tuning::kBridgeNodes evenly spaced nodes each query component gained try the
  /// kBridgeCandidates nearest of the other's, in waves, until start and goal are joined or the
  /// time is out.
  void bridge(std::size_t start, std::size_t goal, const TerminationCondition& condition);
  /// Forgets the nodes offered.
  void clear() { offered_ = 0; }

 private:
  Roadmap& roadmap_;
  const RoadmapConnector& connector_;
  const EdgeValidator& edges_;
  std::size_t offered_ = 0;  ///< nodes already offered
};

}  // namespace fprm
