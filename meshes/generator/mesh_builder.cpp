#include "meshes/generator/mesh_builder.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace fprm::meshgen {

int MeshBuilder::vertex(const Eigen::Vector3d& p) {
  const auto [it, added] =
      index_.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(mesh_.vertices.size()));
  if (added) mesh_.vertices.push_back(p);
  return it->second;
}

void MeshBuilder::triangle(int a, int b, int c) { mesh_.triangles.push_back({a, b, c}); }

void MeshBuilder::quad_facing(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                              const Eigen::Vector3d& outward) {
  const int ia = vertex(a), ib = vertex(b), ic = vertex(c), id = vertex(d);
  if ((b - a).cross(c - a).dot(outward) > 0.0) {
    triangle(ia, ib, ic);
    triangle(ia, ic, id);
  } else {
    triangle(ia, ic, ib);
    triangle(ia, id, ic);
  }
}

TriangleMesh transformed(TriangleMesh mesh, const Eigen::Isometry3d& pose) {
  for (Eigen::Vector3d& p : mesh.vertices) p = pose * p;
  return mesh;
}

void write_off(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "OFF\n" << mesh.vertices.size() << ' ' << mesh.triangles.size() << " 0\n";
  char line[128];
  for (const Eigen::Vector3d& p : mesh.vertices) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    out << line;
  }
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace fprm::meshgen
