#include "fprm/api/scene_setup.hpp"

namespace fprm {

namespace {

Configuration configuration(const ConfigurationSpec& spec) {
  return Configuration{spec.grasp, spec.pose, spec.control_points.value_or(ControlPoints())};
}

}  // namespace

SceneSetup::SceneSetup(const Scene& scene)
    : world(ObstacleAssembly::load(scene.obstacles)),
      validator(scene.plate, world, ValidityRules{scene.workspace, scene.clearance, {}}),
      start(configuration(scene.start)),
      goal(configuration(scene.goal)) {}

}  // namespace fprm
