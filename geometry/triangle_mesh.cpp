#include "fprm/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fprm {

TriangleMesh transformed(const TriangleMesh& mesh, const Pose& pose) {
  const Eigen::Matrix3d rotation = rotation_matrix(pose.rotation);
  TriangleMesh out;
  out.vertices = (mesh.vertices * rotation.transpose()).rowwise() + pose.translation.transpose();
  out.faces = mesh.faces;
  return out;
}

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    box.extend(mesh.vertices.row(i).transpose().eval());
  return box;
}

bool is_closed(const TriangleMesh& mesh) {
  // Sort the undirected edges and count runs: every run must have length exactly two.
  std::vector<std::uint64_t> edges;
  edges.reserve(static_cast<std::size_t>(mesh.faces.rows()) * 3);
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(mesh.faces(f, k));
      const auto b = static_cast<std::uint32_t>(mesh.faces(f, (k + 1) % 3));
      edges.push_back((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b));
    }
  }
  if (edges.empty()) return false;
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  return true;
}

double enclosed_volume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

}  // namespace fprm
