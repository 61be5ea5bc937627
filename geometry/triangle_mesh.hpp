#pragma once
/// Triangle meshes as plain values (libigl style V/F matrices).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fprm/geometry/rigid_transform.hpp"

namespace fprm {

/// An indexed triangle mesh: `vertices` is V x 3 (metres), `faces` is F x 3 of 0-based vertex
/// indices, counter-clockwise seen from the side the face normal points to.
struct TriangleMesh {
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> vertices;
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> faces;
};

/// `mesh` with every vertex p moved to R(r) p + t (docs/geometry.md); faces unchanged.
TriangleMesh transformed(const TriangleMesh& mesh, const Pose& pose);

/// The axis-aligned box of the vertices (empty box for an empty mesh).
Eigen::AlignedBox3d bounds(const TriangleMesh& mesh);

/// True when every undirected edge is shared by exactly two faces: the mesh bounds a solid.
bool is_closed(const TriangleMesh& mesh);

/// Signed volume enclosed by a closed, consistently oriented mesh (m^3, positive when the faces
/// point outwards), by the divergence theorem.
double enclosed_volume(const TriangleMesh& mesh);

}  // namespace fprm
