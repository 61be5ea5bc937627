#include "fprm/api/scene_setup.hpp"

#include "fprm/io/bezier_only.hpp"

namespace fprm {

namespace {

const Scene& bezier_scene(const Scene& scene) {
  require_bezier_model(scene.plate, scene.path, "plate.model", "planning and path validation");
  return scene;
}

Configuration configuration(const ConfigurationSpec& spec) {
  return Configuration{spec.grasp, spec.pose, spec.control_points.value_or(ControlPoints())};
}

}  // namespace

SceneSetup::SceneSetup(const Scene& scene)
    : world(ObstacleAssembly::load(bezier_scene(scene).obstacles)),
      validator(scene.plate, world, ValidityRules{scene.workspace, scene.clearance, {}}),
      start(configuration(scene.start)),
      goal(configuration(scene.goal)) {}

}  // namespace fprm
