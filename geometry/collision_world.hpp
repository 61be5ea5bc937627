#pragma once
/// Collision and clearance queries between the plate and an obstacle assembly.

#include <cstdint>
#include <memory>
#include <vector>

#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/geometry/oriented_box.hpp"
#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/geometry/triangle_mesh.hpp"
#include "fprm/geometry/triangle_tree.hpp"

namespace fprm {

/// One plate shape (its mesh in the plate frame) prepared for queries under many poses: the
/// box tree (in the plate frame, axis-aligned and oriented boxes) and its vertex normals are
/// computed once here, and each query
/// only moves the boxes and vertices its traversal reaches. Build one per equilibrium
/// shape and reuse it for every pose of that shape (the N poses per shape of the paper's
/// sampling, the rigid phase of a local path). Cheap to build (O(triangles), no sorting); faces
/// should be ordered so that neighbours are close in space, as triangulate_plate does (only the
/// speed depends on it). Immutable; thread-safe for concurrent const use.
class PlateCollisionModel {
 public:
  explicit PlateCollisionModel(TriangleMesh plate_local);

  const TriangleMesh& mesh() const { return mesh_; }

 private:
  friend class CollisionWorld;
  TriangleMesh mesh_;
  std::vector<TreeNode> tree_;                                         // boxes in the plate frame
  std::vector<OrientedBox> oriented_;                                  // per node, plate frame
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> normals_;  // unit, per vertex
};

/// How many queries a CollisionWorld has answered since construction or reset_counters().
struct CollisionCounters {
  std::uint64_t in_collision = 0;
  std::uint64_t clearance = 0;
  std::uint64_t closer_than = 0;
  std::uint64_t ray_clearance = 0;
};

/// Answers whether a plate in a pose touches the obstacles and how far it stays from them.
/// The exact queries use fprm's own box trees (a static tree over the obstacles and the plate's
/// tree moved with the pose, traversed together; the distance queries bound pairs by oriented
/// boxes too) with exact triangle tests at the leaves; see
/// bench/geometry for the comparison with the CGAL AABB tree and FCL that chose them.
/// ray_clearance uses an Embree scene. "Exact" means exact geometry in double precision:
/// rounding can flip a verdict only for contacts within a few ulps of the coordinates.
/// A plate mesh is assumed connected (triangulate_plate's are): when no face crosses an
/// obstacle, one vertex decides whether the whole plate is inside a closed obstacle.
/// All queries are const and thread-safe (their scratch is per thread) and count their calls
/// atomically.
class CollisionWorld {
 public:
  /// Copies what it needs from `assembly` (it may be destroyed afterwards) and builds the
  /// trees: O(N log N) for N obstacle triangles.
  explicit CollisionWorld(const ObstacleAssembly& assembly);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  /// True when the plate under `pose` touches or crosses an obstacle face, or lies entirely
  /// inside a closed obstacle. Exits at the first contact found.
  bool in_collision(const PlateCollisionModel& plate, const Pose& pose) const;
  /// The same for a shape used once (prepares a PlateCollisionModel on the fly).
  bool in_collision(const TriangleMesh& plate_local, const Pose& pose) const;

  /// Exact minimum distance (m) between the plate's triangles and the obstacles' triangles;
  /// 0 when in collision (including inside a closed obstacle); +infinity without obstacles.
  double clearance(const PlateCollisionModel& plate, const Pose& pose) const;
  double clearance(const TriangleMesh& plate_local, const Pose& pose) const;

  /// min(clearance(plate, pose), cap): the exact distance where it is below `cap`, else `cap`
  /// (the search prunes everything farther, so a small cap is much cheaper than clearance()).
  /// For the margins of the motion certificate, which need distances only up to a step's length.
  double clearance_up_to(const PlateCollisionModel& plate, const Pose& pose, double cap) const;

  /// True when the plate is in collision or clearance(plate, pose) < distance, decided with
  /// early exit (faster than computing the clearance): a configuration respects a scene's
  /// safety clearance d (docs/geometry.md; 0 forbids contact only) iff !closer_than(plate, pose,
  /// d). For distance <= 0 this is in_collision.
  bool closer_than(const PlateCollisionModel& plate, const Pose& pose, double distance) const;

  /// A fast estimate that is an UPPER bound of clearance(), never a safety distance: each plate
  /// vertex casts two Embree rays along +-its normal, and the result is the least exact distance
  /// from a ray's origin to the obstacle triangle it hits (+infinity when no ray hits). Gaps
  /// that no vertex normal points at are missed, so it can be much larger than clearance().
  double ray_clearance(const PlateCollisionModel& plate, const Pose& pose) const;
  double ray_clearance(const TriangleMesh& plate_local, const Pose& pose) const;

  std::size_t triangle_count() const;
  CollisionCounters counters() const;
  void reset_counters();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fprm
