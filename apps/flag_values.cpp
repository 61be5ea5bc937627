#include "apps/flag_values.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_limits.hpp"

namespace fprm::cli {

namespace {

std::string joined(const std::vector<double>& values) {
  std::ostringstream out;
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? " " : "") << values[i];
  return out.str();
}

}  // namespace

Eigen::Vector3d vector3_flag(const std::string& flag, const std::vector<double>& values) {
  if (values.size() != 3) throw InputError("", flag, joined(values), "needs exactly three numbers");
  for (double value : values)
    if (!std::isfinite(value)) throw InputError("", flag, joined(values), "must be finite numbers");
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

Pose pose_flags(const std::vector<double>& translation, const std::vector<double>& rotation) {
  const Pose pose{vector3_flag("--translation", translation), vector3_flag("--rotation", rotation)};
  if (!(pose.translation.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate))
    throw InputError("", "--translation", joined(translation),
                     "must be within +-1e6 m in every coordinate");
  if (!(pose.rotation.norm() <= limits::kMaxAngle))
    throw InputError("", "--rotation", joined(rotation),
                     "must be a rotation vector of at most 1000 rad");
  return pose;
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

void require_count(const std::string& flag, long long value, long long minimum, long long maximum) {
  if (value < minimum || value > maximum)
    throw InputError("", flag, std::to_string(value),
                     "must be from " + std::to_string(minimum) + " to " + std::to_string(maximum));
}

SolvedShape solve_shape(const Plate& plate, const Grasp& grasp, const ControlPoints* warm_start) {
  const EquilibriumSolver solver(plate);
  Equilibrium equilibrium = warm_start ? solver.solve(grasp, *warm_start) : solver.solve(grasp);
  if (!equilibrium.converged) throw std::runtime_error("the equilibrium solver did not converge");
  ElasticCheck elastic = check_elastic_limits(plate, grasp, equilibrium.control_points);
  return {std::move(equilibrium), std::move(elastic)};
}

Grasp grasp_flag(const std::vector<double>& values) {
  const Eigen::Vector3d grasp = vector3_flag("--grasp", values);
  if (!(std::abs(grasp[0]) <= limits::kMaxCoordinate &&
        std::abs(grasp[1]) <= limits::kMaxCoordinate && std::abs(grasp[2]) <= limits::kMaxAngle))
    throw InputError("", "--grasp", joined(values),
                     "must be X1 X3 within +-1e6 m and THETA within +-1000 rad");
  return Grasp{grasp[0], grasp[1], grasp[2]};
}

}  // namespace fprm::cli
