#include "fprm/api/validate_scene_path.hpp"

#include "fprm/api/scene_setup.hpp"
#include "fprm/api/thread_limit.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

void require_same_plate(const Plate& scene, const Plate& path, const std::string& file) {
  const bool same = scene.length == path.length && scene.width == path.width &&
                    scene.thickness == path.thickness &&
                    scene.material.youngs_modulus == path.material.youngs_modulus &&
                    scene.material.poisson_ratio == path.material.poisson_ratio &&
                    scene.material.yield_strain == path.material.yield_strain &&
                    scene.model == path.model;
  if (!same) throw InputError(file, "plate", "", "is not the scene's plate");
}

}  // namespace

PathValidation validate_scene_path(const Scene& scene, const PathFile& path,
                                   const std::string& path_source, int threads) {
  require_same_plate(scene.plate, path.plate, path_source);
  const ThreadLimit parallelism(threads);
  const PlannerSettings settings =
      parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace);
  const SceneSetup setup(scene);
  PathValidation validation;
  validation.rules.resolution = settings.options.resolution;
  validation.rules.clearance = scene.clearance;
  if (shapes_are_polylines(path.plate)) {
    validation.report = validate_elastica_path(
        path.waypoints, path.starts, setup.start, setup.goal, path.plate,
        setup.validator.rules().mesh.chordal_tolerance, setup.validator, validation.rules);
    return validation;
  }
  // Twice the planner's Gauss points on other nodes: a path is only accepted if its equilibria
  // do not depend on the quadrature (docs/path-format.md asks writers for that).
  const EquilibriumSolver solver(path.plate, validation_solve_options(path.plate));
  // Branches are followed in the model the planner solved with (the default options).
  SolveOptions planner_options;
  planner_options.compute_min_eigenvalue = false;  // as EquilibriumShapeSolver solves
  const EquilibriumSolver planner_model(path.plate, planner_options);
  validation.report = validate_path(path.waypoints, setup.start, setup.goal, solver,
                                    setup.validator, validation.rules, &planner_model);
  return validation;
}

}  // namespace fprm
