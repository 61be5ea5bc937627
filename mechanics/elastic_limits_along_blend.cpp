#include "fprm/mechanics/elastic_limits_along_blend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

}  // namespace fprm
