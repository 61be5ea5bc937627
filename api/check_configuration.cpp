#include "fprm/api/check_configuration.hpp"

#include "fprm/api/plate_mesh.hpp"
#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/planning/collision_validator.hpp"

namespace fprm {

ConfigurationCheck check_configuration(const Scene& scene, const Grasp& grasp, const Pose& pose,
                                       WarmStart warm_start) {
  const ConfigurationSpec* branch = warm_start == WarmStart::start  ? &scene.start
                                    : warm_start == WarmStart::goal ? &scene.goal
                                                                    : nullptr;
  if (branch && !branch->control_points) {
    const std::string name = warm_start == WarmStart::start ? "start" : "goal";
    throw InputError(scene.path, name + ".control_points", "",
                     "is needed by --warm-start " + name + " but the scene has none");
  }
  ConfigurationCheck result;
  result.grasp = grasp;
  result.pose = pose;
  const SolvedShape solved =
      solve_shape(scene.plate, grasp, branch ? &*branch->control_points : nullptr);
  result.shape = solved.equilibrium;
  result.elastic = solved.elastic;
  result.in_workspace = scene.workspace.contains(pose.translation);

  const CollisionWorld world(ObstacleAssembly::load(scene.obstacles));
  const PlateCollisionModel plate(plate_mesh(scene.plate, solved));
  result.in_collision = world.in_collision(plate, pose);
  result.midsurface_clearance = world.clearance(plate, pose);
  result.ray_clearance_upper_bound = world.ray_clearance(plate, pose);
  result.clearance =
      result.midsurface_clearance - required_midsurface_distance(scene.plate, ValidityRules{});
  result.required_clearance = scene.clearance;
  const bool keeps_clearance = !result.in_collision && result.clearance >= scene.clearance;
  result.valid =
      result.elastic.admissible && result.shape.stable && result.in_workspace && keeps_clearance;
  return result;
}

}  // namespace fprm
