#include "fprm/planning/configuration_motion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <utility>

#include "fprm/geometry/uniform_bernstein.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

// Upper bound of max over u in [0, 1] of |sum_j B_j(u) controls_j| (3 x (n+1) controls), the
// smaller of two: the largest sample plus the most the curve can leave the chord between two
// neighbouring samples, du^2 / 8 max |B''| with |B''| <= n (n - 1) max_j |controls_{j+2} -
// 2 controls_{j+1} + controls_j| (the second hodograph's convex hull; the norm along the chord
// is at most its larger end's), and the largest control vector (the curve's convex hull). The
// first is the tighter for smooth controls; the second for alternating ones, and it is what the
// planner steps by (displacement_bound), so that no bound here refuses a step it took.
double bezier_norm_bound(const Eigen::Matrix3Xd& controls) {
  const int n = static_cast<int>(controls.cols()) - 1;
  const double hull = controls.colwise().norm().maxCoeff();
  if (n < 2) return hull;
  const Eigen::Matrix3Xd samples =
      controls * uniform_bernstein_values(n, kMotionSamples).transpose();
  const Eigen::Matrix3Xd second =
      controls.rightCols(n - 1) - 2.0 * controls.middleCols(1, n - 1) + controls.leftCols(n - 1);
  const double gap = 1.0 / (kMotionSamples - 1);
  return std::min(hull, samples.colwise().norm().maxCoeff() +
                            gap * gap / 8.0 * n * (n - 1) * second.colwise().norm().maxCoeff());
}

// The same bound for the plate's shapes: a polyline's norm peaks at a vertex (each of its
// points is a convex combination of two), so for the elastica the largest vector is exact.
double shape_norm_bound(const Plate& plate, const Eigen::Matrix3Xd& controls) {
  if (shapes_are_polylines(plate)) return controls.colwise().norm().maxCoeff();
  return bezier_norm_bound(controls);
}

// Plate-frame points (x1, x2, x3) of the control points on the width edge x2 = side.
Eigen::Matrix3Xd edge_points(const ControlPoints& shape, double side) {
  Eigen::Matrix3Xd points(3, shape.cols());
  points.row(0) = shape.row(0);
  points.row(1).setConstant(side);
  points.row(2) = shape.row(1);
  return points;
}

}  // namespace

Configuration interpolate(const Configuration& a, const Configuration& b, double s) {
  Configuration out;
  out.grasp = interpolate(a.grasp, b.grasp, s);
  out.pose = interpolate(a.pose, b.pose, s);
  out.shape = (1.0 - s) * a.shape + s * b.shape;
  return out;
}

double largest_displacement(const Plate& plate, const Configuration& a, const Configuration& b) {
  const Eigen::Matrix3d ra = rotation_matrix(a.pose.rotation);
  const Eigen::Matrix3d rb = rotation_matrix(b.pose.rotation);
  const Eigen::Vector3d shift = b.pose.translation - a.pose.translation;
  double worst = 0.0;
  for (const double side : {-0.5 * plate.width, 0.5 * plate.width}) {
    const Eigen::Matrix3Xd moved =
        (rb * edge_points(b.shape, side) - ra * edge_points(a.shape, side)).colwise() + shift;
    worst = std::max(worst, shape_norm_bound(plate, moved));
  }
  return worst;
}

double motion_speed_bound(const Plate& plate, const Configuration& a, const Configuration& b) {
  const Eigen::Matrix3d ra = rotation_matrix(a.pose.rotation);
  const Eigen::AngleAxisd turn(ra.transpose() * rotation_matrix(b.pose.rotation));
  const double phi = turn.angle();
  const Eigen::Vector3d axis = phi > 0.0 ? Eigen::Vector3d(turn.axis()) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d shift = b.pose.translation - a.pose.translation;
  // The translation seen from the plate frame at mid-motion.
  const Eigen::Vector3d shift_mid = (ra * Eigen::AngleAxisd(0.5 * phi, axis)).transpose() * shift;
  const ControlPoints change = b.shape - a.shape;
  const double shape_speed = change.colwise().norm().maxCoeff();
  double worst = 0.0;
  for (const double side : {-0.5 * plate.width, 0.5 * plate.width}) {
    const Eigen::Matrix3Xd middle = 0.5 * (edge_points(a.shape, side) + edge_points(b.shape, side));
    Eigen::Matrix3Xd speed(3, middle.cols());
    for (Eigen::Index j = 0; j < middle.cols(); ++j)
      speed.col(j) = phi * axis.cross(middle.col(j)) + shift_mid;
    speed.row(0) += change.row(0);
    speed.row(2) += change.row(1);
    worst = std::max(worst, shape_norm_bound(plate, speed));
  }
  return worst + 0.5 * phi * (shape_speed + shift.norm());
}

}  // namespace fprm
