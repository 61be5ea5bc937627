#include "fprm/io/mesh_file.hpp"

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/io/atomic_file.hpp"

namespace fprm {

namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

void write_mesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string extension = lowercase_extension(path);
  if (extension != ".off" && extension != ".ply")
    throw InputError(path, "", "",
                     "unsupported mesh format '" + extension + "' (use .off or .ply)");
  std::vector<Point> points;
  points.reserve(mesh.vertices.rows());
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    points.emplace_back(mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2));
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(mesh.faces.rows());
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
    triangles.push_back({static_cast<std::size_t>(mesh.faces(f, 0)),
                         static_cast<std::size_t>(mesh.faces(f, 1)),
                         static_cast<std::size_t>(mesh.faces(f, 2))});
  const bool binary = extension == ".ply";
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        bool written = false;
        if (binary) {
          CGAL::IO::set_mode(out, CGAL::IO::BINARY);
          written = CGAL::IO::write_PLY(out, points, triangles);
        } else {
          written =
              CGAL::IO::write_OFF(out, points, triangles, CGAL::parameters::stream_precision(17));
        }
        if (!written) throw InputError(path, "", "", "writing the mesh failed");
      },
      binary);
}

}  // namespace fprm
