#include "fprm/planning/plate_moves.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastica_shape.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

// Arc-length table resolution: chords of the Bezier midline at this many parameters per control
// point. The table only locates the trailing edge on the track; its point and tangent are then
// evaluated on the curve exactly, so the table's chord error (relative ~1e-5 here) only shifts
// the slide distance, not the shape.
constexpr int kSamplesPerControlPoint = 32;

struct PlanarFrame {
  Eigen::Vector2d point;  // (x1, x3) in the plate frame
  double angle = 0.0;     // tangent angle from x1 toward x3, rad
};

double signed_curvature(const BezierCurve& curve, double u) {
  const Eigen::Vector2d d1 = curve.evaluate(u, 1), d2 = curve.evaluate(u, 2);
  return (d1.x() * d2.y() - d1.y() * d2.x()) / std::pow(d1.norm(), 3);
}

// The frame reached from `from` after `length` metres (negative: backwards) on the circle of
// curvature `curvature` tangent to it. (A clothoid continuing the curvature's rate was measured
// to leave the track more: the Bezier midline's curvature rate at its ends is not reliable.)
PlanarFrame continue_on_circle(const PlanarFrame& from, double curvature, double length) {
  const double turn = curvature * length;
  PlanarFrame to;
  to.angle = from.angle + turn;
  if (std::abs(turn) < 1e-9) {
    to.point = from.point + length * Eigen::Vector2d(std::cos(from.angle), std::sin(from.angle));
  } else {
    to.point = from.point + Eigen::Vector2d(std::sin(to.angle) - std::sin(from.angle),
                                            std::cos(from.angle) - std::cos(to.angle)) /
                                curvature;
  }
  return to;
}

// Signed curvature of either model's shape at the first (true) or second edge: the Bezier
// curve's, or the turning of the polyline's two end segments per their mean length.
double end_curvature(const Plate& plate, const ControlPoints& shape, bool first) {
  if (!shapes_are_polylines(plate)) return signed_curvature(BezierCurve(shape), first ? 0.0 : 1.0);
  const Eigen::Index k = first ? 0 : shape.cols() - 3;
  const Eigen::Vector2d e1 = shape.col(k + 1) - shape.col(k);
  const Eigen::Vector2d e2 = shape.col(k + 2) - shape.col(k + 1);
  return turning_angle(e1, e2) / (0.5 * (e1.norm() + e2.norm()));
}

// The midline as a slide follows it, for either model's shape (plate_shape.hpp): cumulative
// chord lengths of the Bezier curve sampled at uniform parameters, or of the polyline's
// vertices, locate an arc length along it; its frame there is evaluated on the curve, or
// interpolated between the polyline's vertex tangents.
class MidlineTrack {
 public:
  MidlineTrack(const Plate& plate, const ControlPoints& shape) {
    if (shapes_are_polylines(plate)) {
      points_ = shape;
      const Eigen::Matrix2Xd normals = polyline_vertex_normals(shape);
      tangents_.resize(2, normals.cols());
      tangents_.row(0) = normals.row(1);
      tangents_.row(1) = -normals.row(0);
    } else {
      curve_.emplace(shape);
      points_ = curve_->sample(kSamplesPerControlPoint * (curve_->degree() + 1));
    }
    walked_.assign(points_.cols(), 0.0);
    for (Eigen::Index j = 1; j < points_.cols(); ++j)
      walked_[j] = walked_[j - 1] + (points_.col(j) - points_.col(j - 1)).norm();
  }

  double length() const { return walked_.back(); }

  // The frame at arc length s from the first edge (the second edge's beyond the end), its angle
  // unwrapped toward `angle_hint`.
  PlanarFrame frame_at(double s, double angle_hint) const {
    const double u = parameter(s);
    Eigen::Vector2d point, tangent;
    if (curve_) {
      point = curve_->evaluate(u);
      tangent = curve_->evaluate(u, 1);
    } else {
      const double at = u * static_cast<double>(points_.cols() - 1);
      const Eigen::Index k = std::min(static_cast<Eigen::Index>(at), points_.cols() - 2);
      const double t = at - static_cast<double>(k);
      point = (1.0 - t) * points_.col(k) + t * points_.col(k + 1);
      tangent = (1.0 - t) * tangents_.col(k) + t * tangents_.col(k + 1);
    }
    const double angle = std::atan2(tangent.y(), tangent.x());
    const double turns = std::round((angle_hint - angle) / (2.0 * std::numbers::pi));
    return {point, angle + 2.0 * std::numbers::pi * turns};
  }

 private:
  // The fraction (the Bezier parameter u) at arc length s from the first edge (1 beyond the
  // end), linear between the table's points.
  double parameter(double s) const {
    const auto after = std::lower_bound(walked_.begin() + 1, walked_.end(), s);
    if (after == walked_.end()) return 1.0;
    const auto j = static_cast<double>(after - walked_.begin());
    const double chord = *after - *(after - 1);
    return (j - 1.0 + (s - *(after - 1)) / chord) / double(points_.cols() - 1);
  }

  std::optional<BezierCurve> curve_;
  Eigen::Matrix2Xd points_, tangents_;
  std::vector<double> walked_;
};

// The grasp and pose that put the plate's first edge at `first` and its second at `second`,
// both planar frames in the current plate frame.
SlideTarget regrasped(const Pose& pose, const PlanarFrame& first, const PlanarFrame& second,
                      double max_chord) {
  // The new grasp is the second edge seen from the first edge's new frame.
  const double c = std::cos(first.angle), s = std::sin(first.angle);
  Eigen::Vector2d chord = second.point - first.point;
  if (chord.norm() > max_chord) chord *= max_chord / chord.norm();
  SlideTarget target;
  target.grasp = Grasp{c * chord.x() + s * chord.y(), -s * chord.x() + c * chord.y(),
                       second.angle - first.angle};
  // The plate frame turns by the new first edge's angle about its x2 axis: x1 toward x3 is a
  // rotation by minus that angle about x2 (right-handed).
  const Eigen::Matrix3d rotation = rotation_matrix(pose.rotation);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(-first.angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  target.pose.translation =
      pose.translation + rotation * Eigen::Vector3d(first.point.x(), 0.0, first.point.y());
  target.pose.rotation = rotation_vector(rotation * turn);
  return target;
}

PlanarFrame second_edge(const Grasp& grasp) { return {{grasp.x1, grasp.x3}, grasp.theta}; }

}  // namespace

SlideTarget slide_target(const Plate& plate, const Configuration& configuration, double distance,
                         SlideLead lead) {
  const MidlineTrack track(plate, configuration.shape);
  const auto lead_curvature = [&](bool first) {
    return lead == SlideLead::on_circle ? end_curvature(plate, configuration.shape, first) : 0.0;
  };
  const PlanarFrame first{Eigen::Vector2d::Zero(), 0.0};
  const PlanarFrame second = second_edge(configuration.grasp);
  PlanarFrame new_first, new_second;
  if (distance >= 0.0) {
    new_first = track.frame_at(distance, first.angle);
    new_second = continue_on_circle(second, lead_curvature(false), distance);
  } else {
    new_first = continue_on_circle(first, lead_curvature(true), distance);
    new_second = track.frame_at(track.length() + distance, second.angle);
  }
  return regrasped(configuration.pose, new_first, new_second, plate.length);
}

double slide_step_length(const Plate& plate, const Configuration& configuration, double swing) {
  const double curvature = end_curvature(plate, configuration.shape, true);
  return swing / (1.0 + std::abs(curvature) * plate.length);
}

SlideTarget one_handed_target(const Configuration& configuration, GraspedEdge edge, double d1,
                              double d3, double turn) {
  PlanarFrame first{Eigen::Vector2d::Zero(), 0.0};
  PlanarFrame second = second_edge(configuration.grasp);
  PlanarFrame& moving = edge == GraspedEdge::first ? first : second;
  moving.point += Eigen::Vector2d(d1, d3);
  moving.angle += turn;
  return regrasped(configuration.pose, first, second, std::numeric_limits<double>::infinity());
}

}  // namespace fprm
