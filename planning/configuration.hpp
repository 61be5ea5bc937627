#pragma once
/// Configurations of the grasped plate (paper section 3): grasp × rigid transform, plus the
/// equilibrium shape the plate was solved to.

#include <Eigen/Core>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// One point of the 9-DOF configuration space with the equilibrium it stands for. The shape is
/// stored because several equilibria can share a grasp (a plate buckled up or down).
struct Configuration {
  Grasp grasp;
  Pose pose;
  ControlPoints shape;  ///< 2 x (n+1) control points in the plate frame, consistent with `grasp`
};

/// Pose at fraction s in [0, 1] of the motion from a to b: translation linear, rotation along the
/// geodesic (quaternion slerp). The paper interpolates the rotation vector linearly; the geodesic
/// is used instead because it is the shortest rotation and independent of the vector's branch.
Pose interpolate(const Pose& a, const Pose& b, double s);

/// Grasp at fraction s of the straight segment from a to b in (x1, x3, theta) (paper section 3.1).
Grasp interpolate(const Grasp& a, const Grasp& b, double s);

/// An upper bound (metres) on how far any point of the plate moves between configurations a and
/// b, as the largest distance between corresponding world-frame control points taken on both width
/// edges, x2 = ±W/2. It bounds every plate point: a point of the surface is a convex (Bernstein)
/// combination of those control points with the same weights in a and b, and is affine across the
/// width. Preconditions: both shapes have plate.control_points columns.
double displacement_bound(const Plate& plate, const Configuration& a, const Configuration& b);

/// The world-frame control points of `shape` under `pose` on both width edges, x2 = -W/2 and
/// +W/2 in turn (3 x 2 plate.control_points): what displacement_bound compares, for a caller
/// that compares one configuration with several.
Eigen::Matrix3Xd edge_control_points(const Plate& plate, const ControlPoints& shape,
                                     const Pose& pose);

/// Largest distance between corresponding columns of two point sets of equal size;
/// displacement_bound(a, b) is that of their edge_control_points.
double largest_column_distance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b);

/// Largest distance (metres) between corresponding control points of two shapes of equal size.
double max_control_point_distance(const ControlPoints& a, const ControlPoints& b);

}  // namespace fprm
