#include "fprm/api/solve_plate.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_text.hpp"
#include "fprm/io/bezier_only.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"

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

// Samples of a warm start's Bézier midline from which the elastica fits its start (more than the
// elastica's sine fit resolves).
constexpr int kWarmStartSamples = 65;

SolvedShape solve_elastica_shape(const Plate& plate, const Grasp& grasp,
                                 const ControlPoints* warm_start) {
  const ElasticaSolver solver(plate);
  ElasticaSolution elastica =
      warm_start ? solver.solve(grasp, sample_bezier(*warm_start, kWarmStartSamples))
                 : solver.solve(grasp);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SolvedShape shape;
  shape.equilibrium.grasp = grasp;
  // A trace that missed the grasp has no midline worth fitting: the Bézier model's start
  // (the grasp's Hermite curve where no elastica start converges) stands in.
  shape.equilibrium.control_points = elastica.converged
                                         ? bezier_start(plate, elastica)
                                         : EquilibriumSolver(plate).default_start(grasp);
  shape.equilibrium.energy.bending = elastica.energy;
  shape.equilibrium.converged = elastica.converged;
  shape.equilibrium.stable = elastica.stable;
  shape.equilibrium.iterations = elastica.iterations;
  shape.equilibrium.gradient_norm = kNaN;
  shape.equilibrium.min_hessian_eigenvalue = kNaN;
  shape.elastic = check_elastica_limits(plate, elastica);
  shape.elastica = std::move(elastica);
  return shape;
}

std::string grasp_text(const Grasp& grasp) {
  return number_text(grasp.x1) + " " + number_text(grasp.x3) + " " + number_text(grasp.theta);
}

}  // namespace

PlateSolution solve_plate(const PlateSpec& spec, const Grasp& grasp, const SolveOptions& options) {
  require_bezier_model(spec.plate, "", "model",
                       "solve_plate (solve_model_shape solves either model)");
  const EquilibriumSolver solver(spec.plate, options);
  PlateSolution solution;
  solution.equilibrium = solver.solve(grasp);
  solution.check = stability_verdict(
      solution.equilibrium,
      check_elastic_limits(spec.plate, grasp, solution.equilibrium.control_points));
  solution.warning = model_warning(spec, locking_suspected(spec.plate, solution.equilibrium));
  solution.quadrature = quadrature_description(options, spec.plate.control_points);
  return solution;
}

ElasticCheck stability_verdict(const Equilibrium& result, ElasticCheck check) {
  if (result.converged && result.stable) return check;
  check.admissible = false;
  check.reason = result.converged ? "no stable equilibrium found (the solver stopped at a saddle)"
                                  : "no stable equilibrium found (the solver did not converge in " +
                                        std::to_string(result.iterations) + " iterations)";
  return check;
}

SolvedShape solve_model_shape(const Plate& plate, const Grasp& grasp,
                              const ControlPoints* warm_start) {
  if (plate.model == PlateModel::elastica) return solve_elastica_shape(plate, grasp, warm_start);
  const EquilibriumSolver solver(plate);
  Equilibrium equilibrium = warm_start ? solver.solve(grasp, *warm_start) : solver.solve(grasp);
  ElasticCheck elastic = check_elastic_limits(plate, grasp, equilibrium.control_points);
  return {std::move(equilibrium), std::move(elastic), std::nullopt};
}

SolvedShape solve_shape(const Plate& plate, const Grasp& grasp, const ControlPoints* warm_start) {
  SolvedShape shape = solve_model_shape(plate, grasp, warm_start);
  if (!shape.equilibrium.converged && shape.elastica && !grasp_reachable(plate, grasp))
    throw InputError("", "grasp", grasp_text(grasp),
                     "no inextensible plate reaches it: the grasped edges are further apart "
                     "than the plate length " +
                         number_text(plate.length) + " m");
  if (!shape.equilibrium.converged)
    throw std::runtime_error("the equilibrium solver did not converge");
  return shape;
}

}  // namespace fprm
