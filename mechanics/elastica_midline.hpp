#pragma once
/// The exact elastica's midline as geometry takes it (docs/mechanics.md, "The elastica's shape in
/// geometry"): a polyline through nodes of the equilibrium's trace, dense enough that it stays
/// within a given distance of the curve, so that meshes over it keep the bound every clearance
/// verdict already subtracts.

#include <Eigen/Core>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// How closely the trace's nodes follow the exact elastica, as a fraction of L: the accuracy
/// the solver is tested to against the closed forms (arcs, the elliptic-integral buckles;
/// tests/mechanics/elastica_model_test.cpp). Measured errors are below 1e-9 L at 512 steps.
inline constexpr double kElasticaNodeAccuracy = 1e-6;

/// A polyline midline in the plate frame, m.
struct ElasticaMidline {
  Eigen::Matrix2Xd points;  ///< 2 x K vertices at increasing arc length, first (0, 0), last the end
  Eigen::Matrix2Xd normals;  ///< 2 x K unit normals (-sin theta, cos theta) of the curve there
  /// m: every point of the curve is within this of the polyline and every polyline point within
  /// this of the curve.
  double error_bound = 0.0;
};

/// Bound (m) on the distance between the elastica and its chords over the nodes k0 = 0 < k1 < ...
/// < m of `solution` (m = its steps): on a chord of arc length l, |x''| = |theta'| and
/// |theta''| = |n| |sin(theta - angle of n)| / B <= |n| / B, so the curve stays within
/// (max(|theta'_a|, |theta'_b|) + |n| l / (2 B)) l^2 / 8 of it; plus kElasticaNodeAccuracy L.
double elastica_chord_error(const Plate& plate, const ElasticaSolution& solution, int stride);

/// The coarsest polyline over every `stride`-th node of `solution` (and the last node) whose
/// elastica_chord_error is at most `tolerance` (m). When even every node is too coarse, the
/// equilibrium is traced again (ElasticaSolver::integrate from its start curvature and force)
/// with as many more steps as the bound needs. Throws InputError naming "chordal_tolerance" when
/// the tolerance is not above kElasticaNodeAccuracy L or would need more than `max_steps` steps.
ElasticaMidline elastica_midline(const Plate& plate, const ElasticaSolution& solution,
                                 double tolerance, int max_steps = 1 << 16);

}  // namespace fprm
