// Compressive and tilted grasps from the default start: the Bézier solver returns the stable,
// non-self-crossing equilibrium of the exact elastica's branch (not the lower-energy loop whose
// tangent turns once more, which a plate cannot reach without passing through itself).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/validation/reference_model.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

constexpr int kSamples = 2001;

Eigen::Matrix2Xd midline(const ControlPoints& points) {
  const BezierCurve curve(points);
  Eigen::Matrix2Xd out(2, kSamples);
  for (int j = 0; j < kSamples; ++j) out.col(j) = curve.evaluate(j / (kSamples - 1.0));
  return out;
}

// Tangent angle at the end, unwrapped along the midline from 0 at the start.
double end_winding(const Eigen::Matrix2Xd& line) {
  double angle = 0.0, previous = 0.0;
  for (Eigen::Index j = 0; j + 1 < line.cols(); ++j) {
    const Eigen::Vector2d t = line.col(j + 1) - line.col(j);
    const double direction = std::atan2(t.y(), t.x());
    angle =
        j == 0 ? direction : angle + std::remainder(direction - previous, 2.0 * std::numbers::pi);
    previous = direction;
  }
  return angle;
}

struct Outcome {
  Equilibrium bezier;
  ElasticaSolution exact;
  double shape_error;  // largest distance at equal arc-length fractions, m
};

Outcome solve_both(const Plate& plate, const Grasp& grasp) {
  Outcome out{EquilibriumSolver(plate).solve(grasp), ElasticaSolver(plate).solve(grasp), 0.0};
  const Eigen::Matrix2Xd bezier = resample_by_arc_length(
      midline(out.bezier.control_points), static_cast<int>(out.exact.nodes.cols()) - 1);
  out.shape_error = (bezier - out.exact.nodes).colwise().norm().maxCoeff();
  return out;
}

void expect_physical(const Plate& plate, const Grasp& grasp, const Outcome& o, double shape_bound) {
  const std::string where = "grasp " + std::to_string(grasp.x1) + " " + std::to_string(grasp.x3) +
                            " " + std::to_string(grasp.theta);
  EXPECT_TRUE(o.bezier.converged) << where;
  EXPECT_TRUE(o.bezier.stable) << where;
  const Eigen::Matrix2Xd line = midline(o.bezier.control_points);
  EXPECT_FALSE(polyline_crosses_itself(line)) << where;
  // Total turning that of the grasp, not 2 pi more (the last chord lags the tangent by ~4e-3 rad).
  EXPECT_NEAR(end_winding(line), grasp.theta, 0.05) << where;
  ASSERT_TRUE(o.exact.stable && !o.exact.self_crossing) << where;
  EXPECT_LT(o.shape_error, shape_bound * plate.length) << where;
  // The Bézier curve is a restriction of the exact model's shapes (up to its tiny stretching):
  // its energy lies above the exact one, by the model error.
  EXPECT_GT(o.bezier.energy.total(), (1.0 - 1e-4) * o.exact.energy) << where;
  EXPECT_LT(o.bezier.energy.total(), 1.03 * o.exact.energy) << where;
}

TEST(CompressiveGrasp, ThirtyPercentGraspGivesTheBuckledShape) {
  const Plate plate = test::steel_strip();
  const Grasp grasp{0.3, 0.0, 0.0};
  const Outcome o = solve_both(plate, grasp);
  // Measured: energy 1.4 % above the exact elastica's, shape within 1.1e-2 L (16 points on a
  // plate turned to +-2 rad; 24 points: 1.4e-4 and 3.4e-4 L).
  expect_physical(plate, grasp, o, 1.5e-2);
  // Buckled towards +x3, symmetric: the midpoint is the highest point, 0.40 L up.
  const BezierCurve curve(o.bezier.control_points);
  EXPECT_NEAR(curve.evaluate(0.5).y(), o.exact.nodes(1, o.exact.nodes.cols() / 2),
              1.5e-2 * plate.length);
  EXPECT_GT(curve.evaluate(0.5).y(), 0.3 * plate.length);
  EXPECT_LT(o.bezier.iterations, 100);
}

TEST(CompressiveGrasp, EndShorteningSweepAndTiltedGraspsAreStableAndUncrossed) {
  const Plate plate = test::steel_strip();
  std::vector<Grasp> grasps;
  for (int i = 0; i <= 15; ++i) grasps.push_back({(0.2 + 0.05 * i) * plate.length, 0.0, 0.0});
  for (const Grasp g : {Grasp{0.3, 0.1, 0.5}, Grasp{0.5, -0.1, -0.8}, Grasp{0.4, 0.2, 1.2},
                        Grasp{0.7, 0.0, 0.6}, Grasp{0.25, 0.05, -0.4}})
    grasps.push_back(g);
  // Measured at 16 points: shape errors 3e-5 L (x1 = 0.95 L) to 1.5e-2 L (0.2 L) and 1.7e-2 L
  // (0.25, 0.05, -0.4).
  for (const Grasp& g : grasps) expect_physical(plate, g, solve_both(plate, g), 2e-2);
}

}  // namespace
}  // namespace fprm
