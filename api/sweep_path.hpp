#pragma once
/// The swept volume of a path as one closed mesh for CAD review, and the plate at evenly spaced
/// configurations along it (`fprm sweep`, docs/sweep.md).

#include <string>
#include <vector>

#include "fprm/geometry/swept_volume.hpp"
#include "fprm/geometry/triangle_mesh.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/scene_file.hpp"

namespace fprm {

/// How to sweep; every default is the documented one (docs/sweep.md).
struct SweepRequest {
  double offset = 0.0;  ///< m, 0 to 1e6: extra distance to grow the volume by (e.g. the clearance)
  /// m, 0 or from 0.3 of the margin to 1e6: CGAL alpha wrap's alpha; 0: 0.9 of the margin.
  double alpha = 0.0;
};

/// The swept volume and what it was derived from. Plain value.
struct PathSweep {
  SweptVolume swept;
  double required_margin = 0.0;  ///< m: offset + thickness/2 + resolution/2 + meshing
  double resolution = 0.0;       ///< m, the scene's
  double volume = 0.0;           ///< m^3 enclosed by swept.mesh
  double seconds = 0.0;          ///< wall time of the wrap
};

/// What a sweep will wrap with, decided and checked before any work.
struct SweepPlan {
  SweepOptions options;     ///< margin and alpha
  double tolerance = 0.0;   ///< m: chordal tolerance of the plate sheets
  double resolution = 0.0;  ///< m, the scene's
};

/// Throws InputError naming the field (offset, alpha) unless both are from 0 to 1e6 m.
void check_sweep_request(const SweepRequest& request);

/// Checks `request` and the path (no step may move the plate more than the scene's resolution;
/// InputError naming `path_source` and the waypoint) and derives the margin that contains the
/// plate's solid over the continuous motion. Throws InputError naming the request's field
/// (offset, alpha) when out of range.
SweepPlan plan_sweep(const Scene& scene, const PathFile& path, const SweepRequest& request,
                     const std::string& path_source = "");

/// Wraps the plate sheets of every waypoint as `plan` says. Cannot be interrupted; time grows
/// like the path's area / alpha^2. Thread-safe.
PathSweep sweep_path(const PathFile& path, const SweepPlan& plan);

/// plan_sweep, then sweep_path.
PathSweep sweep_path(const Scene& scene, const PathFile& path, const SweepRequest& request,
                     const std::string& path_source = "");

/// The plate's solid (thickness from the path's plate) at `count` >= 2 waypoints evenly spaced
/// in path length, start and goal included, in the world frame.
std::vector<TriangleMesh> plate_frames(const PathFile& path, int count);

}  // namespace fprm
