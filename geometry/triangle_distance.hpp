#pragma once
/// Exact (to floating-point rounding) narrow-phase primitives between triangles, segments and
/// points in R^3: the leaf tests of CollisionWorld and the brute-force reference of its tests.
/// Pure functions, thread-safe. Triangles must be non-degenerate (non-zero area).

#include <Eigen/Core>

namespace fprm {

/// True when the closed triangles (a0, a1, a2) and (b0, b1, b2) share at least one point
/// (touching counts). Möller's interval test (J. Graphics Tools 2(2), 1997) with plane
/// rejections first, and a 2D edge/containment test for coplanar pairs.
bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                         const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                         const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// Squared distance from point p to the closed triangle (a, b, c) (Ericson, Real-Time Collision
/// Detection, 5.1.5).
double point_triangle_squared_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Squared distance between segments [p0, p1] and [q0, q1] (Ericson 5.1.9; parallel and
/// degenerate segments included).
double segment_segment_squared_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                        const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// Squared minimum distance between two closed triangles: 0 if they intersect, else the least
/// of the 6 vertex-triangle and 9 edge-edge distances (one of which attains it).
double triangle_squared_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                 const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                                 const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

}  // namespace fprm
