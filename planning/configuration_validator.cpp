#include "fprm/planning/configuration_validator.hpp"

#include <stdexcept>

namespace fprm {

std::size_t ConfigurationValidator::counted(const ControlPoints& shape, std::span<const Pose> poses,
                                            double cap, bool stop_at_invalid,
                                            std::vector<double>& margin) const {
  margin.assign(poses.size(), kInvalid);
  const std::size_t checked = evaluate(shape, poses, cap, stop_at_invalid, margin);
  checks_.fetch_add(checked, std::memory_order_relaxed);
  return checked;
}

bool ConfigurationValidator::is_valid(const Configuration& configuration) const {
  return valid_prefix(configuration.shape, std::span<const Pose>(&configuration.pose, 1)) == 1;
}

std::size_t ConfigurationValidator::valid_prefix(const ControlPoints& shape,
                                                 std::span<const Pose> poses) const {
  std::vector<double> margin;
  const std::size_t checked = counted(shape, poses, 0.0, true, margin);
  std::size_t prefix = 0;
  while (prefix < checked && margin[prefix] >= 0.0) ++prefix;
  return prefix;
}

std::vector<bool> ConfigurationValidator::valid_poses(const ControlPoints& shape,
                                                      std::span<const Pose> poses) const {
  std::vector<double> margin;
  counted(shape, poses, 0.0, false, margin);
  std::vector<bool> valid(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) valid[i] = margin[i] >= 0.0;
  return valid;
}

std::vector<double> ConfigurationValidator::margins(const ControlPoints& shape,
                                                    std::span<const Pose> poses, double cap,
                                                    bool stop_at_invalid) const {
  if (!(cap > 0.0)) throw std::invalid_argument("ConfigurationValidator::margins: cap must be > 0");
  std::vector<double> margin;
  counted(shape, poses, cap, stop_at_invalid, margin);
  return margin;
}

double ConfigurationValidator::margin(const Configuration& configuration, double cap) const {
  return margins(configuration.shape, std::span<const Pose>(&configuration.pose, 1), cap)[0];
}

}  // namespace fprm
