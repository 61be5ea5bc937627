#include "fprm/geometry/mesh_header_check.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

#include "fprm/geometry/input_error.hpp"

namespace fprm {

namespace {

// The least bytes one element can take. ASCII: a number and a separator each ("0 "), so a
// vertex is at least 6 bytes and a triangle ("3 0 1 2\n") 8. Binary STL: 50 bytes per facet.
constexpr std::uintmax_t kAsciiBytesPerNumber = 2;
constexpr std::uintmax_t kOffVertexBytes = 6, kOffFaceBytes = 8;
constexpr std::uintmax_t kStlHeaderBytes = 84, kStlFacetBytes = 50;

// Headers are short; this much of the file is enough to read any real one.
constexpr std::size_t kHeaderBytes = 1 << 16;

std::string head_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kHeaderBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

[[noreturn]] void too_many(const std::string& path, const std::string& field,
                           const std::string& declared, std::uintmax_t remaining) {
  throw InputError(path, field, declared,
                   "declares more elements than the " + std::to_string(remaining) +
                       " bytes after the header can hold (a truncated or corrupt file)");
}

/// Parses a whole, non-negative decimal count; false for anything else.
bool parse_count(const std::string& token, std::uintmax_t& count) {
  if (token.empty() || token.size() > 19) return false;
  count = 0;
  for (char c : token) {
    if (c < '0' || c > '9') return false;
    count = 10 * count + static_cast<std::uintmax_t>(c - '0');
  }
  return true;
}

/// Whitespace-separated tokens of `text`, '#' comments dropped, with the offset after each.
std::vector<std::pair<std::string, std::size_t>> off_tokens(const std::string& text,
                                                            std::size_t wanted) {
  std::vector<std::pair<std::string, std::size_t>> tokens;
  std::size_t i = 0;
  while (i < text.size() && tokens.size() < wanted) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) &&
             text[i] != '#')
        ++i;
      tokens.emplace_back(text.substr(start, i - start), i);
    }
  }
  return tokens;
}

/// Each face's vertex count (the reader sizes the face by it) must fit in the bytes left: one
/// line per vertex and per face, as every OFF writer does; a line that does not start with a
/// count is left for the reader to refuse.
void check_off_faces(const std::string& path, std::uintmax_t size, std::size_t body,
                     std::uintmax_t vertices, std::uintmax_t faces) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(body));
  std::string line;
  std::uintmax_t lines = 0, face = 0;
  // The rest of the header line (the edge count) comes first.
  std::getline(in, line);
  while (face < faces && std::getline(in, line)) {
    const std::size_t comment = line.find('#');
    if (comment != std::string::npos) line.resize(comment);
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (lines++ < vertices) continue;
    std::uintmax_t count = 0;
    // CGAL would read "-3" as a count of 2^64 - 3 and fail to size the face.
    if (!parse_count(first, count))
      throw InputError(path, "face " + std::to_string(face), first,
                       "must start with its vertex count, a whole number");
    const std::streamoff at = in.tellg();
    const std::uintmax_t left = at < 0 ? 0 : size - static_cast<std::uintmax_t>(at) + line.size();
    if (count > left / kAsciiBytesPerNumber + 1)
      throw InputError(path, "face " + std::to_string(face), first + " vertices",
                       "declares more vertices than the rest of the file can hold");
    ++face;
  }
}

void check_off(const std::string& path, std::uintmax_t size) {
  const auto tokens = off_tokens(head_of(path), 6);
  if (tokens.empty() || tokens[0].first.size() < 3 ||
      tokens[0].first.compare(tokens[0].first.size() - 3, 3, "OFF") != 0)
    return;  // no OFF keyword: the reader says what is wrong
  std::size_t next = 1;
  // Its counts are binary words the reader would trust; no CAD tool needs the variant.
  if (tokens.size() > 1 && tokens[1].first == "BINARY")
    throw InputError(path, "format", "OFF BINARY", "binary OFF is not supported (use ASCII OFF)");
  if (tokens[0].first.find('n') != std::string::npos) ++next;  // nOFF gives the dimension first
  std::uintmax_t vertices = 0, faces = 0;
  if (tokens.size() < next + 2 || !parse_count(tokens[next].first, vertices) ||
      !parse_count(tokens[next + 1].first, faces))
    return;
  const std::uintmax_t remaining = size - std::min<std::uintmax_t>(size, tokens[next + 1].second);
  if (vertices > (remaining + 1) / kOffVertexBytes)
    too_many(path, "vertex count", tokens[next].first, remaining);
  // The last face needs no separator after it.
  if (faces > (remaining - vertices * kOffVertexBytes + 1) / kOffFaceBytes)
    too_many(path, "face count", tokens[next + 1].first, remaining);
  check_off_faces(path, size, tokens[next + 1].second, vertices, faces);
}

void check_stl(const std::string& path, std::uintmax_t size) {
  const std::string head = head_of(path);
  std::size_t first = head.find_first_not_of(" \t\r\n");
  const bool says_solid = first != std::string::npos && head.compare(first, 5, "solid") == 0;
  if (size < kStlHeaderBytes) return;  // too short for binary: ASCII or nothing
  std::uint32_t facets = 0;
  for (int i = 3; i >= 0; --i)
    facets = (facets << 8) | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(i)]);
  const bool binary_size = kStlHeaderBytes + kStlFacetBytes * std::uintmax_t{facets} == size;
  if (says_solid && !binary_size) return;  // ASCII: no declared counts
  if (facets > (size - kStlHeaderBytes) / kStlFacetBytes)
    too_many(path, "facet count", std::to_string(facets), size - kStlHeaderBytes);
}

}  // namespace

void check_mesh_header(const std::string& path, const std::string& extension, std::uintmax_t size) {
  if (extension == ".off") check_off(path, size);
  if (extension == ".stl") check_stl(path, size);
}

}  // namespace fprm
