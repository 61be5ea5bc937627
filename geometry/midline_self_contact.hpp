#pragma once
/// Self-contact of the plate (docs/path-format.md, "Self-contact"): the plate is a cylinder over
/// its midline, so its solid touches itself exactly when two parts of the midline that are not
/// neighbours come closer than the thickness.

#include "fprm/geometry/bezier_curve.hpp"

namespace fprm {

/// How self_distance decides which points of the midline are neighbours.
struct SelfDistanceOptions {
  /// m: points whose arc-length separation is below this are neighbours and never compared.
  /// Must be positive.
  double neighbourhood = 0.0;
  /// m: the polyline compared stays within this of the curve (plate_length_segments' bound);
  /// the result is lowered by twice it, so it stays a lower bound. Must be positive.
  double tolerance = 0.0;
  /// m: the search stops refining once the distance is known to be at least this much (the
  /// result is then this value or more): a caller that asks "closer than h?" needs no more.
  double cap = 0.0;
};

/// A lower bound (m) of the least distance between two points of the midline whose arc-length
/// separation is at least options.neighbourhood: the least distance between segments of a
/// polyline inscribed within options.tolerance, minus twice the tolerance, and never more than
/// needed beyond options.cap (values of cap or more mean "at least cap"). Returns +infinity when
/// no two points are that far apart along the curve, and neighbourhood / 2 when that is at least
/// cap and the tangent cone test (the hodograph's control vectors spread by less than 120
/// degrees, so every chord is at least half its arc) proves it a lower bound. Segment pairs at
/// least a neighbourhood apart along the curve are always compared, pairs less than half of it
/// apart never. Throws std::invalid_argument
/// for non-positive neighbourhood or tolerance. Thread-safe.
double self_distance(const BezierCurve& midline, const SelfDistanceOptions& options);

/// The same lower bound for a midline given as the polyline `points` (2 x K, K >= 2) that stays
/// within `tolerance` (m, >= 0) of it (e.g. the exact elastica's nodes): the least distance
/// between its segments at least options.neighbourhood / 2 apart along it, minus twice the
/// tolerance, refined up to options.cap; +infinity when no pair is that far apart. Throws
/// std::invalid_argument for a non-positive neighbourhood, a negative tolerance or K < 2.
/// Thread-safe.
double polyline_self_distance(const Eigen::Matrix2Xd& points, double tolerance,
                              const SelfDistanceOptions& options);

/// The tangent cone test alone: true when the directions of the control vectors of the
/// midline's hodograph (P_{i+1} - P_i, zero ones ignored) all lie within an angle below 120
/// degrees, which proves that any two points of the curve are at least half their arc-length
/// separation apart. `other` (optional) joins a second shape's vectors to the cone: every
/// control-point blend of the two shapes then passes too.
bool tangent_cone_narrow(const ControlPoints& shape, const ControlPoints* other = nullptr);

}  // namespace fprm
