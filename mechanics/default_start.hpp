#pragma once
/// The solver's documented deterministic default start (internal header).

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// The cubic Hermite curve from (0, 0) with tangent (L, 0) to (x1, x3) with tangent
/// L (cos theta, sin theta) — in Bézier form (P0, P0 + t0/3, P3 - t3/3, P3) — degree-elevated to
/// n = plate.control_points - 1, so it meets all four grasp constraints exactly. For pure
/// end-shortening it is the straight compressed plate, a saddle the solver then leaves.
ControlPoints hermite_default_start(const Plate& plate, const Grasp& grasp);

/// The least-squares Bézier curve of plate.control_points control points through `samples`
/// (2 x (K+1), K >= plate.control_points, points at equal arc length s = k L / K of a curve from
/// the origin to the grasp end) at the parameters u = k / K, with the four grasped control
/// points held at their values (apply_grasp). Parameter proportional to arc length is what an
/// inextensible plate's Bézier model approaches (constant speed |t| = L).
ControlPoints fit_arc_length_samples(const Plate& plate, const Grasp& grasp,
                                     const Eigen::Matrix2Xd& samples);

/// Degree elevation of a Bézier curve by one (same curve, one more control point).
ControlPoints elevate_degree(const ControlPoints& points);

}  // namespace fprm
