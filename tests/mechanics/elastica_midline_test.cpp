#include "fprm/mechanics/elastica_midline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fprm/geometry/input_error.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

double distance_to_polyline(const Eigen::Vector2d& p, const Eigen::Matrix2Xd& polyline) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k + 1 < polyline.cols(); ++k) {
    const Eigen::Vector2d a = polyline.col(k), ab = polyline.col(k + 1) - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

// The largest distance from the exact curve (the equilibrium traced with 16 times the steps) to
// the polyline.
double deviation(const Plate& plate, const ElasticaSolution& e, const Eigen::Matrix2Xd& polyline) {
  ElasticaOptions options;
  options.steps = 16 * ElasticaOptions{}.steps;
  const ElasticaSolution fine = ElasticaSolver(plate, options).integrate(e.curvature[0], e.force);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < fine.nodes.cols(); ++k)
    worst = std::max(worst, distance_to_polyline(fine.nodes.col(k), polyline));
  return worst;
}

// A buckle, a tilted bend and a tight U-turn of the belt: the polyline is much coarser than the
// trace, within the tolerance, and the exact curve stays within its bound of it.
TEST(ElasticaMidline, CoarsePolylineStaysWithinItsBoundOfTheCurve) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  for (const Grasp& grasp : {Grasp{0.3, 0.0, 0.0}, Grasp{0.4, 0.05, 0.5}, Grasp{0.15, 0.16, 3.1}}) {
    const ElasticaSolution e = solver.solve(grasp);
    ASSERT_TRUE(e.converged);
    const ElasticaMidline midline = elastica_midline(plate, e, 1e-4);
    EXPECT_LE(midline.error_bound, 1e-4);
    EXPECT_LT(midline.points.cols(), 129) << "no coarser than a quarter of the trace";
    EXPECT_EQ(midline.points.col(0), e.nodes.col(0));
    EXPECT_EQ(midline.points.col(midline.points.cols() - 1), e.nodes.col(e.nodes.cols() - 1));
    const double off = deviation(plate, e, midline.points);
    EXPECT_LE(off, midline.error_bound) << grasp.x1;
    // The bound is an honest one, not a vacuous one: within a factor 4 of the deviation.
    EXPECT_GE(4.0 * off, midline.error_bound - kElasticaNodeAccuracy * plate.length) << grasp.x1;
    for (Eigen::Index k = 0; k < midline.normals.cols(); ++k)
      EXPECT_NEAR(midline.normals.col(k).norm(), 1.0, 1e-12);
  }
}

// A tolerance finer than every node's chords traces the equilibrium again with more steps.
TEST(ElasticaMidline, FineToleranceTracesTheEquilibriumAgain) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolution e = ElasticaSolver(plate).solve(Grasp{0.15, 0.16, 3.1});
  ASSERT_GT(elastica_chord_error(plate, e, 1), 1e-6);
  const ElasticaMidline midline = elastica_midline(plate, e, 1e-6);
  EXPECT_LE(midline.error_bound, 1e-6);
  EXPECT_GT(midline.points.cols(), e.nodes.cols());
  EXPECT_LE(deviation(plate, e, midline.points), midline.error_bound);
}

TEST(ElasticaMidline, RefusesToleranceAtOrBelowTheNodeAccuracy) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolution e = ElasticaSolver(plate).solve(Grasp{0.3, 0.0, 0.0});
  EXPECT_THROW(elastica_midline(plate, e, kElasticaNodeAccuracy * plate.length), InputError);
  EXPECT_THROW(elastica_midline(plate, e, 1e-9, 1 << 12), InputError);
}

}  // namespace
}  // namespace fprm
