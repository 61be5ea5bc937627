#pragma once
// The assemblies, plate shapes and pose sets shared by the geometry benchmarks.

#include <string>
#include <vector>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/geometry/plate_surface.hpp"

namespace fprm::bench {

/// One benchmark scene: an assembly, its collision world, a plate (length, width) in one
/// reference shape plus a family of other shapes, and poses sorted by verdict.
struct BenchCase {
  std::string name;
  std::vector<ObstacleMesh> meshes;  // as loaded, for the other backends and the load bench
  std::vector<ObstaclePart> files;   // empty for generated assemblies
  ObstacleAssembly assembly;
  CollisionWorld world;
  double width;
  BezierCurve shape;                // 8 control points
  std::vector<BezierCurve> shapes;  // other 8-control-point shapes ("new shape" queries)
  std::vector<Pose> free_poses, colliding_poses;  // near the obstacles, classified exactly
};

/// Case 0: meshes/pipes (the paper's Figure 3 assembly). Case 1: a generated assembly of
/// twelve tubes, ~50k triangles, the size the measurements used.
const BenchCase& bench_case(int index);

/// The plate mesh of `shape` at resolution 0 (PlateMeshOptions defaults: ~100 triangles) or 1
/// (8 width segments, 0.05 mm chordal tolerance: ~550 triangles, the size of the issue's
/// 512-triangle measurements).
TriangleMesh plate_mesh(const BezierCurve& shape, double width, int resolution);

/// An 8-control-point arc of `length` turning by `turning` rad (control points on the arc).
BezierCurve arc_shape(double length, double turning);

}  // namespace fprm::bench
