#pragma once
/// The `fprm-scene` file (docs/scene-format.md): a plate, an obstacle assembly,
/// the workspace, the clearance, a start and a goal configuration, and planner options.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// One configuration of the plate as a scene states it: the grasp, the pose of the plate frame,
/// and optionally the control points (2 x (n+1), column i = (x1, x3) of P_i, metres) saying
/// which equilibrium is meant where a grasp has several; they are the warm start of its solve.
struct ConfigurationSpec {
  Grasp grasp;
  Pose pose;
  std::optional<ControlPoints> control_points;
};

/// A scene, as read and checked by read_scene. Plain value; thread-safe for concurrent const use.
struct Scene {
  std::string path;  ///< the scene file as given to read_scene
  Plate plate;       ///< validated (mechanics validate())
  /// False when the plate object gave no `control_points` and fprm chose the count.
  bool control_points_given = false;
  /// Obstacle meshes, their paths resolved against the scene file's directory (and found to exist).
  std::vector<ObstaclePart> obstacles;
  /// The box that the plate's translation t must stay in (m); min <= max in every coordinate.
  Eigen::AlignedBox3d workspace;
  double clearance = 0.0;  ///< m, >= 0: the distance the plate must keep from every obstacle
  ConfigurationSpec start, goal;
  /// The `planner` object as written ({} when absent); the planner reads and checks its keys.
  nlohmann::json planner = nlohmann::json::object();
};

/// Reads and checks a scene file. Throws InputError naming the file, the key path (e.g.
/// "obstacles[2].transfrom", "goal.control_points[3]"), the offending value and the reason for:
/// unreadable file or bad JSON, wrong `format` or `version`, a missing required key, an unknown
/// key, a wrong type, a non-finite number, an invalid plate, a missing mesh file, workspace
/// min > max, a negative clearance, or control points that are the wrong count, leave the
/// x1–x3 plane, or disagree with their grasp's four fixed points by 1e-3 L or more.
/// It does not decide whether start and goal are admissible or collision-free (the planner does).
Scene read_scene(const std::string& path);

/// Checks a scene document (parsed JSON, e.g. built in a program) exactly as read_scene checks a
/// file. `path` names the document in messages and becomes Scene::path; relative mesh paths are
/// resolved against its directory.
Scene parse_scene(const nlohmann::json& document, const std::string& path);

}  // namespace fprm
