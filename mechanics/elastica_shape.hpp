#pragma once
/// The exact elastica's shape as the planner, the path file and the certificates carry it
/// (docs/mechanics.md, "The elastica's shape in geometry"): the polyline through its trace at
/// equal arc length, with one vertex count per plate, so that two shapes blend vertex by vertex.

#include <Eigen/Core>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"

namespace fprm {

/// Segments of every elastica shape of `plate` whose polyline must stay within `tolerance` (m)
/// of the curve: the smallest power of two, and at least 16, with chords l = L / segments short
/// enough that an admissible shape (|theta'| <= the curvature limit everywhere,
/// check_elastica_limits) keeps kappa_max l^2 / 8 + kElasticaNodeAccuracy L <= tolerance. Throws
/// InputError naming "chordal_tolerance" when the tolerance is not above kElasticaNodeAccuracy L,
/// or needs more than 2^16 segments.
int elastica_shape_segments(const Plate& plate, double tolerance);

/// The solver options whose traces hold every shape vertex of `segments` (a power of two) as a
/// node, with RK4 steps short enough for kElasticaNodeAccuracy on every admissible shape: the
/// steps h keep kappa_max h <= 0.1 (a power of two, and at least `segments`). Measured on the
/// belt's buckles, tilts and U-turns against 8192 steps, the nodes' error is 5.5e-4 (kappa h)^4 L
/// (7.8e-9 L at kappa h = 0.063), so 0.1 gives 5.5e-8 L, 18 times inside the accuracy.
ElasticaOptions elastica_shape_options(const Plate& plate, int segments);

/// The shape of `solution`: every (steps / segments)-th node of its trace, 2 x (segments + 1).
/// Throws std::invalid_argument unless `segments` divides the trace's steps.
Eigen::Matrix2Xd elastica_shape(const ElasticaSolution& solution, int segments);

/// Most segments an elastica shape may have (elastica_shape_segments).
inline constexpr int kMaxElasticaShapeSegments = 1 << 16;

/// The equilibrium of `grasp` continued from a start, as the planner, the path writer and the
/// validator take it: shot from `start` (a midline polyline, or a start wrench), except where the
/// grasp's edges are L apart or more. There the only inextensible shape is the straight one (or
/// none), so no start can choose among equilibria, and shooting from a straight start is
/// singular (its axial force is undetermined, the conjugate-point test with it degenerate, and
/// the taut plate called unstable); ElasticaSolver::solve(grasp) instead reaches the limit of
/// the buckle towards +x3 at the Euler load, from which continuations leave full extension.
ElasticaSolution continued_elastica(const ElasticaSolver& solver, const Grasp& grasp,
                                    const Eigen::Matrix2Xd& start);
ElasticaSolution continued_elastica(const ElasticaSolver& solver, const Grasp& grasp,
                                    const StartWrench& start);

/// Signed angle (rad, in [-pi, pi]) from the direction of `from` to that of `to`: a polyline's
/// turn at the vertex between two segments.
double turning_angle(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

/// Unit normals (-sin, cos of the tangent angle) at the vertices of the polyline `points` (2 x K,
/// K >= 2): at an end the end segment's, inside the bisector of the two segments'. For the sheets
/// of a solid mesh over a shape that is not a traced equilibrium (a blend of two).
Eigen::Matrix2Xd polyline_vertex_normals(const Eigen::Matrix2Xd& points);

/// J: the bending energy (B / 2) sum phi_j^2 / l of the polyline `points` (2 x K, K >= 2, at
/// equal arc length l = L / (K - 1)) over the turning angles phi_j at its inner vertices: for an
/// arc's chords B kappa^2 (L - l) / 2, within l / L of the arc's B kappa^2 L / 2.
double polyline_bending_energy(const Plate& plate, const Eigen::Matrix2Xd& points);

}  // namespace fprm
