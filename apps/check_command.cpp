// fprm check: is one configuration of a scene's plate valid — within the elastic limits, inside
// the workspace, and free of the obstacles by the scene's clearance — and how far it stays.

#include <iomanip>
#include <iostream>
#include <memory>

#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "fprm/api/check_configuration.hpp"
#include "fprm/io/equilibrium_json.hpp"
#include "fprm/io/scene_file.hpp"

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
  const WarmStart warm_start = flags.warm_start == "start"  ? WarmStart::start
                               : flags.warm_start == "goal" ? WarmStart::goal
                                                            : WarmStart::none;
  const ConfigurationCheck c = check_configuration(scene, grasp, pose, warm_start);
  const ControlPoints& shape = c.shape.control_points;
  if (flags.json) {
    const nlohmann::json report = {
        {"grasp", grasp_to_json(grasp)},
        {"translation", {pose.translation.x(), pose.translation.y(), pose.translation.z()}},
        {"rotation", {pose.rotation.x(), pose.rotation.y(), pose.rotation.z()}},
        {"control_points", control_points_to_json(shape)},
        {"admissible", c.elastic.admissible},
        {"admissibility_reason", c.elastic.reason},
        {"stable", c.shape.stable},
        {"in_collision", c.in_collision},
        {"in_workspace", c.in_workspace},
        {"clearance", finite_or_null(c.clearance)},
        {"midsurface_clearance", finite_or_null(c.midsurface_clearance)},
        {"ray_clearance_upper_bound", finite_or_null(c.ray_clearance_upper_bound)},
        {"required_clearance", c.required_clearance},
        {"valid", c.valid}};
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << std::setprecision(6) << "elastic      "
              << (c.elastic.admissible ? "admissible" : "NOT admissible: " + c.elastic.reason)
              << "\n"
              << "workspace    " << (c.in_workspace ? "inside" : "OUTSIDE") << "\n"
              << "collision    " << (c.in_collision ? "IN COLLISION" : "free") << "\n"
              << "clearance    " << c.clearance << " m between the plate's solid ("
              << scene.plate.thickness << " m thick) and the obstacles (required "
              << c.required_clearance << " m); midsurface " << c.midsurface_clearance
              << " m exact, rays give at most " << c.ray_clearance_upper_bound << " m\n"
              << "verdict      " << (c.valid ? "valid" : "NOT valid") << "\n";
  }
  return c.valid ? exit_code::ok : exit_code::not_valid;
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
