#pragma once
/// The `fprm-path` file (docs/path-format.md): the plate as planned and the dense list of
/// waypoints.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fprm/mechanics/wrench_sampler.hpp"
#include "fprm/planning/configuration.hpp"

namespace fprm {

struct PathFile {
  Plate plate;
  /// Start first, goal last. For an elastica plate each shape is the waypoint's midline
  /// polyline (elastica_shape.hpp), not control points.
  std::vector<Configuration> waypoints;
  nlohmann::json stats = nlohmann::json::object();
  /// Elastica plates: each waypoint's start curvature and force (the `elastica` key), read from
  /// the file; empty for the Bézier model. When writing, a missing entry or a NaN curvature
  /// means not known.
  std::vector<StartWrench> starts;
};

/// Writes `path` atomically: format, version, plate, waypoints (grasp, translation, rotation,
/// control_points [[x1, 0, x3], ...]) and stats. Numbers with full double precision. A waypoint
/// of an elastica plate also gets `elastica` (start_curvature, force, midline): its start wrench
/// from `path.starts`, or shot from its midline when not given, and its control points are the
/// least-squares Bézier fit of its midline.
void write_path_file(const std::string& file, const PathFile& path);

/// Reads and checks a path file. Throws InputError naming the file and key
/// ("waypoints[3].control_points", "waypoints[3].elastica.midline") for bad JSON, a wrong format
/// or version, an invalid plate, no waypoints, or a waypoint with missing or malformed values.
PathFile read_path_file(const std::string& file);

}  // namespace fprm
