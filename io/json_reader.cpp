#include "fprm/io/json_reader.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_file.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/geometry/input_text.hpp"

namespace fprm {

namespace {

using Event = nlohmann::json::parse_event_t;

/// The parse callback that makes parsing strict: it follows where in the document the parser
/// is, refuses a key repeated within one object and nesting deeper than kMaxJsonDepth, then
/// hands the event to the caller's callback.
class StrictParse {
 public:
  StrictParse(std::string source, nlohmann::json::parser_callback_t inner)
      : source_(std::move(source)), inner_(std::move(inner)) {}

  bool operator()(int depth, Event event, nlohmann::json& parsed) {
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (frames_.size() >= static_cast<std::size_t>(limits::kMaxJsonDepth))
          throw InputError(source_, where(), "",
                           "nests arrays and objects more than " +
                               std::to_string(limits::kMaxJsonDepth) + " levels deep");
        frames_.push_back({event == Event::object_start, {}, {}, 0});
        break;
      case Event::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second)
          throw InputError(source_, where(), "",
                           "the key appears twice in one object (each key may appear once)");
        break;
      }
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        next_element();
        break;
      case Event::value:
        next_element();
        break;
    }
    return inner_ ? inner_(depth, event, parsed) : true;
  }

  /// The key path of the value being parsed, e.g. "plate.length" or "waypoints[3].rotation".
  std::string where() const {
    std::string path;
    for (const Frame& frame : frames_) {
      if (!frame.object)
        path += "[" + std::to_string(frame.index) + "]";
      else if (!frame.key.empty())
        path += (path.empty() ? "" : ".") + frame.key;
    }
    return path.empty() ? "(top level)" : path;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;        ///< objects: the member being parsed
    std::size_t index = 0;  ///< arrays: the element being parsed
  };

  void next_element() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }

  std::string source_;
  nlohmann::json::parser_callback_t inner_;
  std::vector<Frame> frames_;
};

/// nlohmann's message without its "[json.exception...] " prefix.
std::string parser_message(const std::exception& error) {
  const std::string message = error.what();
  const std::size_t end = message.find("] ");
  return end == std::string::npos ? message : message.substr(end + 2);
}

/// What a number-overflow message quotes: "number overflow parsing '1e999'" gives 1e999.
std::string quoted_token(const std::string& message) {
  const std::size_t open = message.find('\'');
  const std::size_t close = message.rfind('\'');
  return open == std::string::npos || close <= open ? ""
                                                    : message.substr(open + 1, close - open - 1);
}

void append_excerpt(const nlohmann::json& value, std::string& out) {
  const std::size_t budget = limits::kMaxExcerpt;
  if (out.size() > budget) return;
  if (value.is_string()) {
    out += nlohmann::json(value.get_ref<const std::string&>().substr(0, budget + 1)).dump();
  } else if (value.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < value.size() && out.size() <= budget; ++i) {
      if (i) out += ',';
      append_excerpt(value[i], out);
    }
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    bool first = true;
    for (auto it = value.begin(); it != value.end() && out.size() <= budget; ++it) {
      if (!first) out += ',';
      first = false;
      out += nlohmann::json(it.key().substr(0, budget + 1)).dump() + ':';
      append_excerpt(it.value(), out);
    }
    out += '}';
  } else {
    out += value.dump();
  }
}

}  // namespace

std::string json_excerpt(const nlohmann::json& value) {
  // A long string says how long it was: the one case where the size is the news.
  if (value.is_string() && value.get_ref<const std::string&>().size() > limits::kMaxExcerpt)
    return excerpt(value.get<std::string>());
  std::string out;
  append_excerpt(value, out);
  if (out.size() > limits::kMaxExcerpt) out = out.substr(0, limits::kMaxExcerpt - 3) + "...";
  return out;
}

nlohmann::json parse_json_text(const std::string& text, const std::string& source,
                               const nlohmann::json::parser_callback_t& callback) {
  StrictParse strict(source, callback);
  try {
    return nlohmann::json::parse(text, [&strict](int depth, Event event, nlohmann::json& parsed) {
      return strict(depth, event, parsed);
    });
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(source, strict.where(), "",
                     "not valid JSON: " + excerpt(parser_message(error)));
  } catch (const nlohmann::json::out_of_range& error) {
    // A number literal beyond the range of a double (e.g. 1e999) is rejected by the parser.
    throw InputError(source, strict.where(), quoted_token(parser_message(error)),
                     "is a number beyond the range of a double (about 1.8e308)");
  }
}

nlohmann::json read_json_file(const std::string& path, std::uintmax_t max_bytes) {
  return parse_json_text(read_regular_file(path, max_bytes), path);
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& object, std::string source,
                                   std::string path)
    : object_(object), source_(std::move(source)), path_(std::move(path)) {
  if (!object_.is_object())
    throw InputError(source_, path_.empty() ? "(top level)" : path_, json_excerpt(object_),
                     "must be a JSON object");
}

std::string JsonObjectReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonObjectReader::fail(const std::string& key, const std::string& reason) const {
  const auto found = object_.find(key);
  throw InputError(source_, key_path(key), found == object_.end() ? "" : json_excerpt(*found),
                   reason);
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
  // Whole numbers above 2^63 - 1 parse as unsigned; get<long long> would wrap them.
  if (value.is_number_unsigned() &&
      value.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<int>::max()))
    fail(key, "is out of range");
  const auto number = value.get<long long>();
  if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max())
    fail(key, "is out of range");
  return static_cast<int>(number);
}

std::optional<int> JsonObjectReader::optional_integer(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return integer(key);
}

std::optional<std::uint64_t> JsonObjectReader::optional_unsigned(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  const nlohmann::json& value = member(key);
  // nlohmann keeps integers up to 2^64 - 1 exactly; larger ones and fractions are floats.
  if (!value.is_number_unsigned())
    fail(key, "must be a whole number from 0 to 18446744073709551615");
  return value.get<std::uint64_t>();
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

Eigen::Vector3d JsonObjectReader::position(const std::string& key) const {
  const Eigen::Vector3d vector = vector3(key);
  if (!(vector.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate))
    fail(key, "must hold coordinates within +-1e6 m (docs/input-limits.md)");
  return vector;
}

Eigen::Vector3d JsonObjectReader::rotation(const std::string& key) const {
  const Eigen::Vector3d vector = vector3(key);
  if (!(vector.cwiseAbs().maxCoeff() <= limits::kMaxAngle && vector.norm() <= limits::kMaxAngle))
    fail(key, "must be a rotation vector of at most 1000 rad (docs/input-limits.md)");
  return vector;
}

Eigen::Vector3d JsonObjectReader::grasp(const std::string& key) const {
  const Eigen::Vector3d vector = vector3(key);
  if (!(std::abs(vector[0]) <= limits::kMaxCoordinate &&
        std::abs(vector[1]) <= limits::kMaxCoordinate && std::abs(vector[2]) <= limits::kMaxAngle))
    fail(key, "must be [x1, x3, theta] within +-1e6 m and +-1000 rad (docs/input-limits.md)");
  return vector;
}

void JsonObjectReader::reject_unknown_keys(const std::set<std::string>& allowed) const {
  for (const auto& [key, value] : object_.items()) {
    if (allowed.count(key)) continue;
    std::string known;
    for (const std::string& name : allowed) known += (known.empty() ? "" : ", ") + name;
    throw InputError(source_, key_path(key), json_excerpt(value),
                     "unknown key (known keys: " + known + ")");
  }
}

}  // namespace fprm
