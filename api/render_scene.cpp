#include "fprm/api/render_scene.hpp"

#include <stdexcept>

#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/bezier_only.hpp"
#include "fprm/io/render_camera.hpp"
#include "fprm/io/render_frames.hpp"
#include "fprm/io/scene_renderer.hpp"
#include "fprm/mechanics/equilibrium.hpp"

namespace fprm {

namespace {

// One picture per frame: more than a thousand is a typo, not an animation.
constexpr int kMaxFrames = 1000;

struct Snapshot {
  Pose pose;
  ControlPoints shape;
};

Snapshot solved(const EquilibriumSolver& solver, const ConfigurationSpec& spec,
                const std::string& name) {
  const Equilibrium equilibrium = spec.control_points
                                      ? solver.solve(spec.grasp, *spec.control_points)
                                      : solver.solve(spec.grasp);
  if (!equilibrium.converged)
    throw std::runtime_error("the equilibrium solver did not converge at the " + name);
  return {spec.pose, equilibrium.control_points};
}

}  // namespace

void check_render_request(const RenderRequest& request) {
  require_count("width", request.width, 1, kMaxImageSide);
  require_count("height", request.height, 1, kMaxImageSide);
  require_count("frames", request.frames, 0, kMaxFrames);
}

Rendering render_scene(const Scene& scene, const PathFile* path, const RenderRequest& request) {
  check_render_request(request);
  require_bezier_model(scene.plate, scene.path, "plate.model", "fprm render");
  if (path) require_bezier_model(path->plate, "", "plate.model", "fprm render");
  double width = scene.plate.width;
  std::vector<Snapshot> snapshots;
  if (path) {
    width = path->plate.width;
    for (std::size_t index : frame_indices(path->waypoints.size(), request.frames))
      snapshots.push_back({path->waypoints[index].pose, path->waypoints[index].shape});
  } else {
    const EquilibriumSolver solver(scene.plate);
    snapshots = {solved(solver, scene.start, "start"), solved(solver, scene.goal, "goal")};
  }

  std::vector<ColouredMesh> plates;
  Eigen::Index vertex_count = 0;
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    const double s = snapshots.size() == 1 ? 0.0 : double(i) / double(snapshots.size() - 1);
    plates.push_back(
        {transformed(triangulate_plate(BezierCurve(snapshots[i].shape), width), snapshots[i].pose),
         path_colour(s)});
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
