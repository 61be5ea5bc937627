#include "fprm/planning/configuration_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fprm/planning/random_streams.hpp"

namespace fprm {
namespace {

Configuration random_configuration(std::mt19937_64& engine) {
  Configuration c;
  c.grasp =
      Grasp{uniform(engine, 0.1, 0.4), uniform(engine, -0.2, 0.2), uniform(engine, -1.5, 1.5)};
  c.pose.translation << uniform(engine, -1, 1), uniform(engine, -1, 1), uniform(engine, -1, 1);
  c.pose.rotation = uniform_rotation_vector(engine);
  return c;
}

TEST(ConfigurationMetric, HandComputedTerms) {
  const ConfigurationMetric metric(0.5);
  Configuration a, b;
  b.pose.translation << 0.3, 0.0, 0.4;  // 0.5 m
  EXPECT_NEAR(metric.distance(a, b), 0.5, 1e-15);
  b = a;
  b.pose.rotation << 0.0, 0.2, 0.0;  // L * 0.2 = 0.1 m
  EXPECT_NEAR(metric.distance(a, b), 0.1, 1e-12);
  b = a;
  b.grasp.theta = 0.4;  // L * 0.4 = 0.2 m
  b.grasp.x1 = 0.0;
  a.grasp.x1 = 0.15;  // and 0.15 m: hypot = 0.25
  EXPECT_NEAR(metric.distance(a, b), 0.25, 1e-15);
}

TEST(ConfigurationMetric, MetricAxiomsAndEmbeddingDistortion) {
  const ConfigurationMetric metric(0.4);
  std::mt19937_64 engine = random_stream(11, 0, 0);
  for (int trial = 0; trial < 500; ++trial) {
    const Configuration a = random_configuration(engine), b = random_configuration(engine),
                        c = random_configuration(engine);
    const double ab = metric.distance(a, b);
    EXPECT_NEAR(metric.distance(a, a), 0.0, 1e-7);
    EXPECT_NEAR(ab, metric.distance(b, a), 1e-12);
    EXPECT_LE(metric.distance(a, c), ab + metric.distance(b, c) + 1e-12);
    const double e = (metric.embed(a) - metric.embed(b)).norm();
    EXPECT_LE(e, ab + 1e-12);
    EXPECT_GE(e, 2.0 / std::numbers::pi * ab - 1e-12);
  }
}

}  // namespace
}  // namespace fprm
