#pragma once
/// Indexed triangle meshes for the bundled obstacle assemblies, built face by face.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace fprm::meshgen {

/// A triangle mesh in metres. Triangles list vertex indices counter-clockwise seen from outside,
/// so that normals (b - a) x (c - a) point out of the solid.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Collects faces into one mesh. Vertices with exactly equal coordinates are merged, so faces that
/// share corners computed by the same expression share vertices and the result is watertight.
class MeshBuilder {
 public:
  /// Index of the vertex at `p`, added if new.
  int vertex(const Eigen::Vector3d& p);
  void triangle(int a, int b, int c);
  /// The planar quad a-b-c-d (a cycle in either direction), split along a-c and oriented so that
  /// its normal has a positive component along `outward`.
  void quad_facing(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& d, const Eigen::Vector3d& outward);
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  std::map<std::array<double, 3>, int> index_;
  TriangleMesh mesh_;
};

/// `mesh` moved rigidly by `pose` (orientation is preserved by a proper rotation).
TriangleMesh transformed(TriangleMesh mesh, const Eigen::Isometry3d& pose);

/// Writes `mesh` as ASCII OFF with 9 significant digits (deterministic text for equal input).
/// Throws std::runtime_error if the file cannot be written.
void write_off(const TriangleMesh& mesh, const std::string& path);

}  // namespace fprm::meshgen
