#pragma once
/// The triangulated plate of a solved shape, whichever model solved it (docs/mechanics.md, "The
/// elastica's shape in geometry").

#include "fprm/api/solve_plate.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm {

/// The plate-frame mesh of `shape`: triangulate_plate over the Bézier midline, or, for an
/// elastica shape, triangulate_polyline_plate over elastica_midline(options.chordal_tolerance).
/// Either way no point of the mesh is further than options.chordal_tolerance from the model's
/// true surface, the bound clearance verdicts subtract. Throws InputError as those do.
TriangleMesh plate_mesh(const Plate& plate, const SolvedShape& shape,
                        const PlateMeshOptions& options = {});

}  // namespace fprm
