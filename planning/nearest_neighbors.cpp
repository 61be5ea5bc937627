#include "fprm/planning/nearest_neighbors.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <utility>

namespace fprm {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {

constexpr int kDim = ConfigurationMetric::kEmbeddingDimension;
using Point = bg::model::point<double, kDim, bg::cs::cartesian>;
using Value = std::pair<Point, std::size_t>;

template <std::size_t I = 0>
void assign(Point& point, const ConfigurationMetric::Embedding& e) {
  if constexpr (I < kDim) {
    bg::set<I>(point, e[I]);
    assign<I + 1>(point, e);
  }
}

Point to_point(const ConfigurationMetric::Embedding& e) {
  Point point;
  assign(point, e);
  return point;
}

}  // namespace

// R*-tree with 16 entries per node: the Boost default recommendation for dynamic insertion.
struct NearestNeighbors::Tree {
  bgi::rtree<Value, bgi::rstar<16>> rtree;
};

NearestNeighbors::NearestNeighbors() : tree_(std::make_unique<Tree>()) {}
NearestNeighbors::~NearestNeighbors() = default;
NearestNeighbors::NearestNeighbors(NearestNeighbors&&) noexcept = default;
NearestNeighbors& NearestNeighbors::operator=(NearestNeighbors&&) noexcept = default;

void NearestNeighbors::add(std::size_t key, const ConfigurationMetric::Embedding& point) {
  tree_->rtree.insert(Value(to_point(point), key));
}

void NearestNeighbors::clear() { tree_->rtree.clear(); }

std::size_t NearestNeighbors::size() const { return tree_->rtree.size(); }

std::vector<std::size_t> NearestNeighbors::nearest(const ConfigurationMetric::Embedding& query,
                                                   std::size_t k) const {
  if (k == 0) return {};
  const Point q = to_point(query);
  std::vector<Value> found;
  tree_->rtree.query(bgi::nearest(q, static_cast<unsigned>(k)), std::back_inserter(found));
  std::vector<std::pair<double, std::size_t>> ranked;
  ranked.reserve(found.size());
  for (const Value& v : found) ranked.emplace_back(bg::comparable_distance(q, v.first), v.second);
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::size_t> keys;
  keys.reserve(ranked.size());
  for (const auto& r : ranked) keys.push_back(r.second);
  return keys;
}

}  // namespace fprm
