#include "fprm/geometry/mesh_header_check.hpp"

#include <fstream>

#include "fprm/geometry/input_error.hpp"

namespace fprm {

namespace {

// A binary STL file: an 80-byte header, a 32-bit facet count, then 50 bytes per facet.
constexpr std::uintmax_t kStlHeaderBytes = 84, kStlFacetBytes = 50;

// Whitespace before an ASCII STL's "solid" is short; this much of the file is enough to see it.
constexpr std::size_t kHeadBytes = 1 << 16;

void check_stl(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kHeadBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  const bool says_solid = first != std::string::npos && head.compare(first, 5, "solid") == 0;
  if (size < kStlHeaderBytes) return;  // too short for binary: ASCII or nothing
  std::uint32_t facets = 0;
  for (int i = 3; i >= 0; --i)
    facets = (facets << 8) | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(i)]);
  const bool binary_size = kStlHeaderBytes + kStlFacetBytes * std::uintmax_t{facets} == size;
  if (says_solid && !binary_size) return;  // ASCII: no declared counts
  if (facets > (size - kStlHeaderBytes) / kStlFacetBytes)
    throw too_many_elements(path, "facet count", std::to_string(facets), size - kStlHeaderBytes);
}

}  // namespace

void check_mesh_header(const std::string& path, const std::string& extension, std::uintmax_t size) {
  if (extension == ".stl") check_stl(path, size);
}

}  // namespace fprm
