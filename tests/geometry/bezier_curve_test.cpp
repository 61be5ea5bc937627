#include "fprm/geometry/bezier_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

ControlPoints random_points(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  ControlPoints points(2, count);
  for (int i = 0; i < count; ++i) points.col(i) << uniform(rng), uniform(rng);
  return points;
}

TEST(BezierCurve, InterpolatesEndsWithPaperTangents) {
  std::mt19937 rng(1);
  for (int count : {2, 3, 5, 8, 10, 24, 50}) {
    const BezierCurve curve(random_points(count, rng));
    const ControlPoints& p = curve.control_points();
    const int n = count - 1;
    EXPECT_TRUE(test::near(curve.evaluate(0.0), p.col(0), 0.0));
    EXPECT_TRUE(test::near(curve.evaluate(1.0), p.col(n), 0.0));
    EXPECT_TRUE(test::near(curve.evaluate(0.0, 1), (n * (p.col(1) - p.col(0))).eval(), 1e-12));
    EXPECT_TRUE(test::near(curve.evaluate(1.0, 1), (n * (p.col(n) - p.col(n - 1))).eval(), 1e-12));
  }
}

TEST(BezierCurve, BasisIsPartitionOfUnityAndDerivativesSumToZero) {
  for (int n : {1, 4, 7, 20, 49}) {
    for (double u : {0.0, 0.13, 0.5, 0.91, 1.0}) {
      EXPECT_NEAR(bernstein_basis(n, u).sum(), 1.0, 1e-13);
      EXPECT_NEAR(bernstein_basis(n, u, 1).sum(), 0.0, 1e-9 * n);
      EXPECT_NEAR(bernstein_basis(n, u, 2).sum(), 0.0, 1e-9 * n * n);
    }
  }
}

TEST(BezierCurve, ReproducesTheStraightUndeformedPlate) {
  // Paper section 2.3: P_i = (iL/n, 0) gives B(u) = (Lu, 0) with constant tangent (L, 0).
  const double length = 0.6;
  const int n = 9;
  ControlPoints p(2, n + 1);
  for (int i = 0; i <= n; ++i) p.col(i) << i * length / n, 0.0;
  const BezierCurve curve(p);
  for (double u : {0.0, 0.2, 0.77, 1.0}) {
    EXPECT_TRUE(test::near(curve.evaluate(u), Eigen::Vector2d(length * u, 0.0), 1e-14));
    EXPECT_TRUE(test::near(curve.evaluate(u, 1), Eigen::Vector2d(length, 0.0), 1e-12));
    EXPECT_TRUE(test::near(curve.evaluate(u, 2), Eigen::Vector2d(0.0, 0.0), 1e-10));
  }
}

TEST(BezierCurve, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(7);
  for (int count : {4, 8, 16}) {
    const BezierCurve curve(random_points(count, rng));
    for (double u : {0.1, 0.4, 0.85}) {
      const double step = 1e-5;
      for (int order = 1; order <= 3; ++order) {
        const Eigen::Vector2d numeric =
            (curve.evaluate(u + step, order - 1) - curve.evaluate(u - step, order - 1)) /
            (2 * step);
        EXPECT_TRUE(test::relatively_near(curve.evaluate(u, order), numeric, 1e-6, 1.0))
            << "count " << count << " order " << order << " u " << u;
      }
    }
  }
}

TEST(BezierCurve, DerivativesBeyondTheDegreeVanish) {
  std::mt19937 rng(3);
  const BezierCurve cubic(random_points(4, rng));
  EXPECT_TRUE(test::near(cubic.evaluate(0.3, 4), Eigen::Vector2d::Zero(), 0.0));
}

}  // namespace
}  // namespace fprm
