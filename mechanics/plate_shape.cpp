#include "fprm/mechanics/plate_shape.hpp"

#include <algorithm>
#include <stdexcept>

#include "fprm/geometry/midline_self_contact.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/elastica_midline.hpp"
#include "fprm/mechanics/elastica_shape.hpp"

namespace fprm {

namespace {

// The polyline at `samples` uniform fractions of its length (its vertices are at equal arc
// length, so of its vertex count).
Eigen::Matrix2Xd polyline_samples(const Eigen::Matrix2Xd& points, int samples) {
  const double segments = static_cast<double>(points.cols() - 1);
  Eigen::Matrix2Xd out(2, samples);
  for (int j = 0; j < samples; ++j) {
    const double at = segments * j / (samples - 1);
    const Eigen::Index k = std::min(static_cast<Eigen::Index>(at), points.cols() - 2);
    const double t = at - static_cast<double>(k);
    out.col(j) = (1.0 - t) * points.col(k) + t * points.col(k + 1);
  }
  return out;
}

}  // namespace

bool shapes_are_polylines(const Plate& plate) { return plate.model == PlateModel::elastica; }

double polyline_shape_error(const Plate& plate, Eigen::Index vertices) {
  const double chord = plate.length / static_cast<double>(vertices - 1);
  return plate.curvature_limit() * chord * chord / 8.0 + kElasticaNodeAccuracy * plate.length;
}

TriangleMesh shape_mesh(const Plate& plate, const ControlPoints& shape,
                        const PlateMeshOptions& options) {
  if (!shapes_are_polylines(plate))
    return triangulate_plate(BezierCurve(shape), plate.width, options);
  return triangulate_polyline_plate(shape, polyline_vertex_normals(shape), plate.width, options);
}

Eigen::Matrix2Xd shape_samples(const Plate& plate, const ControlPoints& shape, int samples) {
  if (samples < 2) throw std::invalid_argument("shape_samples: need at least 2 samples");
  if (!shapes_are_polylines(plate)) return BezierCurve(shape).sample(samples);
  return polyline_samples(shape, samples);
}

double shape_self_distance(const Plate& plate, const ControlPoints& shape, double cap) {
  const SelfDistanceOptions options = self_contact_options(plate, cap);
  if (!shapes_are_polylines(plate)) return self_distance(BezierCurve(shape), options);
  return polyline_self_distance(shape, polyline_shape_error(plate, shape.cols()), options);
}

}  // namespace fprm
