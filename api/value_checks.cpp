#include "fprm/api/value_checks.hpp"

#include <cmath>
#include <sstream>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/geometry/input_text.hpp"

namespace fprm {

namespace {

/// Planner budgets beyond this are a typo (planner.max_time's bound, docs/input-limits.md).
constexpr double kMaxTime = 1e7;

std::string joined(const std::vector<double>& values) {
  std::ostringstream out;
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? " " : "") << values[i];
  return out.str();
}

}  // namespace

Eigen::Vector3d checked_vector3(const std::string& name, const std::vector<double>& values) {
  if (values.size() != 3) throw InputError("", name, joined(values), "needs exactly three numbers");
  for (double value : values)
    if (!std::isfinite(value)) throw InputError("", name, joined(values), "must be finite numbers");
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

Grasp checked_grasp(const std::string& name, const std::vector<double>& values) {
  const Eigen::Vector3d grasp = checked_vector3(name, values);
  if (!(std::abs(grasp[0]) <= limits::kMaxCoordinate &&
        std::abs(grasp[1]) <= limits::kMaxCoordinate && std::abs(grasp[2]) <= limits::kMaxAngle))
    throw InputError("", name, joined(values),
                     "must be X1 X3 within +-1e6 m and THETA within +-1000 rad");
  return Grasp{grasp[0], grasp[1], grasp[2]};
}

Pose checked_pose(const std::string& translation_name, const std::vector<double>& translation,
                  const std::string& rotation_name, const std::vector<double>& rotation) {
  const Pose pose{checked_vector3(translation_name, translation),
                  checked_vector3(rotation_name, rotation)};
  if (!(pose.translation.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate))
    throw InputError("", translation_name, joined(translation),
                     "must be within +-1e6 m in every coordinate");
  if (!(pose.rotation.norm() <= limits::kMaxAngle))
    throw InputError("", rotation_name, joined(rotation),
                     "must be a rotation vector of at most 1000 rad");
  return pose;
}

double checked_max_time(const std::string& name, double seconds) {
  if (!(seconds > 0 && seconds <= kMaxTime))
    throw InputError("", name, number_text(seconds),
                     "must be a positive number of seconds, at most 1e7");
  return seconds;
}

void require_count(const std::string& name, long long value, long long minimum, long long maximum) {
  if (value < minimum || value > maximum)
    throw InputError("", name, std::to_string(value),
                     "must be from " + std::to_string(minimum) + " to " + std::to_string(maximum));
}

void require_range(const std::string& name, double value, double minimum, double maximum,
                   const std::string& reason) {
  if (!(value >= minimum && value <= maximum))
    throw InputError("", name, number_text(value), reason);
}

}  // namespace fprm
