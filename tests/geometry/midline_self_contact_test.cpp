#include "fprm/geometry/midline_self_contact.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

namespace fprm {
namespace {

// Control points of a degree-n Bézier curve interpolating-ish the curve f (least squares on
// the Bernstein basis at many parameters).
ControlPoints fit(int n, const std::function<Eigen::Vector2d(double)>& f) {
  const int samples = 8 * (n + 1);
  Eigen::MatrixXd basis(samples, n + 1);
  Eigen::MatrixXd values(samples, 2);
  for (int k = 0; k < samples; ++k) {
    const double u = double(k) / (samples - 1);
    basis.row(k) = bernstein_basis(n, u).transpose();
    values.row(k) = f(u).transpose();
  }
  return basis.colPivHouseholderQr().solve(values).transpose();
}

// Brute force: least distance between points of the curve sampled densely, over pairs at
// least `separation` apart along it.
double dense_self_distance(const BezierCurve& curve, double separation) {
  constexpr int kSamples = 3000;
  const Eigen::Matrix2Xd p = curve.sample(kSamples);
  std::vector<double> arc(kSamples, 0.0);
  for (int k = 1; k < kSamples; ++k) arc[k] = arc[k - 1] + (p.col(k) - p.col(k - 1)).norm();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSamples; ++i)
    for (int j = i + 1; j < kSamples; ++j)
      if (arc[j] - arc[i] >= separation) best = std::min(best, (p.col(i) - p.col(j)).norm());
  return best;
}

// A smooth U: half of a long ellipse, its two ends `gap` apart, as a degree-9 Bézier curve.
ControlPoints hairpin(double arm, double gap) {
  return fit(9, [=](double u) {
    const double t = u * std::numbers::pi;
    return Eigen::Vector2d(arm * std::sin(t), 0.5 * gap * (1.0 - std::cos(t)));
  });
}

SelfDistanceOptions options(double neighbourhood, double tolerance, double cap) {
  SelfDistanceOptions o;
  o.neighbourhood = neighbourhood;
  o.tolerance = tolerance;
  o.cap = cap;
  return o;
}

TEST(MidlineSelfContact, StraightPlateIsFreeByTheConeTest) {
  ControlPoints straight(2, 6);
  for (int j = 0; j < 6; ++j) straight.col(j) << 0.1 * j, 0.0;
  EXPECT_TRUE(tangent_cone_narrow(straight));
  EXPECT_GE(self_distance(BezierCurve(straight), options(0.1, 1e-4, 0.01)), 0.05);
}

// Compared pairs lie between half the neighbourhood and the neighbourhood apart along the
// curve, so the bound lies between the dense minima over pairs that far apart (less the
// polyline's tolerance).
TEST(MidlineSelfContact, BoundLiesBetweenTheDenseMinima) {
  for (const double gap : {0.08, 0.02, 0.004}) {
    const BezierCurve curve(hairpin(0.2, gap));
    EXPECT_FALSE(tangent_cone_narrow(curve.control_points()));
    for (const double neighbourhood : {0.1, 0.3}) {
      const double bound = self_distance(curve, options(neighbourhood, 1e-5, 1.0));
      EXPECT_LE(bound, dense_self_distance(curve, neighbourhood) + 1e-9) << gap;
      EXPECT_GE(bound, dense_self_distance(curve, neighbourhood / 2) - 1e-4) << gap;
    }
  }
}

TEST(MidlineSelfContact, SelfCrossingLoopHasZeroDistance) {
  // A prolate trochoid (0.6 t - sin t, 1 - cos t), scaled: for t in [-0.6 pi, 0.6 pi] its
  // loop crosses itself where 0.6 t = sin t, t = +-1.66.
  const ControlPoints loop = fit(23, [](double u) {
    const double t = (-0.6 + 1.2 * u) * std::numbers::pi;
    return Eigen::Vector2d(0.1 * (0.6 * t - std::sin(t)), 0.1 * (1 - std::cos(t)));
  });
  const BezierCurve curve(loop);
  EXPECT_NEAR(dense_self_distance(curve, 0.05), 0.0, 2e-4);
  EXPECT_LE(self_distance(curve, options(0.05, 1e-5, 0.01)), 1e-4);
}

// A polyline is its own midline (tolerance 0): the bound is the least distance of its segments,
// here a hairpin's two legs, the gap apart; a tolerance lowers it by twice itself.
TEST(MidlineSelfContact, PolylineBoundIsTheGapBetweenItsLegs) {
  const BezierCurve curve(hairpin(0.2, 0.02));
  const Eigen::Matrix2Xd polyline = curve.sample(801);
  const double exact = polyline_self_distance(polyline, 0.0, options(0.1, 1e-5, 1.0));
  EXPECT_LE(exact, dense_self_distance(curve, 0.1) + 1e-9);
  EXPECT_GE(exact, dense_self_distance(curve, 0.05) - 1e-4);
  EXPECT_NEAR(polyline_self_distance(polyline, 1e-3, options(0.1, 1e-5, 1.0)), exact - 2e-3, 1e-12);
  EXPECT_THROW(polyline_self_distance(polyline, -1e-3, options(0.1, 1e-5, 1.0)),
               std::invalid_argument);
}

TEST(MidlineSelfContact, CapStopsTheSearchEarly) {
  const BezierCurve curve(hairpin(0.2, 0.08));
  EXPECT_GE(self_distance(curve, options(0.05, 1e-5, 0.01)), 0.01);
}

TEST(MidlineSelfContact, RejectsNonPositiveOptions) {
  const BezierCurve curve(hairpin(0.2, 0.08));
  EXPECT_THROW(self_distance(curve, options(0.0, 1e-5, 0.01)), std::invalid_argument);
  EXPECT_THROW(self_distance(curve, options(0.05, 0.0, 0.01)), std::invalid_argument);
}

}  // namespace
}  // namespace fprm
