#include "fprm/planning/wrench_step.hpp"

#include <algorithm>
#include <cmath>

#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

ElasticaOptions coarse_elastica() {
  // The end point's error is O(steps^-4): 512 steps are within 1e-9 L at curvatures up to 16/L
  // (ElasticaOptions), so 64 are within about 4e-6 L, far below a step's length.
  ElasticaOptions options;
  options.steps = 64;
  options.tolerance = 1e-8;
  return options;
}

}  // namespace

WrenchStep::WrenchStep(const Plate& plate, double length)
    : elastica_(plate, coarse_elastica()),
      curvature_scale_(length / (plate.length * plate.length)),
      force_scale_(3.0 * plate.bending_stiffness() * length /
                   (plate.length * plate.length * plate.length)) {}

std::optional<StartWrench> WrenchStep::fit(const Grasp& grasp, const ControlPoints& shape) const {
  // A polyline shape is its own midline; a Bezier one is sampled at twice its control points,
  // and at least the 8 points the fit needs.
  const int samples = std::max(8, 2 * static_cast<int>(shape.cols()));
  const ElasticaSolution fitted = elastica_.solve(grasp, shapes_are_polylines(elastica_.plate())
                                                             ? Eigen::Matrix2Xd(shape)
                                                             : sample_bezier(shape, samples));
  if (!fitted.converged) return std::nullopt;
  return StartWrench{fitted.curvature[0], fitted.force};
}

Grasp WrenchStep::aim(const StartWrench& start, const Eigen::Vector3d& draw) const {
  const double half_width = std::sqrt(3.0);
  const Eigen::Vector2d force =
      start.force + half_width * force_scale_ * Eigen::Vector2d(draw[1], draw[2]);
  return elastica_.integrate(start.curvature + half_width * curvature_scale_ * draw[0], force)
      .grasp;
}

}  // namespace fprm
