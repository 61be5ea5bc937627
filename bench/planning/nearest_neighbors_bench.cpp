// The roadmap's nearest-neighbour queries (planning/nearest_neighbors.hpp): n random embeddings
// in R^15, the k nearest of a random query, for the roadmap sizes of the bundled scenes
// (meshes/box: 3,193 nodes) and of long runs, and the k the planner asks (K = 20 up to
// K * kConnectionSearchLimit = 2,560). Run with --benchmark_format=csv|json.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "fprm/planning/nearest_neighbors.hpp"

namespace fprm {
namespace {

ConfigurationMetric::Embedding random_point(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  ConfigurationMetric::Embedding e;
  for (int i = 0; i < ConfigurationMetric::kEmbeddingDimension; ++i) e[i] = normal(rng);
  return e;
}

// Args: points n, neighbours k.
void BM_Nearest(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto k = static_cast<std::size_t>(state.range(1));
  std::mt19937_64 rng(1);
  NearestNeighbors index;
  for (std::size_t i = 0; i < n; ++i) index.add(i, random_point(rng));
  std::vector<ConfigurationMetric::Embedding> queries;
  for (int i = 0; i < 64; ++i) queries.push_back(random_point(rng));
  std::size_t q = 0;
  for (auto _ : state) benchmark::DoNotOptimize(index.nearest(queries[q++ % queries.size()], k));
}

BENCHMARK(BM_Nearest)
    ->ArgsProduct({{3000, 25000}, {20, 80, 2560}})
    ->ArgNames({"n", "k"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fprm

BENCHMARK_MAIN();
