#include "io/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "geometry/input_error.hpp"

namespace fprm {

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(source, "", "", "not valid JSON (at byte " + std::to_string(error.byte) + ")");
  } catch (const nlohmann::json::out_of_range&) {
    // A number literal beyond the range of a double (e.g. 1e999) is rejected by the parser.
    throw InputError(source, "", "", "holds a number too large for a double");
  }
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_json_text(text.str(), path);
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& object, std::string source,
                                   std::string path)
    : object_(object), source_(std::move(source)), path_(std::move(path)) {
  if (!object_.is_object())
    throw InputError(source_, path_.empty() ? "(top level)" : path_, object_.dump(),
                     "must be a JSON object");
}

std::string JsonObjectReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonObjectReader::fail(const std::string& key, const std::string& reason) const {
  const auto found = object_.find(key);
  throw InputError(source_, key_path(key), found == object_.end() ? "" : found->dump(), reason);
}

bool JsonObjectReader::has(const std::string& key) const { return object_.contains(key); }

const nlohmann::json& JsonObjectReader::member(const std::string& key) const {
  const auto found = object_.find(key);
  if (found == object_.end()) fail(key, "is required but missing");
  return *found;
}

JsonObjectReader JsonObjectReader::object(const std::string& key) const {
  const nlohmann::json& value = member(key);
  if (!value.is_object()) fail(key, "must be a JSON object");
  return JsonObjectReader(value, source_, key_path(key));
}

double JsonObjectReader::number(const std::string& key) const {
  const nlohmann::json& value = member(key);
  if (!value.is_number()) fail(key, "must be a number");
  const double number = value.get<double>();
  if (!std::isfinite(number)) fail(key, "must be finite");
  return number;
}

std::optional<double> JsonObjectReader::optional_number(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

int JsonObjectReader::integer(const std::string& key) const {
  const nlohmann::json& value = member(key);
  if (!value.is_number_integer()) fail(key, "must be a whole number");
  const auto number = value.get<long long>();
  if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max())
    fail(key, "is out of range");
  return static_cast<int>(number);
}

std::optional<int> JsonObjectReader::optional_integer(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return integer(key);
}

std::string JsonObjectReader::string(const std::string& key) const {
  const nlohmann::json& value = member(key);
  if (!value.is_string()) fail(key, "must be a string");
  return value.get<std::string>();
}

std::optional<std::string> JsonObjectReader::optional_string(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return string(key);
}

Eigen::Vector3d JsonObjectReader::vector3(const std::string& key) const {
  const nlohmann::json& value = member(key);
  if (!value.is_array() || value.size() != 3) fail(key, "must be an array of three numbers");
  Eigen::Vector3d vector;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number()) fail(key, "must be an array of three numbers");
    vector[i] = value[i].get<double>();
    if (!std::isfinite(vector[i])) fail(key, "must hold finite numbers");
  }
  return vector;
}

void JsonObjectReader::reject_unknown_keys(const std::set<std::string>& allowed) const {
  for (const auto& [key, value] : object_.items()) {
    if (allowed.count(key)) continue;
    std::string known;
    for (const std::string& name : allowed) known += (known.empty() ? "" : ", ") + name;
    throw InputError(source_, key_path(key), value.dump(),
                     "unknown key (known keys: " + known + ")");
  }
}

}  // namespace fprm
