#pragma once
/// The motion between two configurations (docs/path-format.md, "The motion"), and tight bounds
/// on how the plate's points move along it.

#include "fprm/planning/configuration.hpp"

namespace fprm {

/// The configuration at fraction s in [0, 1] of the motion from a to b: grasp, control points and
/// translation linear, rotation along the shortest rotation (slerp; interpolate(Pose)). Every
/// reader of a path (validate, sweep, render) moves the plate this way between waypoints.
/// Preconditions: equal control-point counts.
Configuration interpolate(const Configuration& a, const Configuration& b, double s);

/// An upper bound (m), tight to about 1 %, of the largest distance any point of the plate
/// (the midsurface, x2 in [-W/2, W/2]) moves from a to b: max over (u, x2) of |p_b - p_a|. The
/// displacement is a Bézier curve in u (affine in x2, so extreme at the width edges); it is
/// evaluated at kMotionSamples parameters and the gap between samples bounded through its
/// second hodograph, unless its control vectors' hull bound (displacement_bound, which can be
/// larger by half for smooth changes) is smaller. Never below the true value, never above
/// displacement_bound: a step the planner takes by displacement_bound is never too long here.
double largest_displacement(const Plate& plate, const Configuration& a, const Configuration& b);

/// An upper bound (m) of the speed of the plate's points along the motion from a to b: every
/// point p(s) satisfies |p(s) - p(s')| <= bound |s - s'| for s, s' in [0, 1]. Equal to the
/// largest displacement for a motion without rotation; with a rotation by phi it exceeds the
/// true speed by at most phi/2 (|control-point motion| + |translation|), a second-order term.
/// This is the delta of the step certificate (docs/path-format.md, "Certificate").
double motion_speed_bound(const Plate& plate, const Configuration& a, const Configuration& b);

/// Samples of the Bézier maximum in largest_displacement and motion_speed_bound: the sampling
/// gap adds at most n (n - 1) max|D_{j+2} - 2 D_{j+1} + D_j| / (8 (kMotionSamples - 1)^2)
/// (D the control vectors of the bounded curve): 0.7 % of max|D| at 16 control points in the
/// worst case, far less for the smooth changes of equilibria.
inline constexpr int kMotionSamples = 64;

}  // namespace fprm
