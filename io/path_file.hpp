#pragma once
/// The `fprm-path` file (docs/path-format.md): the plate as planned and the dense list of
/// waypoints.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fprm/planning/configuration.hpp"

namespace fprm {

struct PathFile {
  Plate plate;
  std::vector<Configuration> waypoints;  ///< start first, goal last
  nlohmann::json stats = nlohmann::json::object();
};

/// Writes `path` atomically: format, version, plate, waypoints (grasp, translation, rotation,
/// control_points [[x1, 0, x3], ...]) and stats. Numbers with full double precision.
void write_path_file(const std::string& file, const PathFile& path);

/// Reads and checks a path file. Throws InputError naming the file and key
/// ("waypoints[3].control_points") for bad JSON, a wrong format or version, an invalid plate,
/// no waypoints, or a waypoint with missing or malformed values.
PathFile read_path_file(const std::string& file);

}  // namespace fprm
