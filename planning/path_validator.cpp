#include "planning/path_validator.hpp"

#include <algorithm>
#include <sstream>

#include "mechanics/elastic_limits.hpp"

namespace fprm {

namespace {

std::string metres(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value << " m";
  return out.str();
}

bool same_place(const Configuration& a, const Configuration& b, double length) {
  const Eigen::Vector3d grasp_a(a.grasp.x1, a.grasp.x3, a.grasp.theta);
  const Eigen::Vector3d grasp_b(b.grasp.x1, b.grasp.x3, b.grasp.theta);
  const double tolerance = 1e-9 * std::max(length, 1.0);
  return (grasp_a - grasp_b).cwiseAbs().maxCoeff() <= tolerance &&
         (a.pose.translation - b.pose.translation).cwiseAbs().maxCoeff() <= tolerance &&
         rotation_distance(a.pose.rotation, b.pose.rotation) <= 1e-9;
}

}  // namespace

SolveOptions validation_solve_options(const Plate& plate) {
  SolveOptions options;
  options.quadrature = Quadrature::gauss_legendre;
  options.gauss_points = 2 * default_gauss_points(plate.control_points);
  return options;
}

PathReport validate_path(const std::vector<Configuration>& waypoints, const Configuration& start,
                         const Configuration& goal, const EquilibriumSolver& solver,
                         const ConfigurationValidator& validator, const PathRules& rules) {
  const Plate& plate = solver.plate();
  const double length = plate.length;
  PathReport report;
  report.waypoints = waypoints.size();
  const auto problem = [&](std::size_t index, std::string what) {
    report.problems.push_back({index, std::move(what)});
  };
  if (waypoints.empty()) {
    problem(0, "the path has no waypoints");
    return report;
  }
  if (!same_place(waypoints.front(), start, length))
    problem(0, "the first waypoint is not the scene's start");
  if (!same_place(waypoints.back(), goal, length))
    problem(waypoints.size() - 1, "the last waypoint is not the scene's goal");

  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Configuration& waypoint = waypoints[i];
    if (waypoint.shape.cols() != plate.control_points) {
      problem(i, "has " + std::to_string(waypoint.shape.cols()) + " control points, the plate " +
                     std::to_string(plate.control_points));
      continue;
    }
    ControlPoints fixed = waypoint.shape;
    apply_grasp(plate, waypoint.grasp, fixed);
    const double fixed_error = max_control_point_distance(fixed, waypoint.shape);
    if (fixed_error > rules.grasp_tolerance * length)
      problem(i, "its control points miss the grasp's fixed points by " + metres(fixed_error));

    const Equilibrium again = solver.solve(waypoint.grasp, waypoint.shape);
    const double drift = max_control_point_distance(again.control_points, waypoint.shape);
    report.largest_equilibrium_drift = std::max(report.largest_equilibrium_drift, drift);
    report.largest_energy = std::max(report.largest_energy, again.energy.total());
    if (!again.converged || drift >= rules.equilibrium_tolerance * length)
      problem(i, "is not an equilibrium: re-minimizing moves a control point by " + metres(drift));
    else if (!again.stable)
      problem(i, "is not a stable equilibrium (the Hessian is not positive definite)");

    const ElasticCheck elastic = check_elastic_limits(plate, waypoint.grasp, waypoint.shape);
    if (!elastic.admissible) problem(i, "is outside the elastic limits: " + elastic.reason);
    if (!validator.is_valid(waypoint)) problem(i, "is not valid: " + validator.explain(waypoint));

    if (i + 1 < waypoints.size() && waypoints[i + 1].shape.cols() == plate.control_points) {
      const double step = displacement_bound(plate, waypoint, waypoints[i + 1]);
      report.largest_step = std::max(report.largest_step, step);
      report.length += step;
      if (!(step <= rules.resolution * (1.0 + 1e-9)))  // a NaN step fails too
        problem(i, "the step to the next waypoint moves the plate up to " + metres(step) +
                       ", more than the resolution " + metres(rules.resolution));
    }
  }
  return report;
}

}  // namespace fprm
