#include "fprm/geometry/mesh_header_check.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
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

std::uintmax_t ply_type_bytes(const std::string& type) {
  static const std::map<std::string, std::uintmax_t> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto found = sizes.find(type);
  return found == sizes.end() ? 0 : found->second;
}

struct PlyProperty {
  std::string name;
  bool list = false;
  std::string count_type;    ///< lists: the type of the count
  std::uintmax_t bytes = 0;  ///< binary: scalar size, or item size for lists
};

struct PlyElement {
  std::string name;
  std::uintmax_t count = 0;
  std::vector<PlyProperty> properties;
};

/// Reads a list count of `type` from a binary body; false at the end of the file. Signed
/// counts below 0 come back as a value no file can hold.
bool read_binary_count(std::istream& in, const std::string& type, bool big_endian,
                       std::uintmax_t& count) {
  const std::uintmax_t bytes = ply_type_bytes(type);
  unsigned char raw[8] = {};
  if (bytes == 0 || bytes > 4 || !in.read(reinterpret_cast<char*>(raw), std::streamsize(bytes)))
    return false;
  std::uint32_t value = 0;
  for (std::uintmax_t i = 0; i < bytes; ++i)
    value |= std::uint32_t{raw[big_endian ? bytes - 1 - i : i]} << (8 * i);
  const bool is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" ||
                         type == "int" || type == "int32";
  const bool negative = is_signed && (value >> (8 * bytes - 1)) != 0;
  count = negative ? std::numeric_limits<std::uintmax_t>::max() : value;
  return true;
}

/// Walks the body element by element: every list's count (the reader sizes the list by it)
/// must fit in the bytes that remain. Stops quietly where the body ends early or is not
/// numbers: the reader then refuses the file.
void check_ply_lists(const std::string& path, std::uintmax_t size, std::size_t body, bool ascii,
                     bool big_endian, const std::vector<PlyElement>& elements) {
  bool any_list = false;
  for (const PlyElement& element : elements)
    for (const PlyProperty& property : element.properties) any_list |= property.list;
  if (!any_list) return;
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(body));
  for (const PlyElement& element : elements) {
    for (std::uintmax_t k = 0; k < element.count; ++k) {
      for (const PlyProperty& property : element.properties) {
        std::uintmax_t count = 1;
        if (property.list) {
          if (ascii) {
            std::string token;
            if (!(in >> token) || !parse_count(token, count)) return;
          } else if (!read_binary_count(in, property.count_type, big_endian, count)) {
            return;
          }
          const std::streamoff at = in.tellg();
          const std::uintmax_t left = at < 0 ? 0 : size - static_cast<std::uintmax_t>(at);
          const std::uintmax_t item =
              ascii ? kAsciiBytesPerNumber : std::max<std::uintmax_t>(property.bytes, 1);
          if (count > left / item + 1)
            throw InputError(path, element.name + " " + std::to_string(k) + " " + property.name,
                             count == std::numeric_limits<std::uintmax_t>::max()
                                 ? std::string("a negative count")
                                 : std::to_string(count),
                             "declares more items than the rest of the file can hold");
        }
        if (ascii) {
          std::string token;
          for (std::uintmax_t i = 0; i < count; ++i)
            if (!(in >> token)) return;
        } else {
          in.seekg(static_cast<std::streamoff>(count * property.bytes), std::ios::cur);
          if (!in) return;
        }
      }
    }
  }
}

void check_ply(const std::string& path, std::uintmax_t size) {
  const std::string head = head_of(path);
  const std::size_t end = head.find("end_header");
  if (head.rfind("ply", 0) != 0) return;  // not a PLY: the reader says why
  // CGAL's reader crashes on a header it cannot close, so one is refused here.
  if (end == std::string::npos)
    throw InputError(path, "header", "",
                     "has no end_header line within its first " + std::to_string(kHeaderBytes) +
                         " bytes (a truncated or corrupt PLY file)");
  std::size_t body = head.find('\n', end);
  body = body == std::string::npos ? head.size() : body + 1;
  std::istringstream lines(head.substr(0, end));
  bool ascii = true, big_endian = false;
  std::vector<PlyElement> elements;
  std::uintmax_t needed = 0;  // least bytes of the elements declared so far
  const std::uintmax_t remaining = size - std::min<std::uintmax_t>(size, body);
  const auto close_element = [&] {
    if (elements.empty()) return;
    const PlyElement& element = elements.back();
    std::uintmax_t least = 0;
    for (const PlyProperty& property : element.properties)
      least += ascii ? kAsciiBytesPerNumber
                     : (property.list ? ply_type_bytes(property.count_type) : property.bytes);
    least = std::max<std::uintmax_t>(least, 1);
    if (element.count > (remaining - std::min(remaining, needed)) / least)
      too_many(path, "element " + element.name, std::to_string(element.count), remaining);
    needed += element.count * least;
  };
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
      big_endian = format == "binary_big_endian";
    } else if (word == "element") {
      close_element();
      PlyElement element;
      std::string count;
      words >> element.name >> count;
      if (!parse_count(count, element.count))
        throw InputError(path, "element " + element.name, count,
                         "the element count must be a whole number below 1e19");
      elements.push_back(element);
    } else if (word == "property" && elements.empty()) {
      // CGAL's reader would attach it to an element that does not exist.
      throw InputError(path, "header", line, "a property comes before any element");
    } else if (word == "property") {
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string item_type;
        words >> property.count_type >> item_type >> property.name;
        property.list = true;
        property.bytes = ply_type_bytes(item_type);
      } else {
        words >> property.name;
        property.bytes = ply_type_bytes(type);
        const bool coordinate =
            property.name == "x" || property.name == "y" || property.name == "z";
        const bool floating =
            type == "float" || type == "float32" || type == "double" || type == "float64";
        if (elements.back().name == "vertex" && coordinate && !floating && property.bytes != 0)
          throw InputError(path, "vertex property " + property.name, type,
                           "vertex coordinates must be float or double (convert the file, e.g. "
                           "with meshlab or assimp)");
      }
      elements.back().properties.push_back(property);
    }
  }
  close_element();
  check_ply_lists(path, size, body, ascii, big_endian, elements);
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
  if (extension == ".ply") check_ply(path, size);
  if (extension == ".stl") check_stl(path, size);
}

}  // namespace fprm
