#pragma once
/// Moves a fitter makes with a part held by two edges, as targets for the local planner:
/// follow-the-leader slides along the plate's own midline (pushing a part into, or pulling it
/// out of, a channel, a slot or a clip) and one-handed moves (one grasped edge moves in the
/// plate's plane while the other stays put). Insertion paths are made of such moves, and
/// uniform sampling of the 9-D space almost never finds them in a narrow channel: the planner
/// grows the query's components with them (see FlexiblePrm).

#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/planning/configuration.hpp"

namespace fprm {

/// Where a move aims: the grasp and pose of the slid plate. Its shape is the equilibrium
/// the solver finds for `grasp`, warm-started from the configuration's shape.
struct SlideTarget {
  Grasp grasp;
  Pose pose;
};

/// How a slide's leading edge continues beyond the plate's own track: on the circle of the
/// midline's curvature at that edge (a part moving along a curved channel), or straight along
/// its tangent (a part pulled out of a bend into the open, or pushed into a straight passage).
enum class SlideLead { on_circle, straight };

/// The grasp and pose that put the plate's midline on its own track moved by `distance` metres
/// of arc length: positive toward the second grasped edge (Pn leads), negative toward the first
/// (P0 leads). The leading edge continues beyond the track as `lead` says, and the trailing edge
/// lands on the track with its tangent. For a plate bent into a circular arc, on_circle is the
/// rigid rotation about the arc's centre by distance / radius with the grasp unchanged; for a
/// straight plate, either lead is the translation along it. Along a general
/// equilibrium the slid shape leaves the track by O(distance^2) (the curvature of an elastica
/// varies along it), so slides are taken in steps of a few resolutions.
/// The grasp's chord is capped at the plate's length L, so that a straight plate (chord exactly L)
/// stays admissible despite rounding. Precondition: |distance| is less than L.
SlideTarget slide_target(const Plate& plate, const Configuration& configuration, double distance,
                         SlideLead lead = SlideLead::on_circle);

/// How far to slide in one step so that the local planner's rigid phase (the unchanged shape
/// carried to the slid pose, before the grasp moves) shifts no plate point by much more than
/// `swing` metres: the plate frame advances by the step and turns by the first edge's curvature
/// times it, which swings a point at distance L by L times the turn, so the step is
/// swing / (1 + |curvature at P0| L).
double slide_step_length(const Plate& plate, const Configuration& configuration, double swing);

/// The grasped edges: P0 (the plate frame's origin) and Pn.
enum class GraspedEdge { first, second };

/// The grasp and pose after `edge` moves by (d1, d3) metres along the plate frame's x1 and x3 axes
/// and turns by `turn` radians in the plate's plane (x1 toward x3), the other edge staying where
/// it is in the world. Moving the second edge changes only the grasp; moving the first changes
/// the pose too.
SlideTarget one_handed_target(const Configuration& configuration, GraspedEdge edge, double d1,
                              double d3, double turn);

}  // namespace fprm
