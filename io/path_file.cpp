#include "fprm/io/path_file.hpp"

#include <cmath>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/io/atomic_file.hpp"
#include "fprm/io/equilibrium_json.hpp"
#include "fprm/io/json_reader.hpp"
#include "fprm/io/plate_file.hpp"
#include "fprm/mechanics/arc_length_resampling.hpp"
#include "fprm/mechanics/default_start.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/elastica_shape.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

constexpr const char* kFormat = "fprm-path";
constexpr int kVersion = 1;
// The most midline vertices a path file may give a waypoint.
constexpr std::size_t kMaxMidlineVertices = kMaxElasticaShapeSegments + 1;

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// An elastica waypoint's own key: what re-solves it (its start curvature and force) and the
// midline polyline that is its shape.
nlohmann::json elastica_json(const StartWrench& start, const ControlPoints& midline) {
  return {{"start_curvature", start.curvature},
          {"force", {start.force.x(), start.force.y()}},
          {"midline", control_points_to_json(midline)}};
}

// The start wrench of an elastica waypoint whose planner's is not known: that of the elastica
// shot from its midline.
StartWrench shot_start(const Plate& plate, const Configuration& waypoint) {
  const int segments = static_cast<int>(waypoint.shape.cols()) - 1;
  const ElasticaSolution solved =
      continued_elastica(ElasticaSolver(plate, elastica_shape_options(plate, segments)),
                         waypoint.grasp, waypoint.shape);
  return {solved.curvature[0], solved.force};
}

// The Bézier fit of an elastica waypoint: its midline's vertices lie at equal arc length, as
// the fit takes them; a midline of no more vertices than control points is resampled first.
ControlPoints bezier_fit(const Plate& plate, const Configuration& waypoint) {
  const Eigen::Matrix2Xd& midline = waypoint.shape;
  return fit_arc_length_samples(plate, waypoint.grasp,
                                midline.cols() > plate.control_points
                                    ? midline
                                    : resample_by_arc_length(midline, 2 * plate.control_points));
}

StartWrench read_start(const JsonObjectReader& reader) {
  StartWrench start;
  start.curvature = reader.number("start_curvature");
  const nlohmann::json& force = reader.member("force");
  if (!force.is_array() || force.size() != 2 || !force[0].is_number() || !force[1].is_number())
    reader.fail("force", "must be two numbers [n1, n3] (N)");
  start.force << force[0].get<double>(), force[1].get<double>();
  if (!start.force.allFinite()) reader.fail("force", "must be finite");
  return start;
}

Configuration read_waypoint(const nlohmann::json& value, const std::string& file,
                            const std::string& key, const Plate& plate, PathFile& path) {
  const JsonObjectReader reader(value, file, key);
  const bool elastica = shapes_are_polylines(plate);
  if (elastica)
    reader.reject_unknown_keys({"grasp", "translation", "rotation", "control_points", "elastica"});
  else
    reader.reject_unknown_keys({"grasp", "translation", "rotation", "control_points"});
  const Eigen::Vector3d grasp = reader.grasp("grasp");
  Configuration configuration;
  configuration.grasp = Grasp{grasp[0], grasp[1], grasp[2]};
  configuration.pose = Pose{reader.position("translation"), reader.rotation("rotation")};
  configuration.shape =
      control_points_from_json(reader.member("control_points"), plate.control_points, file,
                               reader.key_path("control_points"));
  if (!elastica) return configuration;
  // The elastica's shape is its midline; the control points are its Bézier fit, for readers
  // that know the Bézier model only.
  const JsonObjectReader own = reader.object("elastica");
  own.reject_unknown_keys({"start_curvature", "force", "midline"});
  path.starts.push_back(read_start(own));
  const nlohmann::json& midline = own.member("midline");
  if (!midline.is_array() || midline.size() < 3 || midline.size() > kMaxMidlineVertices)
    own.fail("midline", "must be an array of 3 to " + std::to_string(kMaxMidlineVertices) +
                            " points [x1, 0, x3]");
  configuration.shape = control_points_from_json(midline, static_cast<int>(midline.size()), file,
                                                 own.key_path("midline"));
  return configuration;
}

}  // namespace

void write_path_file(const std::string& file, const PathFile& path) {
  const bool elastica = shapes_are_polylines(path.plate);
  nlohmann::json waypoints = nlohmann::json::array();
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Configuration& waypoint = path.waypoints[i];
    nlohmann::json entry = {{"grasp", grasp_to_json(waypoint.grasp)},
                            {"translation", vector_json(waypoint.pose.translation)},
                            {"rotation", vector_json(waypoint.pose.rotation)}};
    if (elastica) {
      const bool known = i < path.starts.size() && std::isfinite(path.starts[i].curvature);
      entry["control_points"] = control_points_to_json(bezier_fit(path.plate, waypoint));
      entry["elastica"] =
          elastica_json(known ? path.starts[i] : shot_start(path.plate, waypoint), waypoint.shape);
    } else {
      entry["control_points"] = control_points_to_json(waypoint.shape);
    }
    waypoints.push_back(std::move(entry));
  }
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
  const nlohmann::json& waypoints = reader.member("waypoints");
  if (!waypoints.is_array() || waypoints.empty())
    reader.fail("waypoints", "must be a non-empty array of waypoints");
  for (std::size_t i = 0; i < waypoints.size(); ++i)
    path.waypoints.push_back(read_waypoint(
        waypoints[i], file, "waypoints[" + std::to_string(i) + "]", path.plate, path));
  if (reader.has("stats")) path.stats = reader.member("stats");
  return path;
}

}  // namespace fprm
