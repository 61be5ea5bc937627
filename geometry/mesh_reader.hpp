#pragma once
/// Reading obstacle meshes from files: OFF and PLY with fprm's own readers (off_reader.hpp,
/// ply_reader.hpp), OBJ and STL with CGAL's I/O inside mesh_reader.cpp.

#include <cstdint>
#include <string>

#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm {

/// Largest mesh file read (bytes): 1 GiB is some 20 million binary STL facets.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{1} << 30;

/// Reads an OFF, PLY (ASCII or binary), OBJ or STL file (by extension, case-insensitive) as a
/// triangle mesh: polygons are triangulated (fan for convex ones, CGAL's minimal-area hole
/// triangulation otherwise) and vertices with identical coordinates merged (STL repeats them per
/// facet). Throws InputError naming the file when it is not a regular file of at most
/// kMaxMeshFileBytes, cannot be opened or parsed, has an unsupported extension, a header that
/// declares more elements than the file holds, a coordinate that is not
/// finite or beyond +-limits::kMaxCoordinate, a face with fewer than three vertices or a repeated
/// vertex, or a vertex index out of range. Geometric validation is ObstacleAssembly's job.
TriangleMesh read_mesh(const std::string& path);

}  // namespace fprm
