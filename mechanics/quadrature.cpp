#include "fprm/mechanics/quadrature.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fprm {

QuadratureRule simpson_rule(int intervals) {
  if (intervals < 2 || intervals % 2 != 0)
    throw std::invalid_argument("Simpson intervals must be even and >= 2, got " +
                                std::to_string(intervals));
  QuadratureRule rule;
  const double h = 1.0 / intervals;
  for (int j = 0; j <= intervals; ++j) {
    rule.nodes.push_back(static_cast<double>(j) / intervals);
    const double simpson = (j == 0 || j == intervals) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
    rule.weights.push_back(simpson * h / 3.0);
  }
  return rule;
}

QuadratureRule gauss_legendre_rule(int spans, int points) {
  if (spans < 1 || points < 1 || points > kMaxGaussPoints)
    throw std::invalid_argument(
        "Gauss-Legendre needs spans >= 1 and 1.." + std::to_string(kMaxGaussPoints) +
        " points, got " + std::to_string(spans) + " spans, " + std::to_string(points) + " points");
  // Roots x_i of the Legendre polynomial P_points on [-1, 1] by Newton's method from the
  // classical guess cos(pi (i + 3/4) / (points + 1/2)), weights 2 / ((1 - x^2) P'(x)^2).
  std::vector<double> x(points), w(points);
  for (int i = 0; i < points; ++i) {
    double root = std::cos(std::numbers::pi * (i + 0.75) / (points + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = root;  // P_0, P_1; the recurrence climbs to P_points
      for (int k = 2; k <= points; ++k) {
        const double p2 = ((2.0 * k - 1.0) * root * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = points * (root * p1 - p0) / (root * root - 1.0);
      const double update = p1 / derivative;
      root -= update;
      if (std::abs(update) < 1e-16) break;
    }
    x[points - 1 - i] = root;  // the guesses descend; store ascending
    w[points - 1 - i] = 2.0 / ((1.0 - root * root) * derivative * derivative);
  }
  QuadratureRule rule;
  const double width = 1.0 / spans;
  for (int s = 0; s < spans; ++s)
    for (int i = 0; i < points; ++i) {
      rule.nodes.push_back(width * (s + 0.5 * (x[i] + 1.0)));
      rule.weights.push_back(0.5 * width * w[i]);
    }
  return rule;
}

}  // namespace fprm
