#include "geometry/input_error.hpp"

#include <sstream>

#include "geometry/input_limits.hpp"

namespace fprm {

namespace {
std::string compose(const std::string& source, const std::string& field, const std::string& value,
                    const std::string& reason) {
  std::string message;
  if (!source.empty()) message += source + ": ";
  if (!field.empty()) message += "'" + field + "'";
  if (!value.empty()) message += " = " + value;
  if (!field.empty() || !value.empty()) message += ": ";
  return message + reason;
}
}  // namespace

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string excerpt(const std::string& text) {
  std::string shown;
  const bool cut = text.size() > limits::kMaxExcerpt;
  // Room for the "... (N characters)" that says how much was left out.
  const std::size_t keep = cut ? limits::kMaxExcerpt - 32 : text.size();
  for (std::size_t i = 0; i < keep; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    shown += c < 0x20 || c == 0x7f ? '?' : text[i];  // the message stays on one line
  }
  if (cut) shown += "... (" + std::to_string(text.size()) + " characters)";
  return shown;
}

InputError::InputError(std::string source, std::string field, std::string value, std::string reason)
    : std::runtime_error(compose(source, excerpt(field), excerpt(value), reason)),
      source_(std::move(source)),
      field_(excerpt(field)),
      value_(excerpt(value)),
      reason_(std::move(reason)) {}

InputError InputError::with_source(std::string source) const {
  return InputError(std::move(source), field_, value_, reason_);
}

}  // namespace fprm
