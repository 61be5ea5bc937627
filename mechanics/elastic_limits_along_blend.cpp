#include "fprm/mechanics/elastic_limits_along_blend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fprm {

namespace {

// Control points of the derivative curve: k (P_{i+1} - P_i).
Eigen::Matrix2Xd hodograph(const Eigen::Matrix2Xd& points) {
  const Eigen::Index k = points.cols() - 1;
  return static_cast<double>(k) * (points.rightCols(k) - points.leftCols(k));
}

double cross(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  return p.x() * q.y() - p.y() * q.x();
}

// Least |p + s q| over s in [0, 1].
double least_norm_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const double qq = q.squaredNorm();
  const double s = qq > 0.0 ? std::clamp(-p.dot(q) / qq, 0.0, 1.0) : 0.0;
  return (p + s * q).norm();
}

// Largest |c0 + c1 s + c2 s^2| over s in [0, 1].
double largest_quadratic_magnitude(double c0, double c1, double c2) {
  double largest = std::max(std::abs(c0), std::abs(c0 + c1 + c2));
  if (c2 != 0.0) {
    const double vertex = -c1 / (2.0 * c2);
    if (vertex > 0.0 && vertex < 1.0)
      largest = std::max(largest, std::abs(c0 + vertex * (c1 + c2 * vertex)));
  }
  return largest;
}

// Least c0 + c1 s + c2 s^2 over s in [0, 1].
double least_quadratic_value(double c0, double c1, double c2) {
  double least = std::min(c0, c0 + c1 + c2);
  if (c2 > 0.0) {
    const double vertex = -c1 / (2.0 * c2);
    if (vertex > 0.0 && vertex < 1.0) least = std::min(least, c0 + vertex * (c1 + c2 * vertex));
  }
  return least;
}

// Largest |c(s) / t(s)| over s in [0, 1] for quadratics c (coefficients c0, c1, c2) and t > 0 on
// [0, 1]: at an end or where (c / t)' = 0, whose numerator c' t - c t' is the quadratic
// (c1 t0 - c0 t1) + 2 (c2 t0 - c0 t2) s + (c2 t1 - c1 t2) s^2 (the cubic terms cancel).
double largest_ratio(const double c[3], const double t[3]) {
  const auto ratio = [&](double s) {
    return std::abs((c[0] + s * (c[1] + s * c[2])) / (t[0] + s * (t[1] + s * t[2])));
  };
  double largest = std::max(ratio(0.0), ratio(1.0));
  const double a = c[2] * t[1] - c[1] * t[2], b = 2.0 * (c[2] * t[0] - c[0] * t[2]),
               d = c[1] * t[0] - c[0] * t[1];
  const auto consider = [&](double s) {
    if (s > 0.0 && s < 1.0) largest = std::max(largest, ratio(s));
  };
  if (a == 0.0) {
    if (b != 0.0) consider(-d / b);
  } else {
    const double discriminant = b * b - 4.0 * a * d;
    if (discriminant >= 0.0) {
      // The root of larger magnitude without cancellation, the other from the product of roots.
      const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
      consider(q / a);
      if (q != 0.0) consider(d / q);
    }
  }
  return largest;
}

}  // namespace

BlendElasticBound elastic_limits_along_blend(const Plate& plate, const ControlPoints& a,
                                             const ControlPoints& b, int samples) {
  if (samples < 2)
    throw std::invalid_argument("elastic_limits_along_blend: need at least 2 samples");
  if (a.cols() < 3 || a.cols() != b.cols())
    throw std::invalid_argument("elastic_limits_along_blend: need two shapes of >= 3 points");
  BlendElasticBound bound;
  bound.strain_limit = plate.material.yield_strain;
  bound.curvature_limit = plate.curvature_limit();
  const Eigen::Matrix2Xd tangent_a = hodograph(a), tangent_b = hodograph(b);
  const Eigen::Matrix2Xd tangents_a = sample_bezier(tangent_a, samples);
  const Eigen::Matrix2Xd tangents_b = sample_bezier(tangent_b, samples);
  const Eigen::Matrix2Xd seconds_a = sample_bezier(hodograph(tangent_a), samples);
  const Eigen::Matrix2Xd seconds_b = sample_bezier(hodograph(tangent_b), samples);
  const double length = plate.length;
  for (int j = 0; j < samples; ++j) {
    const Eigen::Vector2d t0 = tangents_a.col(j), dt = tangents_b.col(j) - t0;
    const Eigen::Vector2d d0 = seconds_a.col(j), dd = seconds_b.col(j) - d0;
    const double least_speed = least_norm_on_segment(t0, dt);
    const double largest_speed = std::max(t0.norm(), (t0 + dt).norm());
    bound.max_strain = std::max({bound.max_strain, std::abs(least_speed - length) / length,
                                 std::abs(largest_speed - length) / length});
    const double bending =
        largest_quadratic_magnitude(cross(t0, d0), cross(t0, dd) + cross(dt, d0), cross(dt, dd));
    // A tangent that vanishes somewhere on the way (a cusp) has no curvature bound: NaN fails.
    const double curvature = least_speed > 0.0 ? bending / (least_speed * least_speed * least_speed)
                                               : std::numeric_limits<double>::quiet_NaN();
    bound.max_curvature = std::isnan(curvature) || std::isnan(bound.max_curvature)
                              ? std::numeric_limits<double>::quiet_NaN()
                              : std::max(bound.max_curvature, curvature);
  }
  bound.within =
      bound.max_strain <= bound.strain_limit && bound.max_curvature <= bound.curvature_limit;
  return bound;
}

BlendElasticBound elastica_limits_along_blend(const Plate& plate, const Eigen::Matrix2Xd& a,
                                              const Eigen::Matrix2Xd& b) {
  if (a.cols() < 3 || a.cols() != b.cols())
    throw std::invalid_argument("elastica_limits_along_blend: need two shapes of >= 3 points");
  BlendElasticBound bound;
  bound.strain_limit = plate.material.yield_strain;
  bound.curvature_limit = plate.curvature_limit();
  const Eigen::Index segments = a.cols() - 1;
  const Eigen::Matrix2Xd from = a.rightCols(segments) - a.leftCols(segments);
  const Eigen::Matrix2Xd change = b.rightCols(segments) - b.leftCols(segments) - from;
  double turn = 0.0;
  for (Eigen::Index j = 0; j + 1 < segments; ++j) {
    const Eigen::Vector2d p0 = from.col(j), dp = change.col(j);
    const Eigen::Vector2d q0 = from.col(j + 1), dq = change.col(j + 1);
    const double crosses[3] = {cross(p0, q0), cross(p0, dq) + cross(dp, q0), cross(dp, dq)};
    const double dots[3] = {p0.dot(q0), p0.dot(dq) + dp.dot(q0), dp.dot(dq)};
    const double least_dot = least_quadratic_value(dots[0], dots[1], dots[2]);
    // NaN coordinates make both comparisons false: the bound is then NaN and fails.
    const double angle = least_dot > 0.0    ? std::atan(largest_ratio(crosses, dots))
                         : least_dot <= 0.0 ? std::numbers::pi
                                            : std::numeric_limits<double>::quiet_NaN();
    turn = std::isnan(angle) || std::isnan(turn) ? std::numeric_limits<double>::quiet_NaN()
                                                 : std::max(turn, angle);
  }
  bound.max_curvature = turn * static_cast<double>(segments) / plate.length;
  bound.within = bound.max_curvature <= bound.curvature_limit;
  return bound;
}

}  // namespace fprm
