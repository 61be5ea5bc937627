#include "fprm/geometry/off_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_text.hpp"

namespace fprm {

namespace {

// The least bytes an element takes on its line: a vertex "0 0 0\n", a triangle "3 0 1 2\n" (the
// last line of the file needs no line end).
constexpr std::uintmax_t kVertexBytes = 6, kFaceBytes = 8;
constexpr std::string_view kSpace = " \t\r\n\v\f";

/// The file's lines that hold a word, '#' comments dropped, read one word at a time; words are
/// found as they are asked for, so a long line costs no more than its own bytes.
class Lines {
 public:
  explicit Lines(std::ifstream& in) : in_(in) {}

  /// Moves to the next line that holds a word; false at the end of the file.
  bool next() {
    while (std::getline(in_, line_)) {
      start_ = read_;
      read_ += line_.size() + 1;
      line_.resize(std::min(line_.size(), line_.find('#')));
      at_ = line_.find_first_not_of(kSpace);
      if (at_ != std::string::npos) return true;
    }
    return false;
  }

  /// The current line's next word (valid until next()); none when the line has no more.
  std::optional<std::string_view> word() {
    if (at_ >= line_.size()) return std::nullopt;
    const std::size_t end = std::min(line_.size(), line_.find_first_of(kSpace, at_));
    const std::string_view word(line_.data() + at_, end - at_);
    word_end_ = start_ + end;
    at_ = std::min(line_.size(), line_.find_first_not_of(kSpace, end));
    return word;
  }

  /// The byte offset in the file just after the last word taken.
  std::uintmax_t offset() const { return word_end_; }

  const std::string& line() const { return line_; }

 private:
  std::ifstream& in_;
  std::string line_;
  std::size_t at_ = std::string::npos;
  std::uintmax_t start_ = 0, read_ = 0, word_end_ = 0;
};

/// Parses a whole, non-negative decimal number that is all of `word`; false for anything else.
bool parse_count(std::string_view word, std::uintmax_t& count) {
  const char* end = word.data() + word.size();
  const auto result = std::from_chars(word.data(), end, count);
  return result.ec == std::errc() && result.ptr == end;
}

struct Header {
  bool homogeneous = false;  ///< 4OFF: every vertex is x y z w
  std::uintmax_t vertices = 0, faces = 0;
};

/// Reads the keyword and the counts (across lines: Geomview puts nOFF's dimension and the counts
/// on lines of their own); the optional edge count must share the face count's line, so that a
/// file without it cannot lend it a vertex's first coordinate.
Header read_header(const std::string& path, Lines& lines, std::uintmax_t size) {
  if (!lines.next())
    throw InputError(path, "header", "", "is missing: an OFF file starts with the keyword OFF");
  const std::string keyword(*lines.word());
  Header header;
  bool dimensional = false;
  std::size_t prefix = keyword.compare(0, 2, "ST") == 0 ? 2 : 0;
  const auto take = [&](char letter) {
    const bool present = prefix < keyword.size() && keyword[prefix] == letter;
    if (present) ++prefix;
    return present;
  };
  take('C');
  take('N');
  header.homogeneous = take('4');
  dimensional = take('n');
  if (keyword.compare(prefix, std::string::npos, "OFF") != 0)
    throw InputError(path, "header", keyword,
                     "is not an OFF file (its first word must be OFF, optionally after the "
                     "prefixes ST, C, N, 4 and n in that order)");

  // Copied: the next value may come from a line read over this one.
  const auto value = [&](const char* field) {
    std::optional<std::string_view> word = lines.word();
    if (!word && lines.next()) word = lines.word();
    if (!word) throw InputError(path, field, "", "is missing: the file ends before it");
    return std::string(*word);
  };
  const auto count = [&](const char* field, const std::string& word) {
    std::uintmax_t number = 0;
    if (!parse_count(word, number))
      throw InputError(path, field, word, "must be a whole number, 0 or more");
    return number;
  };
  std::string word = value(dimensional ? "dimension" : "vertex count");
  // Its counts and values are binary words; no CAD tool needs the variant.
  if (word == "BINARY")
    throw InputError(path, "format", keyword + " BINARY",
                     "binary OFF is not supported (use ASCII OFF)");
  if (dimensional) {
    if (count("dimension", word) != 3)
      throw InputError(path, "dimension", word, "only 3-dimensional nOFF meshes can be read");
    word = value("vertex count");
  }
  const std::string vertices = word, faces = value("face count");
  header.vertices = count("vertex count", vertices);
  header.faces = count("face count", faces);
  const std::uintmax_t remaining = size - std::min(size, lines.offset());
  if (const std::optional<std::string_view> edges = lines.word())
    count("edge count", std::string(*edges));
  if (lines.word())
    throw InputError(path, "header", lines.line(),
                     "holds more than the counts: vertices, faces and edges");

  if (header.vertices > (remaining + 1) / kVertexBytes)
    throw too_many_elements(path, "vertex count", vertices, remaining);
  if (header.faces > (remaining + 1 - header.vertices * kVertexBytes) / kFaceBytes)
    throw too_many_elements(path, "face count", faces, remaining);
  return header;
}

[[noreturn]] void ended(const std::string& path, const std::string& field) {
  throw InputError(path, field, "",
                   "the file ends before it (a truncated file, or a count larger than what "
                   "follows it)");
}

double coordinate(const std::string& path, const std::string& field, std::string_view word) {
  // from_chars takes no '+'; "+-1" stays refused.
  const bool plus = word.size() > 1 && word[0] == '+' && word[1] != '-';
  const char* begin = word.data() + (plus ? 1 : 0);
  const char* end = word.data() + word.size();
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc::result_out_of_range && result.ptr == end)
    throw InputError(path, field, std::string(word), "is beyond the range of a double");
  if (result.ec != std::errc() || result.ptr != end)
    throw InputError(path, field, std::string(word), "is not a number");
  return value;
}

Eigen::Vector3d read_vertex(const std::string& path, Lines& lines, const Header& header,
                            std::uintmax_t index) {
  const std::string field = "vertex " + std::to_string(index);
  if (!lines.next()) ended(path, field);
  double values[4] = {0.0, 0.0, 0.0, 1.0};
  const int count = header.homogeneous ? 4 : 3;
  for (int i = 0; i < count; ++i) {
    const std::optional<std::string_view> word = lines.word();
    if (!word)
      throw InputError(path, field, lines.line(),
                       header.homogeneous ? "needs x, y, z and w on its line (4OFF)"
                                          : "needs x, y and z on its line");
    values[i] = coordinate(path, field, *word);
  }
  const double w = values[3];
  if (!std::isfinite(w) || w == 0.0)
    throw InputError(path, field, number_text(w),
                     "the homogeneous coordinate w must be a finite number other than 0");
  return Eigen::Vector3d(values[0], values[1], values[2]) / w;
}

std::vector<std::size_t> read_face(const std::string& path, Lines& lines, const Header& header,
                                   std::uintmax_t index) {
  const std::string field = "face " + std::to_string(index);
  if (!lines.next()) ended(path, field);
  const std::string_view first = *lines.word();
  std::uintmax_t count = 0;
  if (!parse_count(first, count))
    throw InputError(path, field, std::string(first),
                     "must start with its vertex count, a whole number");
  if (count < 3)
    throw InputError(path, field, std::to_string(count) + " vertices",
                     "degenerate face: a face needs at least three vertices");
  // Indices are taken one by one from the line: a count beyond it is an error, never an
  // allocation of what the count says.
  std::vector<std::size_t> polygon;
  for (std::uintmax_t i = 0; i < count; ++i) {
    const std::optional<std::string_view> word = lines.word();
    if (!word)
      throw InputError(path, field, lines.line(),
                       "lists fewer vertex indices than its count, " + std::to_string(count) +
                           " (a face is one line)");
    const std::string text(*word);
    std::intmax_t vertex = 0;
    const auto result = std::from_chars(word->data(), word->data() + word->size(), vertex);
    if (result.ec != std::errc() || result.ptr != word->data() + word->size())
      throw InputError(path, field, text, "is not a vertex index (a whole number)");
    if (vertex < 0) throw InputError(path, field, text, "a vertex index cannot be negative");
    if (static_cast<std::uintmax_t>(vertex) >= header.vertices)
      throw InputError(path, field, text,
                       "vertex index out of range (the file has " +
                           std::to_string(header.vertices) + " vertices)");
    polygon.push_back(static_cast<std::size_t>(vertex));
  }
  return polygon;
}

}  // namespace

PolygonSoup read_off(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot be opened");
  Lines lines(in);
  const Header header = read_header(path, lines, size);
  PolygonSoup soup;
  soup.points.reserve(header.vertices);  // bounded by the bytes (read_header)
  for (std::uintmax_t v = 0; v < header.vertices; ++v)
    soup.points.push_back(read_vertex(path, lines, header, v));
  soup.polygons.reserve(header.faces);
  for (std::uintmax_t f = 0; f < header.faces; ++f)
    soup.polygons.push_back(read_face(path, lines, header, f));
  // More faces than declared would be dropped without a word: a missing obstacle.
  if (lines.next())
    throw InputError(path, "face count", std::to_string(header.faces),
                     "is smaller than what the file holds: '" + excerpt(lines.line()) +
                         "' follows the last declared face");
  return soup;
}

}  // namespace fprm
