#pragma once
/// Writing triangle meshes for CAD review: OFF (ASCII) and PLY (binary little-endian), chosen by
/// the file's extension. Written atomically (io/atomic_file.hpp).

#include <string>

#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm {

/// Writes `mesh` to `path` (.off or .ply, case-insensitive), coordinates in metres with 17
/// significant digits in OFF. Throws InputError naming `path` for another extension or a write
/// failure; an existing file is replaced only by a complete one.
void write_mesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace fprm
