#pragma once
// Checks shared by the subcommands for numeric flags CLI11 has already parsed.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/equilibrium.hpp"

namespace fprm::cli {

/// --grasp X1 X3 THETA; throws InputError unless all three are finite, X1 and X3 within
/// +-limits::kMaxCoordinate m and |THETA| <= limits::kMaxAngle rad (docs/input-limits.md).
Grasp grasp_flag(const std::vector<double>& values);

/// A three-number flag such as --translation; throws InputError naming `flag` unless finite.
Eigen::Vector3d vector3_flag(const std::string& flag, const std::vector<double>& values);

/// --translation X Y Z (each within +-kMaxCoordinate m) and --rotation RX RY RZ (norm at most
/// kMaxAngle rad) as a pose.
Pose pose_flags(const std::vector<double>& translation, const std::vector<double>& rotation);

/// --seed: decimal digits only, 0 to 2^64 - 1 (a sign or anything larger is refused rather
/// than wrapped or saturated).
std::uint64_t seed_flag(const std::string& text);

/// Throws InputError naming `flag` unless minimum <= value <= maximum.
void require_count(const std::string& flag, long long value, long long minimum, long long maximum);

/// The equilibrium for `grasp` — from `warm_start` when given (2 x (n+1) control points), else
/// from the solver's default start — and its elastic-limit check, for commands that need a
/// shape; throws std::runtime_error (exit 1) if the solver did not converge.
struct SolvedShape {
  Equilibrium equilibrium;
  ElasticCheck elastic;
};
SolvedShape solve_shape(const Plate& plate, const Grasp& grasp,
                        const ControlPoints* warm_start = nullptr);

}  // namespace fprm::cli
