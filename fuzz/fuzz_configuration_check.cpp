// What fprm check and fprm validate do with one configuration, on arbitrary numbers: the bytes
// are read as doubles (NaN, infinities and 1e300 included) for a grasp, a pose and control
// points, in the open test scene. Invariants, checked against the slow obvious answer:
//   - a pose outside the documented ranges (docs/input-limits.md) is a collision for every
//     collision query, never free space;
//   - a three-waypoint path start -> configuration -> goal that validate_path calls valid has
//     a configuration that is finite, in range, inside the workspace and, by the exact
//     clearance, at least the scene's clearance from the cube.
// Values a reader would refuse are not given to the solver (the readers bound them first).

#include <cmath>
#include <cstring>
#include <vector>

#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/geometry/pose_range.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/path_validator.hpp"
#include "fuzz/fuzz_input.hpp"

namespace {

using namespace fprm;

struct World {
  Scene scene = read_scene(fuzz::open_scene());
  CollisionWorld world{ObstacleAssembly::load(scene.obstacles)};
  CollisionValidator validator{scene.plate, world,
                               ValidityRules{scene.workspace, scene.clearance, {}}};
  EquilibriumSolver solver{scene.plate};
  PathRules rules{parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace)
                      .options.resolution};
  Configuration end(const ConfigurationSpec& spec) const {
    return {spec.grasp, spec.pose, solver.solve(spec.grasp).control_points};
  }
  Configuration start = end(scene.start), goal = end(scene.goal);
};

/// The next double of the input (0 once it is used up).
class Numbers {
 public:
  Numbers(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  double next() {
    double value = 0.0;
    if (used_ + sizeof value <= size_) std::memcpy(&value, data_ + used_, sizeof value);
    used_ += sizeof value;
    return value;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, used_ = 0;
};

bool in_reader_range(const Configuration& c) {
  const double coordinates =
      std::max({std::abs(c.grasp.x1), std::abs(c.grasp.x3), c.shape.cwiseAbs().maxCoeff()});
  return pose_in_range(c.pose) && std::abs(c.grasp.theta) <= limits::kMaxAngle &&
         c.shape.allFinite() && coordinates <= limits::kMaxCoordinate;
}

void require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const World world;
  Numbers numbers(data, size);
  Configuration c;
  c.grasp = Grasp{numbers.next(), numbers.next(), numbers.next()};
  c.pose.translation = {numbers.next(), numbers.next(), numbers.next()};
  c.pose.rotation = {numbers.next(), numbers.next(), numbers.next()};
  c.shape = world.start.shape;
  for (Eigen::Index i = 0; i < c.shape.cols(); ++i) {
    if (size < 8 * (9 + 2 * static_cast<std::size_t>(i) + 2)) break;
    c.shape.col(i) << numbers.next(), numbers.next();
  }

  // The collision queries take any pose and any plate.
  const PlateCollisionModel plate(
      triangulate_plate(BezierCurve(world.start.shape), world.scene.plate.width));
  if (!pose_in_range(c.pose)) {
    require(world.world.in_collision(plate, c.pose));
    require(world.world.clearance(plate, c.pose) == 0.0);
    require(world.world.closer_than(plate, c.pose, world.scene.clearance));
  }
  world.world.ray_clearance(plate, c.pose);

  // Validation sees what the readers accept.
  if (!in_reader_range(c)) return 0;
  const PathReport report = validate_path({world.start, c, world.goal}, world.start, world.goal,
                                          world.solver, world.validator, world.rules);
  if (report.valid()) {
    const PlateCollisionModel model(
        triangulate_plate(BezierCurve(c.shape), world.scene.plate.width));
    require(mesh_in_range(model.mesh()));
    require(world.scene.workspace.contains(c.pose.translation));
    require(world.world.clearance(model, c.pose) >= world.scene.clearance);
    require(std::isfinite(report.largest_step) && report.largest_step <= world.rules.resolution);
  }
  return 0;
}
