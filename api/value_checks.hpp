#pragma once
/// Range checks for the values a caller hands the facade directly (command-line flags, Python
/// arguments), the same ranges the readers apply to files (docs/input-limits.md). Each throws
/// InputError naming `name`, the caller's word for the value ("--grasp" or "grasp").

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm {

/// Three finite numbers as a vector.
Eigen::Vector3d checked_vector3(const std::string& name, const std::vector<double>& values);

/// X1 X3 THETA: finite, X1 and X3 within +-limits::kMaxCoordinate m, |THETA| <=
/// limits::kMaxAngle rad.
Grasp checked_grasp(const std::string& name, const std::vector<double>& values);

/// A translation (each coordinate within +-kMaxCoordinate m) and a rotation vector (norm at most
/// kMaxAngle rad) as a pose.
Pose checked_pose(const std::string& translation_name, const std::vector<double>& translation,
                  const std::string& rotation_name, const std::vector<double>& rotation);

/// A wall-time budget: positive and at most 1e7 s (about 116 days, as planner.max_time).
double checked_max_time(const std::string& name, double seconds);

/// Throws unless minimum <= value <= maximum.
void require_count(const std::string& name, long long value, long long minimum, long long maximum);

/// Throws with `reason` unless minimum <= value <= maximum (a NaN is refused).
void require_range(const std::string& name, double value, double minimum, double maximum,
                   const std::string& reason);

}  // namespace fprm
