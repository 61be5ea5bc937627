#pragma once
/// The `fprm-roadmap` file (docs/roadmap-format.md): an f-PRM roadmap saved after a run, with
/// what it was built for, so that a later `fprm plan --roadmap` of the same scene answers its
/// query on it, and a roadmap built for another scene, plate or resolution is refused.

#include <Eigen/Geometry>
#include <string>

#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"
#include "fprm/planning/flexible_prm.hpp"
#include "fprm/planning/roadmap.hpp"

namespace fprm {

/// What a roadmap's nodes and edges mean: the plate they were solved for, the obstacles they
/// were checked against, and the planner options under which an edge was validated. A roadmap
/// is only reused where all of these are equal (bit for bit for the numbers).
struct RoadmapContext {
  Plate plate;
  /// FNV-1a 64-bit hash of the obstacle parts in order (each mesh file's bytes and its pose's
  /// six doubles), as 16 hex digits: equal scenes give equal text, a changed mesh or pose a
  /// different one (with a 2^-64 chance of collision).
  std::string obstacles;
  double resolution = 0.0;             ///< m (PlannerOptions::resolution, resolved)
  double shape_match_tolerance = 0.0;  ///< m (PlannerOptions::shape_match_tolerance, resolved)
  double clearance = 0.0;              ///< m (the scene's clearance)
  Eigen::AlignedBox3d workspace;       ///< m (the scene's workspace)
  bool rigid = false;                  ///< rigid baseline (PlannerOptions::rigid)
  /// The equilibrium solver's energy quadrature (quadrature_description()): the shapes of the
  /// nodes and along the edges are minima of that rule's energy. For an elastica plate, the
  /// shooting's RK4 steps and the shapes' vertices (elastica_shape_options).
  std::string quadrature;
  /// Points of every node's shape: the plate's control points, or an elastica shape's vertices.
  /// Derived from the rest, not written.
  Eigen::Index shape_points = 0;
};

/// The context of a roadmap planned in `scene` with `resolved_options` (resolved() or
/// FlexiblePrm::options()) and equilibria solved with `solve_options` (EquilibriumShapeSolver's),
/// or for an elastica plate as plate_shape_solver solves it for `mesh`. Reads every obstacle
/// mesh file to hash it; throws InputError naming a file that cannot be read.
RoadmapContext roadmap_context(const Scene& scene, const PlannerOptions& resolved_options,
                               const SolveOptions& solve_options,
                               const PlateMeshOptions& mesh = {});

/// A roadmap as read back: the nodes (configurations, attempts, failures) and edges in their
/// saved order, and where the planner's random streams stood.
struct RoadmapFile {
  RoadmapContext context;
  Roadmap roadmap;
  FlexiblePrm::StreamPositions streams;
  /// Elastica plates: each node's start curvature and force (NaN curvature where the file has
  /// none); empty for the Bézier model.
  std::vector<StartWrench> starts;
};

/// Writes `roadmap` atomically (temporary file + rename): format, version, plate, `built_for`
/// (the rest of `context`), streams, nodes and edges. Doubles are written in the shortest form
/// that reads back to the same bits, so a restored roadmap is bit-identical. The tried-pair set
/// is not saved (see Roadmap::mark_tried). Throws InputError naming `file` if it cannot be
/// written.
/// `starts` (elastica plates: one per node, a NaN curvature where unknown) are written as each
/// node's `elastica_start`.
void write_roadmap_file(const std::string& file, const RoadmapContext& context,
                        const Roadmap& roadmap, FlexiblePrm::StreamPositions streams,
                        const std::vector<StartWrench>& starts = {});

/// Reads a roadmap file and checks that it was built for `expected`. Throws InputError naming
/// `file`, the key and the value for: an unreadable, truncated or non-JSON file, a wrong format or
/// version, a missing, unknown or malformed member, an edge whose endpoints are equal or not
/// nodes, failures above attempts, and for any difference from `expected` ("plate.length",
/// "built_for.resolution", "built_for.obstacles", ...), saying what the file holds and what the
/// scene asks for.
RoadmapFile read_roadmap_file(const std::string& file, const RoadmapContext& expected);

}  // namespace fprm
