#include "fprm/planning/nearest_neighbors.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "fprm/planning/random_streams.hpp"

namespace fprm {
namespace {

TEST(NearestNeighbors, MatchesBruteForce) {
  std::mt19937_64 engine = random_stream(5, 0, 0);
  NearestNeighbors index;
  std::vector<ConfigurationMetric::Embedding> points;
  for (std::size_t i = 0; i < 2000; ++i) {
    ConfigurationMetric::Embedding p;
    for (int d = 0; d < p.size(); ++d) p[d] = uniform(engine, -1.0, 1.0);
    points.push_back(p);
    index.add(i, p);
  }
  EXPECT_EQ(index.size(), points.size());
  for (int query = 0; query < 50; ++query) {
    ConfigurationMetric::Embedding q;
    for (int d = 0; d < q.size(); ++d) q[d] = uniform(engine, -1.0, 1.0);
    std::vector<std::pair<double, std::size_t>> brute;
    for (std::size_t i = 0; i < points.size(); ++i) brute.emplace_back((points[i] - q).norm(), i);
    std::sort(brute.begin(), brute.end());
    const std::vector<std::size_t> found = index.nearest(q, 20);
    ASSERT_EQ(found.size(), 20u);
    for (std::size_t k = 0; k < found.size(); ++k) EXPECT_EQ(found[k], brute[k].second);
  }
  EXPECT_TRUE(index.nearest(points[0], 0).empty());
  index.clear();
  EXPECT_TRUE(index.nearest(points[0], 3).empty());
}

}  // namespace
}  // namespace fprm
