#include "fprm/geometry/bezier_curve.hpp"

#include <stdexcept>

#include "fprm/geometry/uniform_bernstein.hpp"

namespace fprm {

namespace {

// Bernstein polynomials of degree m at u by the triangular recurrence
// B_m^i = (1-u) B_{m-1}^i + u B_{m-1}^{i-1}: stable for any degree, exact at the ends.
Eigen::VectorXd bernstein_values(int m, double u) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m + 1);
  b[0] = 1.0;
  const double v = 1.0 - u;
  for (int degree = 1; degree <= m; ++degree) {
    for (int i = degree; i >= 1; --i) b[i] = v * b[i] + u * b[i - 1];
    b[0] *= v;
  }
  return b;
}

}  // namespace

Eigen::VectorXd bernstein_basis(int n, double u, int order) {
  if (n < 0 || order < 0) throw std::invalid_argument("bernstein_basis: negative degree or order");
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n + 1);
  if (order > n) return out;
  // d^k/du^k B(u) = n!/(n-k)! * sum_j B_{n-k}^j(u) * Delta^k P_j, and Delta^k P_j expands to
  // sum_l (-1)^(k-l) C(k,l) P_{j+l}; collect the coefficient of each P_i.
  const Eigen::VectorXd low = bernstein_values(n - order, u);
  double falling = 1.0;
  for (int k = 0; k < order; ++k) falling *= n - k;
  Eigen::VectorXd binomial = Eigen::VectorXd::Zero(order + 1);
  binomial[0] = 1.0;
  for (int l = 1; l <= order; ++l) binomial[l] = binomial[l - 1] * (order - l + 1) / l;
  for (int j = 0; j <= n - order; ++j) {
    for (int l = 0; l <= order; ++l) {
      const double sign = ((order - l) % 2 == 0) ? 1.0 : -1.0;
      out[j + l] += falling * low[j] * sign * binomial[l];
    }
  }
  return out;
}

BezierCurve::BezierCurve(ControlPoints control_points)
    : control_points_(std::move(control_points)) {
  if (control_points_.cols() < 2)
    throw std::invalid_argument("BezierCurve needs >= 2 control points");
}

Eigen::Vector2d BezierCurve::evaluate(double u, int order) const {
  return control_points_ * bernstein_basis(degree(), u, order);
}

Eigen::Matrix2Xd sample_bezier(const Eigen::Matrix2Xd& points, int samples) {
  if (points.cols() < 1 || samples < 0)
    throw std::invalid_argument("sample_bezier: no control points or a negative sample count");
  return points *
         uniform_bernstein_values(static_cast<int>(points.cols()) - 1, samples).transpose();
}

Eigen::Matrix2Xd BezierCurve::sample(int samples) const {
  return sample_bezier(control_points_, samples);
}

}  // namespace fprm
