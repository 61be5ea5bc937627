#pragma once
/// Checks the one count that CGAL's readers would trust before fprm sees the body: the facet
/// count of a binary STL header must fit in the bytes that follow (so an 84-byte file cannot make
/// the reader reserve gigabytes). OFF and PLY need no such check: fprm reads them itself
/// (off_reader.hpp, ply_reader.hpp); ASCII STL and OBJ declare no counts.

#include <cstdint>
#include <string>

namespace fprm {

/// Throws InputError naming `path` and the facet count when the file (of `size` bytes, format
/// from `extension`; only ".stl" is checked) declares more facets than its remaining bytes can
/// hold.
void check_mesh_header(const std::string& path, const std::string& extension, std::uintmax_t size);

}  // namespace fprm
