#pragma once
/// Checks the counts a mesh file declares before CGAL's readers trust them: the element counts of
/// an OFF or binary STL header, and the vertex count of each OFF face, must fit in the bytes that
/// follow (so a 50-byte file cannot make the reader reserve gigabytes). PLY files need no such
/// check: fprm reads them itself (ply_reader.hpp).

#include <cstdint>
#include <string>

namespace fprm {

/// Throws InputError naming `path` and the field (header count, face or list) when the file (of
/// `size` bytes, format from `extension`: ".off", ".stl"; others are not checked) declares more
/// than its remaining bytes can hold.
void check_mesh_header(const std::string& path, const std::string& extension, std::uintmax_t size);

}  // namespace fprm
