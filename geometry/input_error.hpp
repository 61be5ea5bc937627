#pragma once
/// The one exception type for bad user input, shared by every module (geometry is the bottom of
/// the dependency chain, so it lives here). Commands map it to exit code 2.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace fprm {

/// Bad input: names where it came from (a file, or empty for values given in code or on the
/// command line), the field or flag at fault, the offending value as text, and why.
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string field, std::string value, std::string reason);

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& reason() const { return reason_; }

  /// The same error, now attributed to `source` (used by readers that learn the file name late).
  InputError with_source(std::string source) const;

 private:
  std::string source_, field_, value_, reason_;
};

/// The error for a header whose `field` (an element or count) declares `declared` elements
/// where the `remaining` bytes after the header cannot hold that many (a truncated or corrupt
/// file): readers check this before they reserve anything.
InputError too_many_elements(std::string source, std::string field, std::string declared,
                             std::uintmax_t remaining);

}  // namespace fprm
