#include "fprm/api/solve_plate.hpp"

#include <sstream>
#include <stdexcept>

namespace fprm {

namespace {

std::string model_warning(const PlateSpec& spec, bool locking) {
  if (!locking) return "";
  std::ostringstream out;
  out << "the " << spec.plate.control_points
      << "-control-point Bezier model is too coarse for this plate: most of its energy is "
         "artificial stretching (membrane locking), so the shape, strain and curvature above "
         "are not trustworthy; use more control points (omit control_points to let fprm choose)";
  return out.str();
}

// A solve that found no stable equilibrium says so instead of judging the limits.
ElasticCheck verdict(const Equilibrium& result, ElasticCheck check) {
  if (result.converged && result.stable) return check;
  check.admissible = false;
  check.reason = result.converged ? "no stable equilibrium found (the solver stopped at a saddle)"
                                  : "no stable equilibrium found (the solver did not converge in " +
                                        std::to_string(result.iterations) + " iterations)";
  return check;
}

}  // namespace

PlateSolution solve_plate(const PlateSpec& spec, const Grasp& grasp, const SolveOptions& options) {
  const EquilibriumSolver solver(spec.plate, options);
  PlateSolution solution;
  solution.equilibrium = solver.solve(grasp);
  solution.check =
      verdict(solution.equilibrium,
              check_elastic_limits(spec.plate, grasp, solution.equilibrium.control_points));
  solution.warning = model_warning(spec, locking_suspected(spec.plate, solution.equilibrium));
  solution.quadrature = quadrature_description(options, spec.plate.control_points);
  return solution;
}

SolvedShape solve_shape(const Plate& plate, const Grasp& grasp, const ControlPoints* warm_start) {
  const EquilibriumSolver solver(plate);
  Equilibrium equilibrium = warm_start ? solver.solve(grasp, *warm_start) : solver.solve(grasp);
  if (!equilibrium.converged) throw std::runtime_error("the equilibrium solver did not converge");
  ElasticCheck elastic = check_elastic_limits(plate, grasp, equilibrium.control_points);
  return {std::move(equilibrium), std::move(elastic)};
}

}  // namespace fprm
