#include "fprm/geometry/bezier_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fprm/geometry/uniform_bernstein.hpp"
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

// The tabulated values against bernstein_basis's recurrence at every sample, exact at the ends,
// for the degrees a plate can have and sample counts the self-contact search asks for.
TEST(UniformBernstein, TableMatchesTheBasisAndIsExactAtTheEnds) {
  for (const int degree : {0, 1, 2, 7, 15, 17, 30, 62})
    for (const int samples : {1, 2, 7, 129, 1001}) {
      const Eigen::MatrixXd& table = uniform_bernstein_values(degree, samples);
      ASSERT_EQ(table.rows(), samples);
      ASSERT_EQ(table.cols(), degree + 1);
      for (int j = 0; j < samples; ++j) {
        const double u = samples > 1 ? static_cast<double>(j) / (samples - 1) : 0.0;
        const Eigen::VectorXd basis = bernstein_basis(degree, u);
        for (int i = 0; i <= degree; ++i)
          ASSERT_NEAR(table(j, i), basis[i], 1e-14 * std::max(1.0, basis[i]))
              << degree << " " << samples << " " << j << " " << i;
        ASSERT_NEAR(table.row(j).sum(), 1.0, 1e-13);
      }
      EXPECT_EQ(table(0, 0), 1.0);
      if (samples > 1) {
        EXPECT_EQ(table(samples - 1, degree), 1.0);
      }
      if (degree > 0) {
        EXPECT_EQ(table(0, degree), 0.0);
      }
    }
}

}  // namespace
}  // namespace fprm
