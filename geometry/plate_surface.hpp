#pragma once
/// The triangulated plate surface (paper section 2.2): the Bézier cylinder swept by the midline
/// (x1, x3) = B(u) along x2 in [-W/2, W/2], in the plate frame; or the cylinder over a polyline
/// midline (the exact elastica's, docs/mechanics.md).

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm {

/// How finely and in which form triangulate_plate meshes the plate.
struct PlateMeshOptions {
  /// Largest distance (m) allowed between the mesh and the true surface. 0.1 mm: a sixtieth of
  /// the planner's default resolution L/100 for a 0.6 m plate, and far below any useful safety
  /// clearance, so the mesh error never decides a verdict the planner relies on.
  double chordal_tolerance = 1e-4;
  /// Segments across the width. The surface is ruled along x2, so 1 is already exact; 2 adds a
  /// row of vertices along the midline, which gives ray_clearance more rays (each vertex casts
  /// two) at little cost.
  int width_segments = 2;
  /// Upper limit on segments along u; a tolerance that would need more is rejected.
  int max_length_segments = 10000;
  /// Mesh a closed solid of thickness `thickness` (m) centred on the midline surface instead of
  /// an open sheet.
  bool solid = false;
  double thickness = 0.0;
};

/// Number of uniform segments in u so that every chord stays within `chordal_tolerance` of the
/// midline. Derivation: on a circle of radius R a chord of arc length ds has sagitta
/// R (1 - cos(ds / 2R)) ~= kappa ds^2 / 8; for a parametric curve the interpolation bound gives,
/// rigorously, |B(u) - chord(u)| <= du^2 / 8 * max |B''| over the segment, and by the convex hull
/// property of the second hodograph max |B''| <= n (n - 1) max_i |P_{i+2} - 2 P_{i+1} + P_i|.
/// Hence du = sqrt(8 tol / M2) with M2 that bound (1 segment for a straight midline).
/// Throws InputError when tol <= 0 or more than `max_segments` segments would be needed.
int plate_length_segments(const BezierCurve& midline, double chordal_tolerance,
                          int max_segments = 10000);

/// Triangulates the plate: a grid of plate_length_segments x width_segments quads, two
/// triangles each, vertex (i, j) at (B_x1(u_i), -W/2 + j W / width_segments, B_x3(u_i)) with
/// u_i uniform; faces ordered along u then across the width (neighbouring faces are spatially
/// close, which PlateCollisionModel's tree relies on for tightness, not for correctness). Sheet
/// normals point to the side of (-dB_x3/du, 0, dB_x1/du) (+x3 for a flat plate).
/// With options.solid, the two sheets offset by +-h/2 along the midline normal, closed by walls
/// at the edges, outward oriented; their chords deviate by at most (1 + kappa h / 2) tol, and
/// kappa h / 2 is the surface strain, below 1% for any elastically admissible shape.
/// Cheap: O(number of vertices), no allocation beyond the result. Throws InputError for
/// width <= 0, width_segments < 1, or a solid with thickness <= 0.
TriangleMesh triangulate_plate(const BezierCurve& midline, double width,
                               const PlateMeshOptions& options = {});

/// Triangulates the cylinder over the polyline midline `points` (2 x K, K >= 2, plate frame) as
/// triangulate_plate does its grid, row i at points.col(i): each segment's quads are planar, so
/// the mesh is exact for the polyline, and how far the polyline is from the true midline is the
/// caller's to bound (options.chordal_tolerance and max_length_segments are not used). A solid's
/// sheets are offset by +-h/2 along the unit `normals` (2 x K), sheet normals point to their
/// side. Throws InputError as triangulate_plate does, and for K < 2 or a normal count other
/// than K.
TriangleMesh triangulate_polyline_plate(const Eigen::Matrix2Xd& points,
                                        const Eigen::Matrix2Xd& normals, double width,
                                        const PlateMeshOptions& options = {});

}  // namespace fprm
