#include "meshes/generator/witness_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/planning/configuration_motion.hpp"
#include "meshes/generator/arc_shape.hpp"

namespace fprm::meshgen {

Grasp exact_arc_grasp(double length, double turning) {
  if (turning == 0.0) return {length, 0.0, 0.0};
  const double radius = length / turning;
  return {radius * std::sin(turning), radius * (1.0 - std::cos(turning)), turning};
}

namespace {

Configuration admissible(const ShapeResult& result, const Grasp& grasp, const Pose& pose) {
  if (!result.admissible)
    throw std::runtime_error("witness: the equilibrium at grasp [" + std::to_string(grasp.x1) +
                             ", " + std::to_string(grasp.x3) + ", " + std::to_string(grasp.theta) +
                             "] is not admissible");
  return {grasp, pose, result.shape};
}

}  // namespace

Configuration keyframe_configuration(const Plate& plate, const ShapeSolver& solver,
                                     const Keyframe& keyframe) {
  const Grasp grasp = exact_arc_grasp(plate.length, keyframe.turning);
  if (keyframe.turning == 0.0) return admissible(solver.solve(grasp), grasp, keyframe.pose);
  return admissible(solver.solve(grasp, arc_control_points(plate, grasp, keyframe.turning)), grasp,
                    keyframe.pose);
}

std::vector<Configuration> witness_motion(const Plate& plate, const ShapeSolver& solver,
                                          const std::vector<Keyframe>& keyframes, double step) {
  if (keyframes.empty()) return {};
  std::vector<Configuration> path{keyframe_configuration(plate, solver, keyframes.front())};
  for (std::size_t k = 1; k < keyframes.size(); ++k) {
    const Keyframe& a = keyframes[k - 1];
    const Keyframe& b = keyframes[k];
    // Subdivide until every step is short enough; shapes are continued waypoint to waypoint.
    for (std::size_t parts = 1;; parts *= 2) {
      if (parts > (std::size_t{1} << 20))
        throw std::runtime_error("witness: a keyframe step does not converge");
      std::vector<Configuration> piece;
      piece.reserve(parts);  // `previous` points into it
      bool short_enough = true;
      const Configuration* previous = &path.back();
      for (std::size_t i = 1; i <= parts && short_enough; ++i) {
        const double s = double(i) / double(parts);
        const Grasp grasp = exact_arc_grasp(plate.length, (1.0 - s) * a.turning + s * b.turning);
        const Pose pose = interpolate(a.pose, b.pose, s);
        piece.push_back(
            admissible(solver.solve(grasp, previous->shape, previous->grasp), grasp, pose));
        short_enough = displacement_bound(plate, *previous, piece.back()) <= step;
        previous = &piece.back();
      }
      if (!short_enough) continue;
      path.insert(path.end(), piece.begin(), piece.end());
      break;
    }
  }
  return path;
}

std::vector<Eigen::Vector3d> plate_points(const Plate& plate, const Configuration& c,
                                          double spacing) {
  const BezierCurve midline(c.shape);
  // The curve's speed is at most n times its longest control-polygon edge.
  double edge = 0.0;
  for (Eigen::Index i = 1; i < c.shape.cols(); ++i)
    edge = std::max(edge, (c.shape.col(i) - c.shape.col(i - 1)).norm());
  const int along = std::max(2, int(std::ceil(plate.degree() * edge / spacing)) + 1);
  const int across = std::max(2, int(std::ceil(plate.width / spacing)) + 1);
  const Eigen::Matrix2Xd curve = midline.sample(along);
  const Eigen::Isometry3d pose = isometry(c.pose);
  std::vector<Eigen::Vector3d> points;
  points.reserve(std::size_t(along) * std::size_t(across));
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < across; ++j) {
      const double x2 = plate.width * (double(j) / double(across - 1) - 0.5);
      points.push_back(pose * Eigen::Vector3d(curve(0, i), x2, curve(1, i)));
    }
  return points;
}

SweptSamples swept_samples(const Plate& plate, const std::vector<Configuration>& path,
                           double spacing) {
  SweptSamples out;
  // A grid of `spacing` leaves every midsurface point within spacing / sqrt(2) of a grid point;
  // configurations `spacing` apart leave every configuration of the motion within spacing / 2.
  out.error = spacing / std::sqrt(2.0) + spacing / 2.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const std::size_t parts =
        k == 0 ? 1
               : std::max<std::size_t>(
                     1, std::size_t(std::ceil(largest_displacement(plate, path[k - 1], path[k]) /
                                              spacing)));
    for (std::size_t i = k == 0 ? parts : 1; i <= parts; ++i) {
      const Configuration c =
          k == 0 ? path[0] : interpolate(path[k - 1], path[k], double(i) / double(parts));
      const std::vector<Eigen::Vector3d> points = plate_points(plate, c, spacing);
      out.points.insert(out.points.end(), points.begin(), points.end());
    }
  }
  return out;
}

}  // namespace fprm::meshgen
