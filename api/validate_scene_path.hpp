#pragma once
/// Re-checks a path against its scene, independently of the planner that wrote it
/// (`fprm validate`, docs/path-format.md "Validity").

#include "fprm/io/path_file.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/path_validator.hpp"

namespace fprm {

/// The report and the rules it was checked by. Plain value.
struct PathValidation {
  PathReport report;
  PathRules rules;  ///< resolution and clearance from the scene
  bool valid() const { return report.valid(); }
};

/// Validates `path` against `scene`: grasps, equilibria (re-solved with twice the planner's
/// quadrature), elastic limits, self-contact, the certified motion of the thick plate between
/// waypoints, one equilibrium branch, workspace and step size. Throws InputError naming
/// `path_source` when the path's plate is not the scene's, or `threads` outside 0..1024. Runs on
/// `threads` threads (0: all cores); the report is the same whatever their number. Loads the
/// scene's meshes each call.
PathValidation validate_scene_path(const Scene& scene, const PathFile& path,
                                   const std::string& path_source = "", int threads = 0);

}  // namespace fprm
