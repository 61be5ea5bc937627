#pragma once
/// Strict, typed access to the members of one JSON object, for fprm's input files. Every error is
/// an InputError naming the file, the full key path (e.g. "plate.thickness") and the value.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

namespace fprm {

/// Largest JSON input file read whole into memory (bytes): roadmaps, which grow with the planner's
/// node budget. A parsed document takes up to some 20 times its text (an array of small numbers:
/// a 54 MB one peaked at 1.2 GB), so the files that need not be large have smaller bounds.
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{1} << 30;
/// Largest scene or plate file: the bundled scenes take about 2 kB, and 1 MiB holds some 5,000
/// obstacle parts; a hostile one then costs at most some 25 MB parsed.
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{1} << 20;
/// Largest path file: the bundled box scene's path is 0.9 MB for 636 waypoints, so 64 MiB holds
/// some 45,000 waypoints.
inline constexpr std::uintmax_t kMaxPathFileBytes = std::uintmax_t{64} << 20;

/// Parses JSON text strictly. InputError naming `source` for: a syntax error (with line, column
/// and a short excerpt), a number beyond the range of a double, a key repeated in one object
/// (naming its key path), or nesting deeper than limits::kMaxJsonDepth. `callback`, if given,
/// sees every parse event after these checks (nlohmann::json::parser_callback_t semantics).
nlohmann::json parse_json_text(const std::string& text, const std::string& source,
                               const nlohmann::json::parser_callback_t& callback = nullptr);

/// Reads a whole file as JSON as parse_json_text does; the file must be a regular file of at
/// most `max_bytes` (InputError otherwise).
nlohmann::json read_json_file(const std::string& path, std::uintmax_t max_bytes);

/// A JSON value as error messages quote it: compact, at most limits::kMaxExcerpt characters,
/// without ever writing out more than that of a large array, object or string.
std::string json_excerpt(const nlohmann::json& value);

class JsonObjectReader {
 public:
  /// `path` is the key path of `object` inside its file ("" for the top level, "plate", ...).
  JsonObjectReader(const nlohmann::json& object, std::string source, std::string path);

  bool has(const std::string& key) const;
  /// A finite number. Throws if missing (unless optional), not a number, or not finite.
  double number(const std::string& key) const;
  std::optional<double> optional_number(const std::string& key) const;
  int integer(const std::string& key) const;
  std::optional<int> optional_integer(const std::string& key) const;
  /// A whole number in [0, 2^64 - 1] (seeds).
  std::optional<std::uint64_t> optional_unsigned(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::optional<std::string> optional_string(const std::string& key) const;
  /// An array of exactly three finite numbers.
  Eigen::Vector3d vector3(const std::string& key) const;
  /// vector3 with every coordinate within +-limits::kMaxCoordinate (m): points, translations.
  Eigen::Vector3d position(const std::string& key) const;
  /// vector3 of norm at most limits::kMaxAngle (rad): rotation vectors.
  Eigen::Vector3d rotation(const std::string& key) const;
  /// A grasp [x1, x3, theta]: x1 and x3 within +-kMaxCoordinate m, |theta| <= kMaxAngle rad.
  Eigen::Vector3d grasp(const std::string& key) const;
  /// The member itself (must exist), for nested objects and arrays.
  const nlohmann::json& member(const std::string& key) const;
  /// Reader for a nested object member.
  JsonObjectReader object(const std::string& key) const;

  /// Throws for the first member whose key is not in `allowed` (a misspelt key is an error).
  void reject_unknown_keys(const std::set<std::string>& allowed) const;

  /// "plate.thickness" for key "thickness" under path "plate".
  std::string key_path(const std::string& key) const;
  const std::string& source() const { return source_; }

  /// Error about `key` of this object with the offending JSON value.
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  const nlohmann::json& object_;
  std::string source_;
  std::string path_;
};

}  // namespace fprm
