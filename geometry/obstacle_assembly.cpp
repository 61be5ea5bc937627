#include "fprm/geometry/obstacle_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/mesh_reader.hpp"
#include "fprm/geometry/triangle_distance.hpp"
#include "fprm/geometry/triangle_tree.hpp"

namespace fprm {

namespace {

// A face is degenerate when |ab x ac| <= kDegenerate * (longest edge)^2, i.e. the sine of its
// flattest angle is below ~1e-10: its normal then carries fewer than ~6 significant digits and
// the narrow-phase plane tests stop being meaningful.
constexpr double kDegenerate = 1e-10;
// Faces per leaf of the tree used for the self-intersection check (a small leaf keeps the
// number of exact triangle tests low; 4 is the usual choice for triangle BVHs).
constexpr int kLeafSize = 4;

void validate(const std::string& source, const TriangleMesh& mesh) {
  if (mesh.vertices.rows() == 0 || mesh.faces.rows() == 0)
    throw InputError(source, "faces", std::to_string(mesh.faces.rows()),
                     "the mesh is empty (no triangles)");
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.vertices(i, k)))
        throw InputError(source, "vertex " + std::to_string(i), std::to_string(mesh.vertices(i, k)),
                         "coordinate is not a finite number");
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const std::string field = "face " + std::to_string(f);
    for (int k = 0; k < 3; ++k)
      if (mesh.faces(f, k) < 0 || mesh.faces(f, k) >= mesh.vertices.rows())
        throw InputError(source, field, std::to_string(mesh.faces(f, k)),
                         "vertex index out of range (the mesh has " +
                             std::to_string(mesh.vertices.rows()) + " vertices)");
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if ((b - a).cross(c - a).norm() <= kDegenerate * longest)
      throw InputError(source, field, "", "degenerate face (zero area)");
  }
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Counts pairs of faces that share no vertex and intersect, by a self-traversal of a tree.
Eigen::Index count_self_intersections(const TriangleMesh& mesh) {
  const Eigen::Index count = mesh.faces.rows();
  std::vector<Eigen::AlignedBox3d> boxes(count);
  for (Eigen::Index f = 0; f < count; ++f)
    for (int k = 0; k < 3; ++k) boxes[f].extend(mesh.vertices.row(mesh.faces(f, k)).transpose());
  std::vector<int> order;
  const std::vector<TreeNode> nodes = build_median_tree(boxes, kLeafSize, order);
  auto vertex = [&](int f, int k) -> Eigen::Vector3d {
    return mesh.vertices.row(mesh.faces(f, k)).transpose();
  };
  auto crossing = [&](int f, int g) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (mesh.faces(f, i) == mesh.faces(g, j)) return false;
    return boxes[f].intersects(boxes[g]) &&
           triangles_intersect(vertex(f, 0), vertex(f, 1), vertex(f, 2), vertex(g, 0), vertex(g, 1),
                               vertex(g, 2));
  };
  Eigen::Index found = 0;
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const TreeNode& na = nodes[a];
    const TreeNode& nb = nodes[b];
    if (!na.box.intersects(nb.box)) continue;
    if (na.count > 0 && nb.count > 0) {
      for (int i = na.first; i < na.first + na.count; ++i)
        for (int j = (a == b ? i + 1 : nb.first); j < nb.first + nb.count; ++j)
          found += crossing(order[i], order[j]) ? 1 : 0;
    } else if (a == b) {
      stack.push_back({a + 1, a + 1});
      stack.push_back({na.first, na.first});
      stack.push_back({a + 1, na.first});
    } else if (nb.count > 0 || (na.count == 0 && na.box.volume() >= nb.box.volume())) {
      stack.push_back({a + 1, b});
      stack.push_back({na.first, b});
    } else {
      stack.push_back({a, b + 1});
      stack.push_back({a, nb.first});
    }
  }
  return found;
}

// Components, their closedness and the edge defects of one placed, validated part.
void analyse(const TriangleMesh& mesh, ObstaclePartInfo& info, std::vector<int>& face_component,
             std::vector<bool>& closed) {
  const Eigen::Index nv = mesh.vertices.rows(), nf = mesh.faces.rows();
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 1; k < 3; ++k)
      parent[find_root(parent, mesh.faces(f, k))] = find_root(parent, mesh.faces(f, 0));
  std::vector<int> component_of_root(nv, -1);
  int components = 0;
  for (Eigen::Index v = 0; v < nv; ++v)
    if (find_root(parent, v) == v) component_of_root[v] = components++;
  // Vertices used by no face form no component; only faces' roots matter below.
  face_component.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f)
    face_component[f] = component_of_root[find_root(parent, mesh.faces(f, 0))];

  std::vector<std::uint64_t> edges;
  edges.reserve(3 * nf);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(mesh.faces(f, k));
      const auto b = static_cast<std::uint32_t>(mesh.faces(f, (k + 1) % 3));
      edges.push_back((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  std::vector<bool> used(components, false), open(components, false);
  for (Eigen::Index f = 0; f < nf; ++f) used[face_component[f]] = true;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    const int component = component_of_root[find_root(parent, static_cast<int>(edges[i] >> 32))];
    if (j - i == 1) ++info.boundary_edges;
    if (j - i > 2) ++info.non_manifold_edges;
    if (j - i != 2) open[component] = true;
    i = j;
  }
  closed.clear();
  for (int c = 0; c < components; ++c)
    if (used[c]) closed.push_back(!open[c]);
  // Renumber to the used components only (isolated vertices form none).
  std::vector<int> renumber(components, -1);
  int next = 0;
  for (int c = 0; c < components; ++c)
    if (used[c]) renumber[c] = next++;
  for (int& c : face_component) c = renumber[c];
  info.components = next;
  info.closed_components = static_cast<int>(std::count(closed.begin(), closed.end(), true));
}

}  // namespace

ObstacleAssembly ObstacleAssembly::load(const std::vector<ObstaclePart>& parts) {
  std::vector<ObstacleMesh> meshes;
  meshes.reserve(parts.size());
  for (const ObstaclePart& part : parts)
    meshes.push_back({part.path, read_mesh(part.path), part.pose});
  return from_meshes(meshes);
}

ObstacleAssembly ObstacleAssembly::from_meshes(const std::vector<ObstacleMesh>& meshes) {
  ObstacleAssembly assembly;
  Eigen::Index total_vertices = 0, total_faces = 0;
  for (const ObstacleMesh& part : meshes) {
    validate(part.name, part.mesh);
    total_vertices += part.mesh.vertices.rows();
    total_faces += part.mesh.faces.rows();
  }
  assembly.mesh_.vertices.resize(total_vertices, 3);
  assembly.mesh_.faces.resize(total_faces, 3);
  Eigen::Index vertex_offset = 0, face_offset = 0;
  for (const ObstacleMesh& part : meshes) {
    const TriangleMesh placed = transformed(part.mesh, part.pose);
    ObstaclePartInfo info;
    info.source = part.name;
    info.vertices = placed.vertices.rows();
    info.triangles = placed.faces.rows();
    info.bounds = fprm::bounds(placed);
    std::vector<int> face_component;
    std::vector<bool> closed;
    analyse(placed, info, face_component, closed);
    info.self_intersections = count_self_intersections(placed);

    const int component_offset = static_cast<int>(assembly.component_closed_.size());
    assembly.component_closed_.insert(assembly.component_closed_.end(), closed.begin(),
                                      closed.end());
    for (int c : face_component) assembly.face_components_.push_back(component_offset + c);
    assembly.mesh_.vertices.middleRows(vertex_offset, placed.vertices.rows()) = placed.vertices;
    assembly.mesh_.faces.middleRows(face_offset, placed.faces.rows()) =
        placed.faces.array() + static_cast<int>(vertex_offset);
    vertex_offset += placed.vertices.rows();
    face_offset += placed.faces.rows();

    const std::string& s = info.source;
    if (info.boundary_edges > 0)
      assembly.warnings_.push_back(
          s + ": open mesh: " + std::to_string(info.boundary_edges) + " boundary edges; " +
          std::to_string(info.components - info.closed_components) + " of " +
          std::to_string(info.components) + " components are treated as surfaces, not solids");
    if (info.non_manifold_edges > 0)
      assembly.warnings_.push_back(
          s + ": non-manifold mesh: " + std::to_string(info.non_manifold_edges) +
          " edges shared by more than two faces (their components are "
          "treated as surfaces, not solids)");
    if (info.self_intersections > 0)
      assembly.warnings_.push_back(
          s + ": self-intersecting mesh: " + std::to_string(info.self_intersections) +
          " pairs of faces cross each other");
    assembly.parts_.push_back(std::move(info));
  }
  return assembly;
}

}  // namespace fprm
