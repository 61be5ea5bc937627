#pragma once
/// Closed, outward-oriented solids from which the bundled assemblies are built. Each function
/// returns one watertight mesh; openings always pierce the wall facing -x (pose the result with
/// `transformed` for other directions).

#include <Eigen/Core>
#include <vector>

#include "meshes/generator/mesh_builder.hpp"

namespace fprm::meshgen {

/// An axis-aligned rectangle in the y–z plane (metres): y in [lo.x(), hi.x()], z in [lo.y(),
/// hi.y()].
struct RectYZ {
  Eigen::Vector2d lo;
  Eigen::Vector2d hi;
};

/// The box [lo, hi]: 12 triangles.
TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// The box [lo, hi] with a rectangular through-hole along x (a wall with an opening).
/// Precondition: `hole` lies strictly inside the box's y–z extent.
TriangleMesh slab_with_hole(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                            const RectYZ& hole);

/// A closed box shell: outer box [lo, hi], every wall `wall` thick, the -x wall pierced by
/// `opening`. Precondition: `opening` lies strictly inside the inner cavity's y–z extent.
TriangleMesh hollow_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double wall,
                        const RectYZ& opening);

/// A tube of `radius` around the polyline `corners`, each interior corner rounded by a circular
/// bend of centreline radius `bend_radius` (elbows), both ends closed by flat caps. Cross
/// sections are regular `ring_segments`-gons; bends are sampled every pi/16 rad at most.
/// Throws std::invalid_argument if bends overlap or `bend_radius` <= `radius`.
TriangleMesh tube(const std::vector<Eigen::Vector3d>& corners, double radius, double bend_radius,
                  int ring_segments);

/// tube() with as many ring segments as keep the inscribed polygon within kTubeChordTolerance
/// of the true circle (at least 12), so thin and thick pipes get the same geometric accuracy.
inline constexpr double kTubeChordTolerance = 3e-4;  // m
TriangleMesh round_tube(const std::vector<Eigen::Vector3d>& corners, double radius,
                        double bend_radius);

}  // namespace fprm::meshgen
