#include "fprm/api/scene_setup.hpp"

#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

// The scene's control points are a Bézier warm start; an elastica plate takes its midline,
// sampled at four points per control point, as its warm start instead.
Configuration configuration(const Plate& plate, const ConfigurationSpec& spec) {
  ControlPoints shape = spec.control_points.value_or(ControlPoints());
  if (shapes_are_polylines(plate) && shape.cols() > 0)
    shape = BezierCurve(shape).sample(4 * static_cast<int>(shape.cols()));
  return Configuration{spec.grasp, spec.pose, shape};
}

}  // namespace

SceneSetup::SceneSetup(const Scene& scene)
    : world(ObstacleAssembly::load(scene.obstacles)),
      validator(scene.plate, world, ValidityRules{scene.workspace, scene.clearance, {}}),
      start(configuration(scene.plate, scene.start)),
      goal(configuration(scene.plate, scene.goal)) {}

}  // namespace fprm
