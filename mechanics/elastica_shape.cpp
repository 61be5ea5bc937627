#include "fprm/mechanics/elastica_shape.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_text.hpp"
#include "fprm/mechanics/elastica_midline.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

// Fewest segments: a polyline's tangent is constant along a segment, and the slides and the
// blend bounds read it at the vertices; 16 is the Bezier model's default control-point count.
constexpr int kMinShapeSegments = 16;

bool at_full_extension(const Plate& plate, const Grasp& grasp) {
  return std::hypot(grasp.x1, grasp.x3) >= plate.length;
}

}  // namespace

int elastica_shape_segments(const Plate& plate, double tolerance) {
  const double floor = kElasticaNodeAccuracy * plate.length;
  if (!(tolerance > floor))
    throw InputError("", "chordal_tolerance", number_text(tolerance),
                     "must exceed the elastica's node accuracy " + number_text(floor) + " m");
  int segments = kMinShapeSegments;
  while (polyline_shape_error(plate, segments + 1) > tolerance) {
    if (segments >= kMaxElasticaShapeSegments)
      throw InputError("", "chordal_tolerance", number_text(tolerance),
                       "needs more than " + std::to_string(kMaxElasticaShapeSegments) +
                           " elastica segments along the plate");
    segments *= 2;
  }
  return segments;
}

ElasticaOptions elastica_shape_options(const Plate& plate, int segments) {
  constexpr double kLongestTurnPerStep = 0.1;  // kappa_max h, rad
  const double needed = plate.curvature_limit() * plate.length / kLongestTurnPerStep;
  ElasticaOptions options;
  options.steps = segments;
  while (options.steps < needed && options.steps < kMaxElasticaShapeSegments) options.steps *= 2;
  return options;
}

Eigen::Matrix2Xd elastica_shape(const ElasticaSolution& solution, int segments) {
  const Eigen::Index steps = solution.nodes.cols() - 1;
  if (segments < 1 || steps % segments != 0)
    throw std::invalid_argument("elastica_shape: " + std::to_string(segments) +
                                " segments do not divide the trace's " + std::to_string(steps) +
                                " steps");
  const Eigen::Index stride = steps / segments;
  Eigen::Matrix2Xd points(2, segments + 1);
  for (int j = 0; j <= segments; ++j) points.col(j) = solution.nodes.col(j * stride);
  return points;
}

ElasticaSolution continued_elastica(const ElasticaSolver& solver, const Grasp& grasp,
                                    const Eigen::Matrix2Xd& start) {
  if (at_full_extension(solver.plate(), grasp)) return solver.solve(grasp);
  return solver.solve(grasp, start);
}

ElasticaSolution continued_elastica(const ElasticaSolver& solver, const Grasp& grasp,
                                    const StartWrench& start) {
  if (at_full_extension(solver.plate(), grasp)) return solver.solve(grasp);
  return solver.solve(grasp, start.curvature, start.force);
}

double turning_angle(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(from.x() * to.y() - from.y() * to.x(), from.dot(to));
}

Eigen::Matrix2Xd polyline_vertex_normals(const Eigen::Matrix2Xd& points) {
  const Eigen::Index count = points.cols();
  if (count < 2) throw std::invalid_argument("polyline_vertex_normals: need at least 2 points");
  Eigen::Matrix2Xd tangents(2, count - 1);
  for (Eigen::Index j = 0; j + 1 < count; ++j)
    tangents.col(j) = (points.col(j + 1) - points.col(j)).normalized();
  Eigen::Matrix2Xd normals(2, count);
  for (Eigen::Index j = 0; j < count; ++j) {
    Eigen::Vector2d tangent = j == 0 ? Eigen::Vector2d(tangents.col(0))
                              : j == count - 1
                                  ? Eigen::Vector2d(tangents.col(count - 2))
                                  : Eigen::Vector2d(tangents.col(j - 1) + tangents.col(j));
    // Two opposite segments (a fold back) have no bisector; the earlier one's normal stands.
    if (!(tangent.norm() > 0.0)) tangent = tangents.col(j - 1);
    tangent.normalize();
    normals.col(j) << -tangent.y(), tangent.x();
  }
  return normals;
}

double polyline_bending_energy(const Plate& plate, const Eigen::Matrix2Xd& points) {
  const Eigen::Index segments = points.cols() - 1;
  const double chord = plate.length / static_cast<double>(segments);
  double sum = 0.0;
  for (Eigen::Index j = 1; j < segments; ++j) {
    const double turn =
        turning_angle(points.col(j) - points.col(j - 1), points.col(j + 1) - points.col(j));
    sum += turn * turn;
  }
  return 0.5 * plate.bending_stiffness() * sum / chord;
}

}  // namespace fprm
