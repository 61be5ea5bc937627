#include "fprm/api/plate_mesh.hpp"

#include "fprm/mechanics/elastica_midline.hpp"

namespace fprm {

TriangleMesh plate_mesh(const Plate& plate, const SolvedShape& shape,
                        const PlateMeshOptions& options) {
  if (!shape.elastica)
    return triangulate_plate(BezierCurve(shape.equilibrium.control_points), plate.width, options);
  const ElasticaMidline midline =
      elastica_midline(plate, *shape.elastica, options.chordal_tolerance);
  return triangulate_polyline_plate(midline.points, midline.normals, plate.width, options);
}

}  // namespace fprm
