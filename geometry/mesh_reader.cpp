#include "fprm/geometry/mesh_reader.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <new>
#include <stdexcept>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_file.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/geometry/input_text.hpp"
#include "fprm/geometry/mesh_header_check.hpp"
#include "fprm/geometry/off_reader.hpp"
#include "fprm/geometry/ply_reader.hpp"

namespace fprm {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Polygon = std::vector<std::size_t>;

void triangulate_polygon(const std::vector<Eigen::Vector3d>& points, const Polygon& polygon,
                         std::vector<std::array<int, 3>>& triangles) {
  const std::size_t n = polygon.size();
  // Newell's normal; the fan from vertex 0 is valid when every fan triangle agrees with it.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    normal += points[polygon[i]].cross(points[polygon[(i + 1) % n]]);
  bool convex = true;
  for (std::size_t i = 1; i + 1 < n && convex; ++i) {
    const Eigen::Vector3d& a = points[polygon[0]];
    convex = (points[polygon[i]] - a).cross(points[polygon[i + 1]] - a).dot(normal) > 0.0;
  }
  if (convex) {
    for (std::size_t i = 1; i + 1 < n; ++i)
      triangles.push_back({static_cast<int>(polygon[0]), static_cast<int>(polygon[i]),
                           static_cast<int>(polygon[i + 1])});
    return;
  }
  std::vector<Point> polyline;
  for (std::size_t index : polygon)
    polyline.emplace_back(points[index].x(), points[index].y(), points[index].z());
  std::vector<CGAL::Triple<int, int, int>> local;
  CGAL::Polygon_mesh_processing::triangulate_hole_polyline(polyline, std::back_inserter(local));
  for (const auto& t : local)
    triangles.push_back({static_cast<int>(polygon[t.first]), static_cast<int>(polygon[t.second]),
                         static_cast<int>(polygon[t.third])});
}

/// OFF and PLY through fprm's own readers; OBJ and STL through CGAL's, after a binary STL's
/// facet count is checked against the file's size.
PolygonSoup read_soup(const std::string& path, const std::string& extension, std::uintmax_t size) {
  if (extension == ".off") return read_off(path, size);
  if (extension == ".ply") return read_ply(path, size);
  check_mesh_header(path, extension, size);
  std::vector<Point> cgal_points;
  PolygonSoup soup;
  try {
    if (!CGAL::IO::read_polygon_soup(path, cgal_points, soup.polygons,
                                     CGAL::parameters::verbose(false)))
      throw InputError(path, "", "", "cannot parse the mesh file");
  } catch (const std::length_error&) {
    // A count the checks above could not see (CGAL sizes vectors by what the file says).
    throw InputError(path, "", "", "cannot parse the mesh file: it declares an impossible size");
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "", "cannot parse the mesh file: it declares an impossible size");
  }
  soup.points.reserve(cgal_points.size());
  for (const Point& p : cgal_points) soup.points.emplace_back(p.x(), p.y(), p.z());
  return soup;
}

}  // namespace

TriangleMesh read_mesh(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".off" && extension != ".ply" && extension != ".obj" && extension != ".stl")
    throw InputError(path, "format", extension.empty() ? "(none)" : extension,
                     "unsupported mesh format (use OFF, PLY, OBJ or STL)");
  const std::uintmax_t size = require_regular_file(path, kMaxMeshFileBytes);

  const PolygonSoup soup = read_soup(path, extension, size);

  // Merge vertices with identical coordinates, keeping the first index of each.
  std::vector<Eigen::Vector3d> points;
  std::vector<std::size_t> remap(soup.points.size());
  std::map<std::array<double, 3>, std::size_t> seen;
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(soup.points[i][k]) <= limits::kMaxCoordinate))
        throw InputError(path, "vertex " + std::to_string(i), number_text(soup.points[i][k]),
                         "coordinate is not a finite number within +-1e6 m");
    const std::array<double, 3> key = {soup.points[i].x(), soup.points[i].y(), soup.points[i].z()};
    const auto [it, inserted] = seen.emplace(key, points.size());
    if (inserted) points.emplace_back(key[0], key[1], key[2]);
    remap[i] = it->second;
  }

  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    Polygon polygon = soup.polygons[f];
    const std::string field = "face " + std::to_string(f);
    if (polygon.size() < 3)
      throw InputError(path, field, std::to_string(polygon.size()) + " vertices",
                       "degenerate face: a face needs at least three vertices");
    for (std::size_t& index : polygon) {
      if (index >= remap.size())
        throw InputError(path, field, std::to_string(index),
                         "vertex index out of range (the file has " + std::to_string(remap.size()) +
                             " vertices)");
      index = remap[index];
    }
    Polygon sorted = polygon;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw InputError(path, field, "", "degenerate face: a vertex is repeated");
    if (polygon.size() == 3)
      triangles.push_back({static_cast<int>(polygon[0]), static_cast<int>(polygon[1]),
                           static_cast<int>(polygon[2])});
    else
      triangulate_polygon(points, polygon, triangles);
  }

  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) mesh.vertices.row(i) = points[i].transpose();
  mesh.faces.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    mesh.faces.row(f) << triangles[f][0], triangles[f][1], triangles[f][2];
  return mesh;
}

}  // namespace fprm
