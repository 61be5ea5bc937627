#include "fprm/planning/nearest_neighbors.hpp"

#include <algorithm>
#include <utility>

namespace fprm {

// A flat array scanned whole: in R^15 an R*-tree prunes little, and the planner asks for up to
// K * kConnectionSearchLimit neighbours. bench/planning/nearest_neighbors_bench, CPU per query,
// scan against Boost's R*-tree (16 entries per node): n 3,000 k 20: 14 vs 61 us, k 2,560: 247 vs
// 4,276 us; n 25,000 k 20: 92 vs 629 us, k 2,560: 856 vs 6,333 us.
struct NearestNeighbors::Points {
  std::vector<ConfigurationMetric::Embedding> points;
  std::vector<std::size_t> keys;
};

NearestNeighbors::NearestNeighbors() : points_(std::make_unique<Points>()) {}
NearestNeighbors::~NearestNeighbors() = default;
NearestNeighbors::NearestNeighbors(NearestNeighbors&&) noexcept = default;
NearestNeighbors& NearestNeighbors::operator=(NearestNeighbors&&) noexcept = default;

void NearestNeighbors::add(std::size_t key, const ConfigurationMetric::Embedding& point) {
  points_->points.push_back(point);
  points_->keys.push_back(key);
}

void NearestNeighbors::clear() {
  points_->points.clear();
  points_->keys.clear();
}

std::size_t NearestNeighbors::size() const { return points_->points.size(); }

std::vector<std::size_t> NearestNeighbors::nearest(const ConfigurationMetric::Embedding& query,
                                                   std::size_t k) const {
  const std::size_t count = points_->points.size();
  k = std::min(k, count);
  if (k == 0) return {};
  std::vector<std::pair<double, std::size_t>> ranked(count);
  for (std::size_t i = 0; i < count; ++i)
    ranked[i] = {(points_->points[i] - query).squaredNorm(), points_->keys[i]};
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(k), ranked.end());
  std::vector<std::size_t> keys(k);
  for (std::size_t i = 0; i < k; ++i) keys[i] = ranked[i].second;
  return keys;
}

}  // namespace fprm
