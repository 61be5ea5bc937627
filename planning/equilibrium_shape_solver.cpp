#include "fprm/planning/equilibrium_shape_solver.hpp"

#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/elastic_limits_along_blend.hpp"
#include "fprm/planning/configuration.hpp"

namespace fprm {

namespace {

// ShapeResult carries no eigenvalue: the cheaper Cholesky stability test suffices.
SolveOptions without_eigenvalue(SolveOptions options) {
  options.compute_min_eigenvalue = false;
  return options;
}

// The branch test's solve stops within this fraction of its comparison tolerance: a result
// that close cannot change the answer except within 1 % of the boundary, and on the bundled
// scenes the shapes it compares differ by at most 2e-6 of the tolerance (box, seed 1: 15,600
// backward steps) or by a whole jump.
constexpr double kBranchTestAccuracy = 1e-2;

}  // namespace

EquilibriumShapeSolver::EquilibriumShapeSolver(const Plate& plate, SolveOptions options)
    : solver_(plate, without_eigenvalue(options)) {}

ShapeResult EquilibriumShapeSolver::compute(const Grasp& grasp,
                                            const ControlPoints* warm_start) const {
  return judged(grasp, warm_start ? solver_.solve(grasp, *warm_start) : solver_.solve(grasp));
}

ShapeResult EquilibriumShapeSolver::compute_continued(const Grasp& grasp,
                                                      const ControlPoints& warm_start,
                                                      const Grasp& warm_grasp,
                                                      const EarlierShape* earlier) const {
  return judged(grasp, earlier ? solver_.solve(grasp, warm_start, warm_grasp, *earlier)
                               : solver_.solve(grasp, warm_start, warm_grasp));
}

bool EquilibriumShapeSolver::compute_continues_to(const Grasp& grasp,
                                                  const ControlPoints& warm_start,
                                                  const Grasp& warm_grasp,
                                                  const ControlPoints& expected,
                                                  double tolerance) const {
  const Equilibrium reached =
      solver_.solve_to_accuracy(grasp, warm_start, warm_grasp, kBranchTestAccuracy * tolerance);
  return reached.converged && reached.stable &&
         max_control_point_distance(reached.control_points, expected) <= tolerance;
}

ShapeResult EquilibriumShapeSolver::judged(const Grasp& grasp, Equilibrium equilibrium) const {
  ShapeResult result;
  const ElasticCheck limits =
      check_elastic_limits(solver_.plate(), grasp, equilibrium.control_points);
  result.admissible = equilibrium.converged && equilibrium.stable && limits.admissible;
  result.self_distance = limits.self_distance;
  result.shape = std::move(equilibrium.control_points);
  return result;
}

bool EquilibriumShapeSolver::blend_admissible(const ControlPoints& a,
                                              const ControlPoints& b) const {
  return elastic_limits_along_blend(solver_.plate(), a, b).within;
}

double EquilibriumShapeSolver::shape_energy(const ControlPoints& shape) const {
  return solver_.energy().parts(shape).total();
}

}  // namespace fprm
