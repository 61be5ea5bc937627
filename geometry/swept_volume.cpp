#include "fprm/geometry/swept_volume.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/geometry/triangle_distance.hpp"
#include "fprm/geometry/triangle_tree.hpp"

namespace fprm {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// Offset and alpha, per unit of the margin to certify. CGAL puts the wrap's vertices on the
// offset surface, but a face between them is a chord that cuts inside it, deepest around the
// plate's edges where the offset surface is a half-cylinder of radius `offset`; a face of size s
// there comes within sqrt(offset^2 - s^2 / 4) of the edge, and faces grow with alpha. Measured
// on a bent plate (0.3 x 0.06 m) rotating and lifting in 21 sheets, margin 4 mm, as least
// distance / margin (triangles): offset 1.25: alpha/offset 0.5 -> 1.08 (39k), 0.6 -> 1.01
// (27k), 0.75 -> 0.84 (fails); offset 1.5: 0.5 -> 1.30 (27k), 0.6 -> 1.20 (19k), 0.75 -> 1.02
// (12k); offset 2: 0.5 -> 1.73 (16k), 0.75 -> 1.45 (7k). Offset 1.5 with alpha 0.9 (= 0.6
// offset) certifies with 20% to spare and a surface 1.2-1.5 margins from the input; each retry
// shrinks alpha, which brings the faces towards the offset surface (1.5 margins) at a cost.
constexpr double kOffsetPerMargin = 1.5;
constexpr double kDefaultAlphaPerMargin = 0.9;
constexpr double kRetryAlphaFactor = 0.6;
// Leaf size of the distance tree: as for CollisionWorld's trees (a few exact triangle tests
// per leaf are cheaper than deeper box tests).
constexpr int kLeafSize = 4;

Eigen::Vector3d vertex(const TriangleMesh& mesh, int index) {
  return mesh.vertices.row(index).transpose();
}

Eigen::AlignedBox3d face_box(const TriangleMesh& mesh, Eigen::Index face) {
  Eigen::AlignedBox3d box;
  for (int k = 0; k < 3; ++k) box.extend(vertex(mesh, mesh.faces(face, k)));
  return box;
}

TriangleMesh merged(const std::vector<TriangleMesh>& pieces) {
  Eigen::Index vertices = 0, faces = 0;
  for (const TriangleMesh& piece : pieces) {
    vertices += piece.vertices.rows();
    faces += piece.faces.rows();
  }
  TriangleMesh soup;
  soup.vertices.resize(vertices, 3);
  soup.faces.resize(faces, 3);
  vertices = faces = 0;
  for (const TriangleMesh& piece : pieces) {
    soup.vertices.middleRows(vertices, piece.vertices.rows()) = piece.vertices;
    soup.faces.middleRows(faces, piece.faces.rows()) =
        piece.faces.array() + static_cast<int>(vertices);
    vertices += piece.vertices.rows();
    faces += piece.faces.rows();
  }
  return soup;
}

SurfaceMesh wrap(const TriangleMesh& soup, double alpha, double offset) {
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(soup.vertices.rows()));
  for (Eigen::Index i = 0; i < soup.vertices.rows(); ++i)
    points.emplace_back(soup.vertices(i, 0), soup.vertices(i, 1), soup.vertices(i, 2));
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(static_cast<std::size_t>(soup.faces.rows()));
  for (Eigen::Index f = 0; f < soup.faces.rows(); ++f)
    faces.push_back({static_cast<std::size_t>(soup.faces(f, 0)),
                     static_cast<std::size_t>(soup.faces(f, 1)),
                     static_cast<std::size_t>(soup.faces(f, 2))});
  SurfaceMesh result;
  CGAL::alpha_wrap_3(points, faces, alpha, offset, result);
  result.collect_garbage();
  if (!CGAL::is_valid_polygon_mesh(result) || !CGAL::is_closed(result) ||
      !CGAL::is_triangle_mesh(result) || result.number_of_faces() == 0)
    throw std::runtime_error("swept_volume: CGAL's alpha wrap is not a closed triangle mesh");
  // CGAL orients the wrap outwards; enforce it rather than rely on it, as every reader does.
  if (!CGAL::Polygon_mesh_processing::is_outward_oriented(result))
    CGAL::Polygon_mesh_processing::reverse_face_orientations(result);
  return result;
}

TriangleMesh to_triangle_mesh(const SurfaceMesh& mesh) {
  TriangleMesh out;
  out.vertices.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  for (SurfaceMesh::Vertex_index v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    out.vertices.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  out.faces.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  Eigen::Index row = 0;
  for (SurfaceMesh::Face_index f : mesh.faces()) {
    int k = 0;
    for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      out.faces(row, k++) = static_cast<int>(v.idx());
    ++row;
  }
  return out;
}

// Every input vertex strictly inside: with a positive surface distance, every input triangle is
// then inside too (it is connected to its vertices and never meets the surface).
bool input_inside(const SurfaceMesh& wrap_mesh, const TriangleMesh& soup) {
  const CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> side(wrap_mesh);
  for (Eigen::Index i = 0; i < soup.vertices.rows(); ++i)
    if (side(Point(soup.vertices(i, 0), soup.vertices(i, 1), soup.vertices(i, 2))) !=
        CGAL::ON_BOUNDED_SIDE)
      return false;
  return true;
}

}  // namespace

std::vector<TriangleMesh> plate_sheets(const std::vector<PlateState>& states, double width,
                                       double chordal_tolerance) {
  PlateMeshOptions options;
  options.chordal_tolerance = chordal_tolerance;
  options.width_segments = 1;
  std::vector<TriangleMesh> sheets;
  sheets.reserve(states.size());
  for (const PlateState& state : states)
    sheets.push_back(
        transformed(triangulate_plate(BezierCurve(state.shape), width, options), state.pose));
  return sheets;
}

double plate_sweep_margin(double offset, double thickness, double step_length,
                          double chordal_tolerance) {
  return offset + thickness / 2 + step_length / 2 + chordal_tolerance;
}

double mesh_distance(const TriangleMesh& a, const TriangleMesh& b) {
  double best = std::numeric_limits<double>::infinity();
  if (a.faces.rows() == 0 || b.faces.rows() == 0) return best;
  std::vector<Eigen::AlignedBox3d> boxes(static_cast<std::size_t>(b.faces.rows()));
  for (Eigen::Index f = 0; f < b.faces.rows(); ++f)
    boxes[static_cast<std::size_t>(f)] = face_box(b, f);
  std::vector<int> order;
  const std::vector<TreeNode> tree = build_median_tree(boxes, kLeafSize, order);
  std::vector<int> stack;
  for (Eigen::Index fa = 0; fa < a.faces.rows() && best > 0.0; ++fa) {
    const Eigen::AlignedBox3d box = face_box(a, fa);
    const Eigen::Vector3d a0 = vertex(a, a.faces(fa, 0)), a1 = vertex(a, a.faces(fa, 1)),
                          a2 = vertex(a, a.faces(fa, 2));
    stack.assign(1, 0);
    while (!stack.empty()) {
      const TreeNode& node = tree[static_cast<std::size_t>(stack.back())];
      const int index = stack.back();
      stack.pop_back();
      if (box_squared_distance(node.box, box) >= best) continue;
      if (node.count == 0) {
        stack.push_back(index + 1);
        stack.push_back(node.first);
        continue;
      }
      for (int k = node.first; k < node.first + node.count; ++k) {
        const Eigen::Index fb = order[static_cast<std::size_t>(k)];
        best = std::min(
            best, triangle_squared_distance(a0, a1, a2, vertex(b, b.faces(fb, 0)),
                                            vertex(b, b.faces(fb, 1)), vertex(b, b.faces(fb, 2))));
      }
    }
  }
  return std::sqrt(best);
}

SweptVolume swept_volume(const std::vector<TriangleMesh>& pieces, const SweepOptions& options) {
  if (!std::isfinite(options.margin) || options.margin <= 0.0)
    throw InputError("", "margin", std::to_string(options.margin), "must be finite and > 0");
  if (!std::isfinite(options.alpha) || options.alpha < 0.0)
    throw InputError("", "alpha", std::to_string(options.alpha), "must be finite and >= 0");
  const TriangleMesh soup = merged(pieces);
  if (soup.faces.rows() == 0) throw InputError("", "pieces", "", "no triangles to wrap");

  SweptVolume result;
  result.input_triangles = soup.faces.rows();
  const double offset = kOffsetPerMargin * options.margin;
  const double default_alpha = kDefaultAlphaPerMargin * options.margin;
  double alpha = options.alpha > 0.0 ? options.alpha : default_alpha;
  for (result.attempts = 1; result.attempts <= options.max_attempts; ++result.attempts) {
    const SurfaceMesh wrap_mesh = wrap(soup, alpha, offset);
    TriangleMesh mesh = to_triangle_mesh(wrap_mesh);
    const double distance = mesh_distance(mesh, soup);
    if (distance >= options.margin) {
      if (!input_inside(wrap_mesh, soup))
        throw std::runtime_error("swept_volume: the alpha wrap leaves input vertices outside");
      result.mesh = std::move(mesh);
      result.margin = distance;
      result.offset = offset;
      result.alpha = alpha;
      return result;
    }
    alpha = std::min(kRetryAlphaFactor * alpha, default_alpha);
  }
  throw std::runtime_error("swept_volume: " + std::to_string(options.max_attempts) +
                           " alpha wraps did not reach the margin " +
                           std::to_string(options.margin) + " m");
}

}  // namespace fprm
