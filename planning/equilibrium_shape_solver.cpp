#include "planning/equilibrium_shape_solver.hpp"

#include "mechanics/elastic_limits.hpp"

namespace fprm {

EquilibriumShapeSolver::EquilibriumShapeSolver(const Plate& plate, SolveOptions options)
    : solver_(plate, options) {}

ShapeResult EquilibriumShapeSolver::compute(const Grasp& grasp,
                                            const ControlPoints* warm_start) const {
  Equilibrium equilibrium = warm_start ? solver_.solve(grasp, *warm_start) : solver_.solve(grasp);
  ShapeResult result;
  result.admissible =
      equilibrium.converged && equilibrium.stable &&
      check_elastic_limits(solver_.plate(), grasp, equilibrium.control_points).admissible;
  result.shape = std::move(equilibrium.control_points);
  return result;
}

}  // namespace fprm
