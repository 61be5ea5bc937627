#include "apps/flag_values.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/input_error.hpp"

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
  return Pose{vector3_flag("--translation", translation), vector3_flag("--rotation", rotation)};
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
  return Grasp{grasp[0], grasp[1], grasp[2]};
}

}  // namespace fprm::cli
