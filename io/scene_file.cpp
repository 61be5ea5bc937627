#include "fprm/io/scene_file.hpp"

#include <cmath>
#include <filesystem>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_file.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/geometry/mesh_reader.hpp"
#include "fprm/io/json_reader.hpp"
#include "fprm/io/plate_file.hpp"

namespace fprm {

namespace {

// Control points given with a grasp must agree with the four points the grasp fixes within
// the tolerance docs/scene-format.md gives for an equilibrium (1e-3 L); hand-typed rounding passes.
constexpr double kFixedPointTolerance = 1e-3;

std::string indexed(const std::string& key_path, std::size_t index) {
  return key_path + "[" + std::to_string(index) + "]";
}

Pose read_pose(const JsonObjectReader& reader) {
  return {reader.position("translation"), reader.rotation("rotation")};
}

ObstaclePart read_obstacle(const nlohmann::json& object, const std::string& source,
                           const std::string& key_path) {
  const JsonObjectReader reader(object, source, key_path);
  reader.reject_unknown_keys({"mesh", "transform"});
  const std::string mesh = reader.string("mesh");
  if (mesh.empty()) reader.fail("mesh", "must name a mesh file");
  std::filesystem::path file(mesh);
  if (file.is_relative()) file = std::filesystem::path(source).parent_path() / file;
  file = file.lexically_normal();
  try {
    require_regular_file(file.string(), kMaxMeshFileBytes);
  } catch (const InputError& error) {
    reader.fail("mesh",
                file.string() + " " + error.reason() + " (paths are relative to the scene)");
  }
  ObstaclePart part{file.string(), Pose{}};
  if (reader.has("transform")) {
    const JsonObjectReader transform = reader.object("transform");
    transform.reject_unknown_keys({"translation", "rotation"});
    if (transform.has("translation")) part.pose.translation = transform.position("translation");
    if (transform.has("rotation")) part.pose.rotation = transform.rotation("rotation");
  }
  return part;
}

ControlPoints read_control_points(const JsonObjectReader& reader, const Plate& plate,
                                  const Grasp& grasp) {
  const nlohmann::json& array = reader.member("control_points");
  const std::string key_path = reader.key_path("control_points");
  const auto count = static_cast<std::size_t>(plate.control_points);
  if (!array.is_array() || array.size() != count)
    reader.fail("control_points", "must be an array of " + std::to_string(count) +
                                      " points [x1, 0, x3] (the plate's control_points)");
  ControlPoints points(2, plate.control_points);
  for (std::size_t i = 0; i < count; ++i) {
    const nlohmann::json& point = array[i];
    const auto fail = [&](const std::string& reason) {
      throw InputError(reader.source(), indexed(key_path, i), json_excerpt(point), reason);
    };
    if (!point.is_array() || point.size() != 3) fail("must be a point [x1, 0, x3]");
    for (const nlohmann::json& coordinate : point)
      if (!coordinate.is_number() ||
          !(std::abs(coordinate.get<double>()) <= limits::kMaxCoordinate))
        fail("must hold three finite numbers within +-1e6 m");
    if (point[1].get<double>() != 0.0)
      fail("must lie in the plate's x1-x3 plane: the middle coordinate must be 0");
    points.col(static_cast<Eigen::Index>(i)) << point[0].get<double>(), point[2].get<double>();
  }
  ControlPoints fixed = points;
  apply_grasp(plate, grasp, fixed);
  const int n = plate.degree();
  for (int i : {0, 1, n - 1, n})
    if ((fixed.col(i) - points.col(i)).norm() >= kFixedPointTolerance * plate.length)
      throw InputError(reader.source(), indexed(key_path, static_cast<std::size_t>(i)),
                       json_excerpt(array[static_cast<std::size_t>(i)]),
                       "disagrees with the point the grasp fixes (" + std::to_string(fixed(0, i)) +
                           ", 0, " + std::to_string(fixed(1, i)) + ")");
  return points;
}

ConfigurationSpec read_configuration(const JsonObjectReader& parent, const std::string& key,
                                     const Plate& plate) {
  const JsonObjectReader reader = parent.object(key);
  reader.reject_unknown_keys({"grasp", "translation", "rotation", "control_points"});
  const Eigen::Vector3d grasp = reader.grasp("grasp");
  ConfigurationSpec spec{{grasp[0], grasp[1], grasp[2]}, read_pose(reader), std::nullopt};
  if (reader.has("control_points"))
    spec.control_points = read_control_points(reader, plate, spec.grasp);
  return spec;
}

}  // namespace

Scene read_scene(const std::string& path) {
  return parse_scene(read_json_file(path, kMaxSceneFileBytes), path);
}

Scene parse_scene(const nlohmann::json& document, const std::string& path) {
  const JsonObjectReader reader(document, path, "");
  reader.reject_unknown_keys({"format", "version", "plate", "obstacles", "workspace", "clearance",
                              "start", "goal", "planner"});
  if (reader.string("format") != "fprm-scene") reader.fail("format", "must be \"fprm-scene\"");
  if (reader.integer("version") != 1) reader.fail("version", "must be 1 (the only version)");

  Scene scene;
  scene.path = path;
  const PlateSpec plate = parse_plate(reader.member("plate"), path, "plate");
  scene.plate = plate.plate;
  scene.control_points_given = plate.control_points_given;

  const nlohmann::json& obstacles = reader.member("obstacles");
  if (!obstacles.is_array()) reader.fail("obstacles", "must be an array of {\"mesh\": ...}");
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    scene.obstacles.push_back(read_obstacle(obstacles[i], path, indexed("obstacles", i)));

  const JsonObjectReader workspace = reader.object("workspace");
  workspace.reject_unknown_keys({"min", "max"});
  scene.workspace = Eigen::AlignedBox3d(workspace.position("min"), workspace.position("max"));
  if ((scene.workspace.min().array() > scene.workspace.max().array()).any())
    workspace.fail("min", "must not exceed workspace.max in any coordinate");

  scene.clearance = reader.optional_number("clearance").value_or(0.0);
  if (!(scene.clearance >= 0.0 && scene.clearance <= limits::kMaxCoordinate))
    reader.fail("clearance", "must be from 0 to 1e6 m");

  scene.start = read_configuration(reader, "start", scene.plate);
  scene.goal = read_configuration(reader, "goal", scene.plate);

  if (reader.has("planner")) {
    if (!reader.member("planner").is_object()) reader.fail("planner", "must be a JSON object");
    scene.planner = reader.member("planner");
  }
  return scene;
}

}  // namespace fprm
