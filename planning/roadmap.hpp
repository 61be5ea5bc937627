#pragma once
/// The f-PRM roadmap R = (V, E) (paper section 3.1): equilibrium configurations, local-path
/// edges, connected components kept by incremental union-find, and a spatial index for neighbours.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_set>
#include <vector>

#include "fprm/planning/configuration_metric.hpp"
#include "fprm/planning/nearest_neighbors.hpp"

namespace fprm {

struct RoadmapNode {
  Configuration configuration;
  std::size_t attempts = 0;  ///< local plans tried from or to this node
  std::size_t failures = 0;  ///< of which failed
};

/// An edge as validated: the local planner ran from `from` to `to`; traversed the other way the
/// local path is reversed (quasi-static motions are reversible).
struct RoadmapEdge {
  std::size_t from = 0;
  std::size_t to = 0;
  double length = 0.0;  ///< ConfigurationMetric distance, m
};

/// Not thread-safe for writes. node(), nearest() and shortest_path() may run concurrently;
/// same_component() compresses union-find paths and must not.
class Roadmap {
 public:
  explicit Roadmap(ConfigurationMetric metric);
  ~Roadmap();
  Roadmap(Roadmap&&) noexcept;
  Roadmap& operator=(Roadmap&&) noexcept;

  std::size_t add_node(Configuration configuration);
  /// Adds a node with its attempt and failure counts, as read back from a saved roadmap
  /// (io/roadmap_file.hpp); otherwise the same as add_node(configuration).
  std::size_t add_node(RoadmapNode node);
  /// Adds the edge and merges the endpoints' components. Precondition: from != to, both exist.
  void add_edge(std::size_t from, std::size_t to);
  /// Counts a local-plan attempt between a and b (for difficulty, section 3.1 step 3).
  void record_attempt(std::size_t a, std::size_t b, bool success);
  /// Marks the unordered pair as tried; false if it had been tried before. Not saved with a
  /// roadmap (io/roadmap_file.hpp): FlexiblePrm only connects nodes added in the current run
  /// (new samples, walk ends, the new query's start and goal), so no pair of restored nodes is
  /// ever looked up again.
  bool mark_tried(std::size_t a, std::size_t b);

  bool same_component(std::size_t a, std::size_t b) const;
  std::size_t component_count() const { return components_; }
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t edge_count() const { return edges_.size(); }
  const RoadmapNode& node(std::size_t i) const { return nodes_[i]; }
  const std::vector<RoadmapEdge>& edges() const { return edges_; }
  const ConfigurationMetric& metric() const { return metric_; }

  /// Up to k nodes nearest to `query` by the metric, nearest first (ties by index), excluding
  /// `exclude` if given. Approximate: the 2k nearest in the R^15 embedding (exact, R*-tree) are
  /// reranked by the metric, so a true neighbour can be missed only where the embedding's
  /// distortion (at most pi/2, large rotations only) reorders them.
  std::vector<std::size_t> nearest(const Configuration& query, std::size_t k,
                                   std::optional<std::size_t> exclude = std::nullopt) const;

  /// Edges of a shortest path from a to b (Dijkstra, Boost Graph), in travel order, or nothing if
  /// they are not connected.
  std::optional<std::vector<RoadmapEdge>> shortest_path(std::size_t a, std::size_t b) const;

  void clear();

 private:
  struct Components;
  ConfigurationMetric metric_;
  std::vector<RoadmapNode> nodes_;
  std::vector<RoadmapEdge> edges_;
  NearestNeighbors index_;
  std::unique_ptr<Components> components_sets_;
  std::size_t components_ = 0;
  std::unordered_set<std::uint64_t> tried_;
};

}  // namespace fprm
