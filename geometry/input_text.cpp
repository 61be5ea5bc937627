#include "fprm/geometry/input_text.hpp"

#include <sstream>

#include "fprm/geometry/input_limits.hpp"

namespace fprm {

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

}  // namespace fprm
