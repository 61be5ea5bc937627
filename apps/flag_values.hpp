#pragma once
// Checks shared by the subcommands for numeric flags CLI11 has already parsed.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mechanics/grasp.hpp"

namespace fprm::cli {

/// --grasp X1 X3 THETA; throws InputError unless all three are finite.
Grasp grasp_flag(const std::vector<double>& values);

/// A three-number flag such as --translation; throws InputError naming `flag` unless finite.
Eigen::Vector3d vector3_flag(const std::string& flag, const std::vector<double>& values);

}  // namespace fprm::cli
