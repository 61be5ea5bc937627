#pragma once
/// The one exception type for bad user input, shared by every module (geometry is the bottom of
/// the dependency chain, so it lives here). Commands map it to exit code 2.

#include <stdexcept>
#include <string>

namespace fprm {

/// At most limits::kMaxExcerpt characters of `text` for an error message, control characters
/// shown as '?', with the full length said when it had to be cut; unchanged when short and clean.
std::string excerpt(const std::string& text);

/// A number as error messages show it: the shortest of 6 significant digits or an exponent
/// (1e-07, 1e+308), never the hundreds of digits std::to_string gives a large double.
std::string number_text(double value);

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

}  // namespace fprm
