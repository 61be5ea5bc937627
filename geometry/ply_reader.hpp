#pragma once
/// fprm's own reader of PLY meshes (docs/scene-format.md, "Meshes"): ASCII, binary little endian
/// and binary big endian; vertex x, y, z of any PLY scalar type (char, uchar, short, ushort, int,
/// uint, float, double and their sized names); the face list `vertex_indices` (or
/// `vertex_index`) of any integer type; every other element and property is skipped. Nothing is
/// allocated for what the header declares beyond what the bytes after it can hold.

#include <cstdint>
#include <string>

#include "fprm/geometry/polygon_soup.hpp"

namespace fprm {

/// Reads the PLY file `path` of `size` bytes. Throws InputError naming the file, the header line
/// or the element, property and index at fault, and the value: a malformed header, an element
/// count the remaining bytes cannot hold, a missing x, y, z or face list, a value that is not a
/// number of its type, a negative count or index, or a body that ends early. Coordinates are not
/// range-checked here (read_mesh does that for every format).
PolygonSoup read_ply(const std::string& path, std::uintmax_t size);

}  // namespace fprm
