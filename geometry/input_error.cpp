#include "fprm/geometry/input_error.hpp"

#include "fprm/geometry/input_text.hpp"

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

InputError::InputError(std::string source, std::string field, std::string value, std::string reason)
    : std::runtime_error(compose(source, excerpt(field), excerpt(value), reason)),
      source_(std::move(source)),
      field_(excerpt(field)),
      value_(excerpt(value)),
      reason_(std::move(reason)) {}

InputError InputError::with_source(std::string source) const {
  return InputError(std::move(source), field_, value_, reason_);
}

InputError too_many_elements(std::string source, std::string field, std::string declared,
                             std::uintmax_t remaining) {
  return InputError(std::move(source), std::move(field), std::move(declared),
                    "declares more elements than the " + std::to_string(remaining) +
                        " bytes after the header can hold (a truncated or corrupt file)");
}

}  // namespace fprm
