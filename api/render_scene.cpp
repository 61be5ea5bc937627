#include "fprm/api/render_scene.hpp"

#include <stdexcept>

#include "fprm/api/plate_mesh.hpp"
#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/render_camera.hpp"
#include "fprm/io/render_frames.hpp"
#include "fprm/io/scene_renderer.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

// One picture per frame: more than a thousand is a typo, not an animation.
constexpr int kMaxFrames = 1000;

// A drawn plate: its plate-frame mesh and where it is.
struct Snapshot {
  Pose pose;
  TriangleMesh mesh;
};

// The scene's start or goal solved in the plate's model.
Snapshot solved(const Plate& plate, const ConfigurationSpec& spec, const std::string& name) {
  const SolvedShape shape =
      solve_model_shape(plate, spec.grasp, spec.control_points ? &*spec.control_points : nullptr);
  if (!shape.equilibrium.converged)
    throw std::runtime_error("the equilibrium solver did not converge at the " + name);
  return {spec.pose, plate_mesh(plate, shape)};
}

}  // namespace

void check_render_request(const RenderRequest& request) {
  require_count("width", request.width, 1, kMaxImageSide);
  require_count("height", request.height, 1, kMaxImageSide);
  require_count("frames", request.frames, 0, kMaxFrames);
}

Rendering render_scene(const Scene& scene, const PathFile* path, const RenderRequest& request) {
  check_render_request(request);
  std::vector<Snapshot> snapshots;
  if (path) {
    for (std::size_t index : frame_indices(path->waypoints.size(), request.frames)) {
      const Configuration& waypoint = path->waypoints[index];
      snapshots.push_back(
          {waypoint.pose, shape_mesh(path->plate, waypoint.shape, PlateMeshOptions{})});
    }
  } else {
    snapshots = {solved(scene.plate, scene.start, "start"),
                 solved(scene.plate, scene.goal, "goal")};
  }

  std::vector<ColouredMesh> plates;
  Eigen::Index vertex_count = 0;
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    const double s = snapshots.size() == 1 ? 0.0 : double(i) / double(snapshots.size() - 1);
    plates.push_back({transformed(snapshots[i].mesh, snapshots[i].pose), path_colour(s)});
    vertex_count += plates.back().mesh.vertices.rows();
  }
  // The camera frames every vertex of every drawn plate: the plate's motion, not the assembly.
  Eigen::Matrix3Xd motion(3, vertex_count);
  Eigen::Index column = 0;
  for (const ColouredMesh& plate : plates) {
    motion.middleCols(column, plate.mesh.vertices.rows()) = plate.mesh.vertices.transpose();
    column += plate.mesh.vertices.rows();
  }
  const Camera camera = frame_camera(motion, double(request.width) / request.height);
  const SceneRenderer renderer(ObstacleAssembly::load(scene.obstacles).mesh());

  Rendering rendering;
  rendering.plates = plates.size();
  if (request.each_frame)
    for (const ColouredMesh& plate : plates)
      rendering.frames.push_back(renderer.render({plate}, camera, request.width, request.height));
  rendering.picture = renderer.render(plates, camera, request.width, request.height);
  return rendering;
}

}  // namespace fprm
