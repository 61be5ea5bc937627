#pragma once
/// The swept volume of a moving plate for CAD review: one closed, 2-manifold,
/// outward-oriented mesh around the plate meshes sampled along a path, with a certified margin.

#include <vector>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm {

/// How closely swept_volume wraps its input.
struct SweepOptions {
  /// m, > 0: the result must contain every point within this distance of the input triangles.
  double margin = 0.0;
  /// m, >= 0: CGAL's alpha for the first wrap, the size of the cavities and gaps the wrap may
  /// enter; each wrap that falls short of the margin is redone with min(0.6 alpha, the
  /// default). Smaller alpha follows the offset surface more closely and costs more triangles
  /// and time (about area / alpha^2). 0: 0.9 margin, the largest that certified the margin in one
  /// wrap on bent, rotating plate sweeps (see swept_volume.cpp).
  double alpha = 0.0;
  /// Wraps tried before giving up on reaching `margin`.
  int max_attempts = 4;
};

/// The result and its certificate.
struct SweptVolume {
  TriangleMesh mesh;  ///< closed, 2-manifold, intersection-free, faces pointing outwards
  /// m, >= options.margin: the exact least distance between the surface of `mesh` and the input
  /// triangles. Since every input triangle is inside `mesh` (CGAL's guarantee, re-checked), every
  /// point closer than this to the input is inside `mesh`: the segment to its nearest input point
  /// stays closer than `margin` to the input, so it cannot cross the surface.
  double margin = 0.0;
  double offset = 0.0;  ///< m: the CGAL offset of the wrap kept
  double alpha = 0.0;   ///< m: the CGAL alpha of the wrap kept
  int attempts = 0;     ///< wraps computed
  Eigen::Index input_triangles = 0;
};

/// Alpha-wraps (CGAL 3D Alpha Wrapping, Portaneri et al., SIGGRAPH 2022) all triangles of
/// `pieces` (a soup: pieces may overlap and cross each other) with offset 1.5 margin, then
/// measures the exact distance from the wrap's surface to the input and checks that every input
/// vertex is inside; while the distance is below options.margin the wrap is redone with a
/// smaller alpha. Throws InputError for a margin not finite and > 0, an alpha not finite and
/// >= 0, or no triangles; std::runtime_error when max_attempts wraps do not reach the margin.
/// Time about O(input log input + output log input). Thread-safe (no shared state).
SweptVolume swept_volume(const std::vector<TriangleMesh>& pieces, const SweepOptions& options);

/// One sampled state of a moving plate: midline control points (plate frame) and pose.
struct PlateState {
  ControlPoints shape;
  Pose pose;
};

/// The plate's midsurface at each state, in the world frame: triangulate_plate with
/// `chordal_tolerance` (m) and one segment across the width (exact: the surface is ruled along
/// x2), then placed by the pose. The input swept_volume wraps for a path.
std::vector<TriangleMesh> plate_sheets(const std::vector<PlateState>& states, double width,
                                       double chordal_tolerance);

/// The margin (m) for which swept_volume(plate_sheets(...)) contains every point the plate
/// solid occupies along the continuous motion, grown by `offset`, when no plate point travels
/// more than `step_length` along the motion between consecutive states (the path's motion and
/// its speed bound, docs/path-format.md): offset + thickness / 2 + step_length / 2 +
/// chordal_tolerance. Derivation: a point x of the solid at an instant between states i and i+1
/// is within h/2 of a midsurface point p(t), whose trajectory from p_i to p_{i+1} is at most
/// `step_length` long, so p(t) is within step_length / 2 of p_i or of p_{i+1} (the shorter part
/// of the trajectory), and those lie within chordal_tolerance of sheet i or i+1.
/// Preconditions: all arguments finite and >= 0.
double plate_sweep_margin(double offset, double thickness, double step_length,
                          double chordal_tolerance);

/// Exact least distance (m) between the triangles of `a` and those of `b` (0 when they touch;
/// +infinity when either is empty), by a box tree over `b` and a pruned search per face of `a`.
double mesh_distance(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace fprm
