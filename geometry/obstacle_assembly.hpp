#pragma once
/// Obstacle assemblies: several meshes, each with an optional pose, validated and analysed once
/// (closed solids, open surfaces, defects), then handed to CollisionWorld.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm {

/// A mesh file (OFF, PLY, OBJ, STL; see read_mesh) placed by `pose` (world = R(r) p + t).
struct ObstaclePart {
  std::string path;
  Pose pose;
};

/// A mesh given in memory, named for messages, placed by `pose`.
struct ObstacleMesh {
  std::string name;
  TriangleMesh mesh;
  Pose pose;
};

/// What the analysis found in one part (for warnings and `fprm mesh --inspect`).
struct ObstaclePartInfo {
  std::string source;  ///< file path or mesh name
  Eigen::Index vertices = 0;
  Eigen::Index triangles = 0;
  Eigen::AlignedBox3d bounds;           ///< world frame, m
  int components = 0;                   ///< connected components (sharing vertices)
  int closed_components = 0;            ///< components where every edge has exactly two faces
  Eigen::Index boundary_edges = 0;      ///< edges with one face
  Eigen::Index non_manifold_edges = 0;  ///< edges with more than two faces
  Eigen::Index self_intersections = 0;  ///< crossing pairs of faces that share no vertex
  bool closed() const { return components == closed_components; }
};

/// Validated obstacles in the world frame. Closed components are solids (a plate entirely inside
/// one is in collision); open or non-manifold components are surfaces. Immutable after
/// construction; thread-safe for concurrent const use.
class ObstacleAssembly {
 public:
  /// Reads and places every part. Throws InputError naming the file for a file that cannot be
  /// read (see read_mesh) and for the validation failures of from_meshes.
  static ObstacleAssembly load(const std::vector<ObstaclePart>& parts);

  /// Validates, places and analyses in-memory meshes. Throws InputError naming the mesh for an
  /// empty mesh, a non-finite coordinate, a vertex index out of range, or a degenerate face
  /// (|ab x ac| <= 1e-10 |longest edge|^2: so flat that its normal has lost its digits). Open,
  /// non-manifold and self-intersecting meshes are accepted with a warning.
  static ObstacleAssembly from_meshes(const std::vector<ObstacleMesh>& meshes);

  /// All parts merged, world frame.
  const TriangleMesh& mesh() const { return mesh_; }
  /// Per face of mesh(): its component, an index into component_closed().
  const std::vector<int>& face_components() const { return face_components_; }
  /// Per component: whether it bounds a solid.
  const std::vector<bool>& component_closed() const { return component_closed_; }
  const std::vector<ObstaclePartInfo>& parts() const { return parts_; }
  /// One line per problem found, each starting with the part's source.
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::size_t triangle_count() const { return static_cast<std::size_t>(mesh_.faces.rows()); }
  /// World-frame box of all obstacles (empty when there are none).
  Eigen::AlignedBox3d bounds() const { return fprm::bounds(mesh_); }

 private:
  TriangleMesh mesh_;
  std::vector<int> face_components_;
  std::vector<bool> component_closed_;
  std::vector<ObstaclePartInfo> parts_;
  std::vector<std::string> warnings_;
};

}  // namespace fprm
