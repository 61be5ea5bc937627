#include "fprm/geometry/ply_reader.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_text.hpp"

namespace fprm {

namespace {

// Headers are short; a file without end_header in this many bytes is not a PLY file.
constexpr std::size_t kMaxHeaderBytes = 1 << 16;
// The least bytes an ASCII value takes: a digit and a separator.
constexpr std::uintmax_t kAsciiValueBytes = 2;

enum class Format { ascii, binary_little_endian, binary_big_endian };

struct ScalarType {
  const char* name;
  int bytes;
  bool integer;
  bool is_signed;
};

// The PLY scalar types under both their classic and their sized names.
constexpr ScalarType kTypes[] = {
    {"char", 1, true, true},    {"int8", 1, true, true},     {"uchar", 1, true, false},
    {"uint8", 1, true, false},  {"short", 2, true, true},    {"int16", 2, true, true},
    {"ushort", 2, true, false}, {"uint16", 2, true, false},  {"int", 4, true, true},
    {"int32", 4, true, true},   {"uint", 4, true, false},    {"uint32", 4, true, false},
    {"float", 4, false, true},  {"float32", 4, false, true}, {"double", 8, false, true},
    {"float64", 8, false, true}};

std::optional<ScalarType> scalar_type(const std::string& name) {
  for (const ScalarType& type : kTypes)
    if (name == type.name) return type;
  return std::nullopt;
}

struct Property {
  std::string name;
  ScalarType type;                       ///< the value's, or a list item's
  std::optional<ScalarType> count_type;  ///< set for lists
};

struct Element {
  std::string name;
  std::uintmax_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
};

std::uintmax_t least_bytes(const Element& element, Format format) {
  std::uintmax_t least = 0;
  for (const Property& property : element.properties)
    least += format == Format::ascii
                 ? kAsciiValueBytes
                 : std::uintmax_t(property.count_type ? property.count_type->bytes
                                                      : property.type.bytes);
  return std::max<std::uintmax_t>(least, 1);
}

/// Parses a whole, non-negative decimal element count; false for anything else.
bool parse_count(const std::string& token, std::uintmax_t& count) {
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), count);
  return !token.empty() && token[0] != '-' && error == std::errc() &&
         end == token.data() + token.size();
}

Property parse_property(const std::string& path, const std::string& line,
                        std::istringstream& words) {
  const auto type_of = [&](const std::string& word) {
    const std::optional<ScalarType> type = scalar_type(word);
    if (!type)
      throw InputError(path, "header", excerpt(line),
                       "unknown property type '" + excerpt(word) +
                           "' (use char, uchar, short, ushort, int, uint, float or double)");
    return *type;
  };
  Property property;
  std::string word;
  words >> word;
  if (word == "list") {
    std::string count_type, item_type;
    words >> count_type >> item_type;
    property.count_type = type_of(count_type);
    property.type = type_of(item_type);
    if (!property.count_type->integer)
      throw InputError(path, "header", excerpt(line), "a list count must be of an integer type");
  } else {
    property.type = type_of(word);
  }
  if (!(words >> property.name))
    throw InputError(path, "header", excerpt(line), "a property needs a name");
  return property;
}

/// Reads the header up to and including its end_header line; `in` is then at the body, and
/// every element count has been checked against the `size` bytes of the file.
Header read_header(const std::string& path, std::ifstream& in, std::uintmax_t size) {
  Header header;
  std::string line;
  std::size_t read = 0;
  bool first = true, ended = false;
  while (!ended && read < kMaxHeaderBytes && std::getline(in, line)) {
    read += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (first) {
      if (keyword != "ply")
        throw InputError(path, "header", excerpt(line),
                         "is not a PLY file (its first line must be 'ply')");
      first = false;
    } else if (keyword == "format") {
      std::string format;
      words >> format;
      if (format == "ascii")
        header.format = Format::ascii;
      else if (format == "binary_little_endian")
        header.format = Format::binary_little_endian;
      else if (format == "binary_big_endian")
        header.format = Format::binary_big_endian;
      else
        throw InputError(path, "format", excerpt(format),
                         "unknown PLY format (use ascii, binary_little_endian or "
                         "binary_big_endian)");
    } else if (keyword == "element") {
      Element element;
      std::string count;
      words >> element.name >> count;
      if (!parse_count(count, element.count))
        throw InputError(path, "element " + excerpt(element.name), excerpt(count),
                         "the element count must be a whole number below 1.8e19");
      for (const Element& other : header.elements)
        if (other.name == element.name && (element.name == "vertex" || element.name == "face"))
          throw InputError(path, "element " + element.name, "", "is declared twice");
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty())
        throw InputError(path, "header", excerpt(line), "a property comes before any element");
      header.elements.back().properties.push_back(parse_property(path, line, words));
    } else if (keyword == "end_header") {
      ended = true;
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      throw InputError(path, "header", excerpt(line),
                       "unknown header line (a PLY header has format, comment, obj_info, element "
                       "and property lines and ends with end_header)");
    }
  }
  if (!ended)
    throw InputError(path, "header", "",
                     "has no end_header line within its first " + std::to_string(kMaxHeaderBytes) +
                         " bytes (a truncated or corrupt PLY file)");
  const std::uintmax_t remaining = size - std::min<std::uintmax_t>(size, read);
  std::uintmax_t needed = 0;  // least bytes of the elements so far
  for (const Element& element : header.elements) {
    const std::uintmax_t least = least_bytes(element, header.format);
    if (element.count > (remaining - std::min(remaining, needed)) / least)
      throw too_many_elements(path, "element " + element.name, std::to_string(element.count),
                              remaining);
    needed += element.count * least;
  }
  return header;
}

/// The body's values one at a time, in the file's format, each as a double (every PLY integer
/// is exact in one).
class BodyReader {
 public:
  BodyReader(const std::string& path, std::ifstream& in, Format format)
      : path_(path), in_(in), format_(format) {}

  /// The next value, of `type`; `where` names it for an error message.
  double value(const ScalarType& type, const std::string& where) {
    return format_ == Format::ascii ? ascii_value(type, where) : binary_value(type, where);
  }

 private:
  [[noreturn]] void ended(const std::string& where) const {
    throw InputError(path_, where, "",
                     "the file ends before this value (a truncated file, or a count larger "
                     "than what follows it)");
  }

  double ascii_value(const ScalarType& type, const std::string& where) {
    if (!(in_ >> token_)) ended(where);
    const char* begin = token_.data() + (token_[0] == '+' ? 1 : 0);
    const char* end = token_.data() + token_.size();
    double value = 0.0;
    bool parsed = false;
    if (type.integer) {
      std::int64_t integer = 0;
      const auto result = std::from_chars(begin, end, integer);
      const int bits = 8 * type.bytes - (type.is_signed ? 1 : 0);
      const std::int64_t high = (std::int64_t{1} << bits) - 1;
      const std::int64_t low = type.is_signed ? -high - 1 : 0;
      parsed = result.ec == std::errc() && result.ptr == end && integer >= low && integer <= high;
      value = static_cast<double>(integer);
    } else {
      const auto result = std::from_chars(begin, end, value);
      parsed = result.ec == std::errc() && result.ptr == end;
    }
    if (!parsed)
      throw InputError(path_, where, excerpt(token_),
                       std::string("is not a number of the property's type, ") + type.name);
    return value;
  }

  double binary_value(const ScalarType& type, const std::string& where) {
    unsigned char raw[8] = {};
    if (!in_.read(reinterpret_cast<char*>(raw), type.bytes)) ended(where);
    const bool big = format_ == Format::binary_big_endian;
    if (big != (std::endian::native == std::endian::big)) {
      // Byte by byte into a copy: GCC 12 vectorizes std::reverse on this buffer and then warns,
      // wrongly, that it writes past it (-Wstringop-overflow with AVX2).
      unsigned char swapped[8] = {};
      for (int i = 0; i < type.bytes; ++i) swapped[i] = raw[type.bytes - 1 - i];
      std::memcpy(raw, swapped, sizeof raw);
    }
    const auto as = [&raw]<typename T>(T) {
      T value;
      std::memcpy(&value, raw, sizeof value);
      return static_cast<double>(value);
    };
    switch (type.bytes) {
      case 1:
        return type.is_signed ? as(std::int8_t{}) : as(std::uint8_t{});
      case 2:
        return type.is_signed ? as(std::int16_t{}) : as(std::uint16_t{});
      case 4:
        if (!type.integer) return as(float{});
        return type.is_signed ? as(std::int32_t{}) : as(std::uint32_t{});
      default:
        return as(double{});
    }
  }

  const std::string& path_;
  std::ifstream& in_;
  Format format_;
  std::string token_;
};

/// The index of property `name` in `element` (scalar, or list when `list`); -1 when absent.
int property_index(const std::string& path, const Element& element, const std::string& name,
                   bool list) {
  for (std::size_t i = 0; i < element.properties.size(); ++i) {
    const Property& property = element.properties[i];
    if (property.name != name) continue;
    if (property.count_type.has_value() != list)
      throw InputError(path, element.name + " property " + name, "",
                       list ? "must be a list of vertex indices" : "must be a number, not a list");
    if (list && !property.type.integer)
      throw InputError(path, element.name + " property " + name, property.type.name,
                       "vertex indices must be of an integer type");
    return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

PolygonSoup read_ply(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot be opened");
  const Header header = read_header(path, in, size);
  BodyReader body(path, in, header.format);
  PolygonSoup soup;
  for (const Element& element : header.elements) {
    const bool vertices = element.name == "vertex", faces = element.name == "face";
    int axis_property[3] = {-1, -1, -1};
    int indices_property = -1;
    if (vertices) {
      for (int axis = 0; axis < 3; ++axis) {
        const std::string name(1, "xyz"[axis]);
        axis_property[axis] = property_index(path, element, name, false);
        if (axis_property[axis] < 0 && element.count > 0)
          throw InputError(path, "element vertex", "", "has no property " + name);
      }
      soup.points.reserve(element.count);  // bounded by the bytes (read_header)
    }
    if (faces) {
      indices_property = property_index(path, element, "vertex_indices", true);
      if (indices_property < 0)
        indices_property = property_index(path, element, "vertex_index", true);
      if (indices_property < 0 && element.count > 0)
        throw InputError(path, "element face", "", "has no list property vertex_indices");
      soup.polygons.reserve(element.count);
    }
    for (std::uintmax_t k = 0; k < element.count; ++k) {
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      std::vector<std::size_t> polygon;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        const auto where = [&] {
          return element.name + " " + std::to_string(k) + " " + property.name;
        };
        if (!property.count_type) {
          const double value = body.value(property.type, where());
          for (int axis = 0; axis < 3; ++axis)
            if (axis_property[axis] == static_cast<int>(p)) point[axis] = value;
          continue;
        }
        const double count = body.value(*property.count_type, where());
        if (count < 0)
          throw InputError(path, where(), number_text(count), "a list count cannot be negative");
        const bool kept = static_cast<int>(p) == indices_property;
        // Items are read one by one: a count beyond the file ends as a truncation, never as an
        // allocation of what the count says.
        for (double i = 0; i < count; ++i) {
          const double item = body.value(property.type, where());
          if (!kept) continue;
          if (item < 0)
            throw InputError(path, where(), number_text(item), "a vertex index cannot be negative");
          polygon.push_back(static_cast<std::size_t>(item));
        }
      }
      if (vertices) soup.points.push_back(point);
      if (faces) soup.polygons.push_back(std::move(polygon));
    }
  }
  return soup;
}

}  // namespace fprm
