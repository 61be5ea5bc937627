#pragma once
/// How values appear in error messages: short, on one line, whatever the input held. InputError
/// keeps its field and value as excerpt()s.

#include <string>

namespace fprm {

/// At most limits::kMaxExcerpt characters of `text` for an error message, control characters
/// shown as '?', with the full length said when it had to be cut; unchanged when short and clean.
std::string excerpt(const std::string& text);

/// A number as error messages show it: the shortest of 6 significant digits or an exponent
/// (1e-07, 1e+308), never the hundreds of digits std::to_string gives a large double.
std::string number_text(double value);

}  // namespace fprm
