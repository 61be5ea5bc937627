#pragma once
/// Strict, typed access to the members of one JSON object, for fprm's input files. Every error is
/// an InputError naming the file, the full key path (e.g. "plate.thickness") and the value.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

namespace fprm {

/// Parses JSON text; a syntax error becomes an InputError naming `source` and the byte offset.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// Reads a whole file as JSON; a missing or unreadable file or bad JSON is an InputError.
nlohmann::json read_json_file(const std::string& path);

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
  std::string string(const std::string& key) const;
  std::optional<std::string> optional_string(const std::string& key) const;
  /// An array of exactly three finite numbers.
  Eigen::Vector3d vector3(const std::string& key) const;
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
