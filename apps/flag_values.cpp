#include "apps/flag_values.hpp"

#include <algorithm>
#include <limits>

namespace fprm::cli {

Grasp grasp_flag(const std::vector<double>& values) { return checked_grasp("--grasp", values); }

Pose pose_flags(const std::vector<double>& translation, const std::vector<double>& rotation) {
  return checked_pose("--translation", translation, "--rotation", rotation);
}

std::uint64_t seed_flag(const std::string& text) {
  const auto fail = [&] {
    throw InputError("", "--seed", text, "must be a whole number from 0 to 18446744073709551615");
  };
  if (text.empty() || text.size() > 20) fail();
  std::uint64_t seed = 0;
  for (char c : text) {
    if (c < '0' || c > '9') fail();
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (seed > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) fail();
    seed = 10 * seed + digit;
  }
  return seed;
}

std::string flag_name(const std::string& field) {
  std::string flag = "--" + field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

}  // namespace fprm::cli
