// compare_generated GENERATED COMMITTED: exit 0 if the two text files are the same but for the
// last digits of their numbers, 1 if not (with the first difference on stderr), 2 if one cannot
// be read. Numbers match within 1e-9 plus 1e-12 of their size: the files are in SI units, so a
// nanometre, far below any edit, and above the roundoff by which builds for other instruction
// sets (fused multiply-adds) or compilers write the same assemblies.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>

namespace {

bool read(const char* path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream all;
  all << in.rdbuf();
  text = all.str();
  return true;
}

// A number starts here: an optional sign, an optional point, then a digit.
bool starts_number(const std::string& text, std::size_t i) {
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  if (i < text.size() && text[i] == '.') ++i;
  return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: compare_generated GENERATED COMMITTED\n";
    return 2;
  }
  std::string a, b;
  for (const auto& [path, text] : {std::pair{argv[1], &a}, std::pair{argv[2], &b}})
    if (!read(path, *text)) {
      std::cerr << "compare_generated: cannot read " << path << "\n";
      return 2;
    }
  std::cerr.precision(17);
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (starts_number(a, i) && starts_number(b, j)) {
      char *end_a = nullptr, *end_b = nullptr;
      const double x = std::strtod(a.c_str() + i, &end_a);
      const double y = std::strtod(b.c_str() + j, &end_b);
      if (!(std::abs(x - y) <= 1e-9 + 1e-12 * std::max(std::abs(x), std::abs(y)))) {
        std::cerr << argv[1] << ": " << x << " where " << argv[2] << " has " << y << "\n";
        return 1;
      }
      i = static_cast<std::size_t>(end_a - a.c_str());
      j = static_cast<std::size_t>(end_b - b.c_str());
    } else if (a[i] == b[j]) {
      ++i;
      ++j;
    } else {
      std::cerr << argv[1] << " and " << argv[2] << " differ at byte " << i << "\n";
      return 1;
    }
  }
  if (i != a.size() || j != b.size()) {
    std::cerr << argv[1] << " and " << argv[2] << " differ in length\n";
    return 1;
  }
  return 0;
}
