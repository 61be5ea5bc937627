#include "planning/configuration_validator.hpp"

namespace fprm {

bool ConfigurationValidator::is_valid(const Configuration& configuration) const {
  return valid_prefix(configuration.shape, std::span<const Pose>(&configuration.pose, 1)) == 1;
}

std::size_t ConfigurationValidator::valid_prefix(const ControlPoints& shape,
                                                 std::span<const Pose> poses) const {
  std::vector<bool> valid(poses.size(), false);
  const std::size_t checked = check(shape, poses, true, valid);
  checks_.fetch_add(checked, std::memory_order_relaxed);
  std::size_t prefix = 0;
  while (prefix < checked && valid[prefix]) ++prefix;
  return prefix;
}

std::vector<bool> ConfigurationValidator::valid_poses(const ControlPoints& shape,
                                                      std::span<const Pose> poses) const {
  std::vector<bool> valid(poses.size(), false);
  checks_.fetch_add(check(shape, poses, false, valid), std::memory_order_relaxed);
  return valid;
}

}  // namespace fprm
