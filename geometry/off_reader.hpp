#pragma once
/// fprm's own reader of ASCII OFF meshes (docs/scene-format.md, "Meshes"): the keyword OFF with
/// the optional prefixes ST, C, N, 4 and n (in that order; n with dimension 3 only, 4 divides
/// x, y, z by w), the counts V F [E] after it, one vertex and then one face per line, '#'
/// comments, blank lines and CRLF anywhere. Numbers after a vertex's coordinates or after a
/// face's indices (normals, colours, texture coordinates) are skipped. Nothing is allocated for
/// what the header declares beyond what the bytes after it can hold.

#include <cstdint>
#include <string>

#include "fprm/geometry/polygon_soup.hpp"

namespace fprm {

/// Reads the OFF file `path` of `size` bytes. Throws InputError naming the file, the field
/// ("header", "dimension", "vertex count", "face count", "vertex N", "face N") and the value: an
/// unknown keyword, binary OFF, a count that is not a whole number or that the remaining bytes
/// cannot hold, a value that is not a number (parsed strictly: "0-5" is not one), fewer than
/// three vertices in a face, a negative or out-of-range index, a homogeneous w that is zero or
/// not finite, a file that ends before its declared vertices and faces, or anything but comments
/// after them. Coordinates are not range-checked here (read_mesh does that for every format).
PolygonSoup read_off(const std::string& path, std::uintmax_t size);

}  // namespace fprm
