#pragma once
/// Grasping constraints (paper sections 2.1 and 2.5).

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// The second edge passes through (x1, 0, x3) with tangent (cos theta, 0, sin theta); the first
/// edge is at the origin with tangent (1, 0, 0). Metres and radians.
struct Grasp {
  double x1 = 0.0;
  double x3 = 0.0;
  double theta = 0.0;
};

/// A box of grasps (x1, x3 in metres, theta in radians), ends included: what the planner samples
/// and the wrench sampler keeps.
struct GraspBounds {
  Grasp min;
  Grasp max;
  bool contains(const Grasp& grasp) const;
};

/// Overwrites P0, P1, P(n-1), Pn of `points` (2 x (n+1)) with the values the grasp fixes:
/// P0 = (0,0), P1 = (L/n, 0), P(n-1) = (x1 - (L/n) cos theta, x3 - (L/n) sin theta), Pn = (x1, x3).
void apply_grasp(const Plate& plate, const Grasp& grasp, ControlPoints& points);

/// True if the grasp can be met by an inextensible plate of length L: the chord from the first
/// edge to the second is at most L. Grasps beyond that force stretching and are never admissible.
bool grasp_reachable(const Plate& plate, const Grasp& grasp);

}  // namespace fprm
