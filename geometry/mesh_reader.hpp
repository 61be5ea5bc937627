#pragma once
/// Reading obstacle meshes from files (CGAL I/O inside mesh_reader.cpp).

#include <string>

#include "geometry/triangle_mesh.hpp"

namespace fprm {

/// Reads an OFF, PLY (ASCII or binary), OBJ or STL file (by extension, case-insensitive) as a
/// triangle mesh: polygons are triangulated (fan for convex ones, CGAL's minimal-area hole
/// triangulation otherwise) and vertices with identical coordinates merged (STL repeats them per
/// facet). Throws InputError naming the file when it cannot be opened or parsed, has an
/// unsupported extension, a face with fewer than three vertices or a repeated vertex, or a
/// vertex index out of range. Geometric validation is ObstacleAssembly's job.
TriangleMesh read_mesh(const std::string& path);

}  // namespace fprm
