#pragma once
/// Exact k-nearest-neighbour queries over points of R^15 (configuration embeddings), by a scan of
/// all points (O(n) per query).

#include <cstddef>
#include <memory>
#include <vector>

#include "fprm/planning/configuration_metric.hpp"

namespace fprm {

/// Incremental index of embeddings keyed by node index. Not thread-safe for concurrent writes;
/// concurrent const queries are safe.
class NearestNeighbors {
 public:
  NearestNeighbors();
  ~NearestNeighbors();
  NearestNeighbors(NearestNeighbors&&) noexcept;
  NearestNeighbors& operator=(NearestNeighbors&&) noexcept;

  void add(std::size_t key, const ConfigurationMetric::Embedding& point);
  void clear();
  std::size_t size() const;

  /// Keys of the k stored points nearest to `query` (Euclidean), nearest first; ties broken by
  /// key so results do not depend on insertion history.
  std::vector<std::size_t> nearest(const ConfigurationMetric::Embedding& query,
                                   std::size_t k) const;

 private:
  struct Points;
  std::unique_ptr<Points> points_;
};

}  // namespace fprm
