#pragma once
/// Checks the counts a mesh file declares before the mesh reader trusts them: the element counts
/// of an OFF, PLY or binary STL header, and the vertex count of each OFF face and PLY list, must
/// fit in the bytes that follow (so a 50-byte file cannot make the reader reserve gigabytes);
/// PLY vertices must have float or double x, y, z.

#include <cstdint>
#include <string>

namespace fprm {

/// Throws InputError naming `path` and the field (header count, face or list) when the file (of
/// `size` bytes, format from `extension`: ".off", ".ply", ".stl"; others are not checked)
/// declares more than its remaining bytes can hold, or PLY coordinates of another type.
void check_mesh_header(const std::string& path, const std::string& extension, std::uintmax_t size);

}  // namespace fprm
