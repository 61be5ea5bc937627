// fprm check: is one configuration of a scene's plate valid — within the elastic limits, inside
// the workspace, and free of the obstacles by the scene's clearance — and how far it stays.

#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>

#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/equilibrium_json.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/collision_validator.hpp"

namespace fprm::cli {

namespace {

struct CheckFlags {
  std::string scene;
  std::vector<double> grasp, translation, rotation;
  std::string warm_start;
  bool json = false;
};

int run_check(const CheckFlags& flags) {
  const Scene scene = read_scene(flags.scene);
  const Grasp grasp = grasp_flag(flags.grasp);
  const Pose pose = pose_flags(flags.translation, flags.rotation);
  const ConfigurationSpec* branch = flags.warm_start == "start"  ? &scene.start
                                    : flags.warm_start == "goal" ? &scene.goal
                                                                 : nullptr;
  if (branch && !branch->control_points)
    throw InputError(scene.path, flags.warm_start + ".control_points", "",
                     "is needed by --warm-start " + flags.warm_start + " but the scene has none");
  const auto [shape, elastic] =
      solve_shape(scene.plate, grasp, branch ? &*branch->control_points : nullptr);
  const bool in_workspace = scene.workspace.contains(pose.translation);

  const CollisionWorld world(ObstacleAssembly::load(scene.obstacles));
  const PlateCollisionModel plate(
      triangulate_plate(BezierCurve(shape.control_points), scene.plate.width));
  const bool in_collision = world.in_collision(plate, pose);
  const double midsurface_clearance = world.clearance(plate, pose);
  const double ray_clearance = world.ray_clearance(plate, pose);
  // Clearance is between solids: the midsurface thickened by h/2 each side, less the mesh's
  // chordal error (docs/geometry.md).
  const double solid_offset = required_midsurface_distance(scene.plate, ValidityRules{});
  const double clearance = midsurface_clearance - solid_offset;
  const bool keeps_clearance = !in_collision && clearance >= scene.clearance;
  const bool valid = elastic.admissible && shape.stable && in_workspace && keeps_clearance;

  if (flags.json) {
    const nlohmann::json report = {
        {"grasp", grasp_to_json(grasp)},
        {"translation", {pose.translation.x(), pose.translation.y(), pose.translation.z()}},
        {"rotation", {pose.rotation.x(), pose.rotation.y(), pose.rotation.z()}},
        {"control_points", control_points_to_json(shape.control_points)},
        {"admissible", elastic.admissible},
        {"admissibility_reason", elastic.reason},
        {"stable", shape.stable},
        {"in_collision", in_collision},
        {"in_workspace", in_workspace},
        {"clearance", finite_or_null(clearance)},
        {"midsurface_clearance", finite_or_null(midsurface_clearance)},
        {"ray_clearance_upper_bound", finite_or_null(ray_clearance)},
        {"required_clearance", scene.clearance},
        {"valid", valid}};
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << std::setprecision(6) << "elastic      "
              << (elastic.admissible ? "admissible" : "NOT admissible: " + elastic.reason) << "\n"
              << "workspace    " << (in_workspace ? "inside" : "OUTSIDE") << "\n"
              << "collision    " << (in_collision ? "IN COLLISION" : "free") << "\n"
              << "clearance    " << clearance << " m between the plate's solid ("
              << scene.plate.thickness << " m thick) and the obstacles (required "
              << scene.clearance << " m); midsurface " << midsurface_clearance
              << " m exact, rays give at most " << ray_clearance << " m\n"
              << "verdict      " << (valid ? "valid" : "NOT valid") << "\n";
  }
  return valid ? exit_code::ok : exit_code::not_valid;
}

}  // namespace

void add_check_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<CheckFlags>();
  CLI::App* command = app.add_subcommand(
      "check",
      "Check one configuration of a scene: elastic limits, workspace, collision and "
      "clearance (exit 0 valid, 5 not valid, 2 bad input)");
  command->add_option("scene", flags->scene, "Scene file (fprm-scene JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--grasp", flags->grasp, "X1 X3 (m) THETA (rad)")->required()->expected(3);
  command->add_option("--translation", flags->translation, "x y z (m)")->required()->expected(3);
  command->add_option("--rotation", flags->rotation, "Rotation vector rx ry rz (rad)")
      ->required()
      ->expected(3);
  command
      ->add_option("--warm-start", flags->warm_start,
                   "Solve from the scene's start or goal control points (which equilibrium is "
                   "meant where a grasp has several), not the default start")
      ->check(CLI::IsMember({"start", "goal"}));
  command->add_flag("--json", flags->json, "Print one JSON object instead of a summary");
  command->callback([flags, &action] { action = [flags] { return run_check(*flags); }; });
}

}  // namespace fprm::cli
