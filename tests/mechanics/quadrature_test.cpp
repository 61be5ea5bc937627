#include "fprm/mechanics/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fprm {
namespace {

double integrate(const QuadratureRule& rule, auto f) {
  double sum = 0.0;
  for (std::size_t j = 0; j < rule.nodes.size(); ++j) sum += rule.weights[j] * f(rule.nodes[j]);
  return sum;
}

TEST(Quadrature, GaussLegendreIsExactToDegreeTwoPointsMinusOnePerSpan) {
  for (const int points : {1, 2, 3, 4, 7, 16, 48, 150, 1000}) {
    const QuadratureRule rule = gauss_legendre_rule(1, points);
    ASSERT_EQ(rule.nodes.size(), static_cast<std::size_t>(points));
    for (int degree = 0; degree <= 2 * points - 1; ++degree)
      EXPECT_NEAR(integrate(rule, [&](double u) { return std::pow(u, degree); }),
                  1.0 / (degree + 1), 1e-14)
          << points << " points, degree " << degree;
  }
  // Degree 2 points is not exact (so the check above can fail): 4 points miss u^8 by 2.3e-5.
  const QuadratureRule four = gauss_legendre_rule(1, 4);
  EXPECT_GT(std::abs(integrate(four, [](double u) { return std::pow(u, 8); }) - 1.0 / 9.0), 1e-6);
}

TEST(Quadrature, CompositeRulesAreAscendingInsideTheUnitIntervalAndSumToOne) {
  for (const QuadratureRule& rule : {gauss_legendre_rule(5, 4), simpson_rule(10)}) {
    EXPECT_NEAR(std::accumulate(rule.weights.begin(), rule.weights.end(), 0.0), 1.0, 1e-15);
    for (std::size_t j = 1; j < rule.nodes.size(); ++j) EXPECT_LT(rule.nodes[j - 1], rule.nodes[j]);
    EXPECT_GE(rule.nodes.front(), 0.0);
    EXPECT_LE(rule.nodes.back(), 1.0);
  }
  // Composite Gauss with 4 points on 5 spans: exact for a piecewise degree-7 integrand such as
  // u^7; a smooth non-polynomial converges as spans^-8: exp on [0, 1] to ~1e-14 at 5 spans.
  EXPECT_NEAR(integrate(gauss_legendre_rule(5, 4), [](double u) { return std::pow(u, 7); }), 0.125,
              1e-15);
  EXPECT_NEAR(integrate(gauss_legendre_rule(5, 4), [](double u) { return std::exp(u); }),
              std::exp(1.0) - 1.0, 1e-13);
}

TEST(Quadrature, SimpsonHasTheTextbookWeights) {
  const QuadratureRule rule = simpson_rule(4);
  ASSERT_EQ(rule.nodes.size(), 5u);
  const double h = 0.25;
  const double expected[] = {h / 3, 4 * h / 3, 2 * h / 3, 4 * h / 3, h / 3};
  for (int j = 0; j < 5; ++j) {
    EXPECT_DOUBLE_EQ(rule.nodes[j], j * h);
    EXPECT_DOUBLE_EQ(rule.weights[j], expected[j]);
  }
}

TEST(Quadrature, RejectsBadArguments) {
  EXPECT_THROW(simpson_rule(3), std::invalid_argument);
  EXPECT_THROW(simpson_rule(0), std::invalid_argument);
  EXPECT_THROW(gauss_legendre_rule(0, 4), std::invalid_argument);
  EXPECT_THROW(gauss_legendre_rule(2, 0), std::invalid_argument);
  EXPECT_THROW(gauss_legendre_rule(2, kMaxGaussPoints + 1), std::invalid_argument);
}

}  // namespace
}  // namespace fprm
