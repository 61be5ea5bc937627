#include "fprm/planning/roadmap.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/pending/disjoint_sets.hpp>
#include <stdexcept>

#include "fprm/planning/planner_options.hpp"

namespace fprm {

// Union-find storage that grows with the roadmap; boost::disjoint_sets works on it in place.
struct Roadmap::Components {
  std::vector<std::size_t> rank, parent;
  boost::disjoint_sets<std::size_t*, std::size_t*> sets() {
    return boost::disjoint_sets<std::size_t*, std::size_t*>(rank.data(), parent.data());
  }
};

Roadmap::Roadmap(ConfigurationMetric metric)
    : metric_(metric), components_sets_(std::make_unique<Components>()) {}
Roadmap::~Roadmap() = default;
Roadmap::Roadmap(Roadmap&&) noexcept = default;
Roadmap& Roadmap::operator=(Roadmap&&) noexcept = default;

std::size_t Roadmap::add_node(Configuration configuration) {
  return add_node(RoadmapNode{std::move(configuration)});
}

std::size_t Roadmap::add_node(RoadmapNode node) {
  const std::size_t index = nodes_.size();
  index_.add(index, metric_.embed(node.configuration));
  nodes_.push_back(std::move(node));
  components_sets_->rank.push_back(0);
  components_sets_->parent.push_back(index);  // a new singleton set
  ++components_;
  return index;
}

void Roadmap::add_edge(std::size_t from, std::size_t to) {
  if (from == to || from >= nodes_.size() || to >= nodes_.size())
    throw std::logic_error("Roadmap::add_edge: bad endpoints");
  edges_.push_back(RoadmapEdge{
      from, to, metric_.distance(nodes_[from].configuration, nodes_[to].configuration)});
  auto sets = components_sets_->sets();
  const std::size_t ra = sets.find_set(from), rb = sets.find_set(to);
  if (ra != rb) {
    sets.link(ra, rb);
    --components_;
  }
}

void Roadmap::record_attempt(std::size_t a, std::size_t b, bool success) {
  for (const std::size_t i : {a, b}) {
    ++nodes_[i].attempts;
    if (!success) ++nodes_[i].failures;
  }
}

bool Roadmap::mark_tried(std::size_t a, std::size_t b) {
  const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
  return tried_.insert((hi << 32) | lo).second;
}

bool Roadmap::same_component(std::size_t a, std::size_t b) const {
  auto sets = components_sets_->sets();
  return sets.find_set(a) == sets.find_set(b);
}

std::vector<std::size_t> Roadmap::nearest(const Configuration& query, std::size_t k,
                                          std::optional<std::size_t> exclude) const {
  const std::size_t wanted = k + (exclude ? 1 : 0);
  const std::vector<std::size_t> candidates =
      index_.nearest(metric_.embed(query), wanted * planner_tuning::kNeighborOversampling);
  std::vector<std::pair<double, std::size_t>> ranked;
  ranked.reserve(candidates.size());
  for (const std::size_t c : candidates)
    if (!exclude || c != *exclude)
      ranked.emplace_back(metric_.distance(query, nodes_[c].configuration), c);
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < ranked.size() && i < k; ++i) out.push_back(ranked[i].second);
  return out;
}

std::optional<std::vector<RoadmapEdge>> Roadmap::shortest_path(std::size_t a, std::size_t b) const {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double,
                                            boost::property<boost::edge_index_t, std::size_t>>>;
  Graph graph(nodes_.size());
  for (std::size_t e = 0; e < edges_.size(); ++e)
    boost::add_edge(edges_[e].from, edges_[e].to, Graph::edge_property_type(edges_[e].length, e),
                    graph);
  std::vector<std::size_t> predecessor(nodes_.size());
  std::vector<double> distance(nodes_.size());
  boost::dijkstra_shortest_paths(
      graph, a, boost::predecessor_map(predecessor.data()).distance_map(distance.data()));
  // Dijkstra leaves unreached vertices as their own predecessors.
  if (b != a && predecessor[b] == b) return std::nullopt;
  // Walk back from b; between a node and its predecessor take the shortest parallel edge.
  const auto index_map = boost::get(boost::edge_index, graph);
  const auto weight_map = boost::get(boost::edge_weight, graph);
  std::vector<RoadmapEdge> path;
  for (std::size_t v = b; v != a; v = predecessor[v]) {
    const std::size_t u = predecessor[v];
    std::optional<std::size_t> best;
    for (auto [it, end] = boost::out_edges(u, graph); it != end; ++it) {
      if (boost::target(*it, graph) != v) continue;
      if (!best || weight_map[*it] < edges_[*best].length) best = index_map[*it];
    }
    path.push_back(edges_[*best]);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

void Roadmap::clear() {
  nodes_.clear();
  edges_.clear();
  index_.clear();
  components_sets_ = std::make_unique<Components>();
  components_ = 0;
  tried_.clear();
}

}  // namespace fprm
