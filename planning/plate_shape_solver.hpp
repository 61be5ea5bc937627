#pragma once
/// The ShapeSolver of a plate's model (docs/mechanics.md, "Choosing the model").

#include <memory>

#include "fprm/geometry/plate_surface.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm {

/// EquilibriumShapeSolver(plate, options) for the Bézier model; for the elastica an
/// ElasticaShapeSolver whose shapes stay within `mesh.chordal_tolerance` of their curve, the
/// tolerance the collision meshes keep (`options` are the Bézier solver's and not used). Throws
/// InputError for an invalid plate or tolerance.
std::unique_ptr<const ShapeSolver> plate_shape_solver(const Plate& plate,
                                                      const SolveOptions& options,
                                                      const PlateMeshOptions& mesh);

}  // namespace fprm
