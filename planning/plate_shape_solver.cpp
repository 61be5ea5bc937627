#include "fprm/planning/plate_shape_solver.hpp"

#include "fprm/mechanics/plate_shape.hpp"
#include "fprm/planning/elastica_shape_solver.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"

namespace fprm {

std::unique_ptr<const ShapeSolver> plate_shape_solver(const Plate& plate,
                                                      const SolveOptions& options,
                                                      const PlateMeshOptions& mesh) {
  if (shapes_are_polylines(plate))
    return std::make_unique<const ElasticaShapeSolver>(plate, mesh.chordal_tolerance);
  return std::make_unique<const EquilibriumShapeSolver>(plate, options);
}

}  // namespace fprm
