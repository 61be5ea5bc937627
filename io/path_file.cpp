#include "fprm/io/path_file.hpp"

#include "fprm/geometry/input_error.hpp"
#include "fprm/io/atomic_file.hpp"
#include "fprm/io/bezier_only.hpp"
#include "fprm/io/equilibrium_json.hpp"
#include "fprm/io/json_reader.hpp"
#include "fprm/io/plate_file.hpp"

namespace fprm {

namespace {

constexpr const char* kFormat = "fprm-path";
constexpr int kVersion = 1;

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Configuration read_waypoint(const nlohmann::json& value, const std::string& file,
                            const std::string& key, const Plate& plate) {
  const JsonObjectReader reader(value, file, key);
  reader.reject_unknown_keys({"grasp", "translation", "rotation", "control_points"});
  const Eigen::Vector3d grasp = reader.grasp("grasp");
  Configuration configuration;
  configuration.grasp = Grasp{grasp[0], grasp[1], grasp[2]};
  configuration.pose = Pose{reader.position("translation"), reader.rotation("rotation")};
  configuration.shape =
      control_points_from_json(reader.member("control_points"), plate.control_points, file,
                               reader.key_path("control_points"));
  return configuration;
}

}  // namespace

void write_path_file(const std::string& file, const PathFile& path) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (const Configuration& waypoint : path.waypoints)
    waypoints.push_back({{"grasp", grasp_to_json(waypoint.grasp)},
                         {"translation", vector_json(waypoint.pose.translation)},
                         {"rotation", vector_json(waypoint.pose.rotation)},
                         {"control_points", control_points_to_json(waypoint.shape)}});
  const nlohmann::json document = {{"format", kFormat},
                                   {"version", kVersion},
                                   {"plate", plate_to_json(path.plate)},
                                   {"waypoints", waypoints},
                                   {"stats", path.stats}};
  write_text_file_atomically(file, document.dump(1) + "\n");
}

PathFile read_path_file(const std::string& file) {
  const nlohmann::json document = read_json_file(file, kMaxPathFileBytes);
  const JsonObjectReader reader(document, file, "");
  reader.reject_unknown_keys({"format", "version", "plate", "waypoints", "stats"});
  if (reader.string("format") != kFormat) reader.fail("format", "must be \"fprm-path\"");
  if (reader.integer("version") != kVersion) reader.fail("version", "must be 1");
  PathFile path;
  path.plate = parse_plate(reader.member("plate"), file, "plate").plate;
  // Its waypoints hold Bézier control points only: nothing an elastica shape can be re-solved from.
  require_bezier_model(path.plate, file, "plate.model", "fprm-path files");
  const nlohmann::json& waypoints = reader.member("waypoints");
  if (!waypoints.is_array() || waypoints.empty())
    reader.fail("waypoints", "must be a non-empty array of waypoints");
  for (std::size_t i = 0; i < waypoints.size(); ++i)
    path.waypoints.push_back(
        read_waypoint(waypoints[i], file, "waypoints[" + std::to_string(i) + "]", path.plate));
  if (reader.has("stats")) path.stats = reader.member("stats");
  return path;
}

}  // namespace fprm
