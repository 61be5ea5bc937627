#pragma once
/// Goal shapes of the bundled scenes: the plate bent into a circular arc. A constant-curvature
/// arc meets the clamped end conditions with zero end force, so it is an equilibrium of the
/// inextensible plate (paper section 2.5); its control points are the warm start that tells the
/// solver which equilibrium the scene means.

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm::meshgen {

/// The grasp that bends a plate of `length` (m) into an arc turning by `turning` rad (> 0):
/// radius R = length / turning, x1 = R sin(turning), x3 = R (1 - cos(turning)),
/// theta = turning; lengths rounded to 0.1 mm and the angle to 1e-4 rad so files stay readable.
Grasp arc_grasp(double length, double turning);

/// Control points (2 x plate.control_points) whose Bézier curve best fits, in least squares at
/// 200 uniform parameters, the arc of `turning` rad traversed at constant speed, with the four
/// control points that `grasp` fixes held exactly (apply_grasp).
ControlPoints arc_control_points(const Plate& plate, const Grasp& grasp, double turning);

}  // namespace fprm::meshgen
