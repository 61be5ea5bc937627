// fprm mesh: the triangulated plate at an equilibrium and pose (for CAD review), or a report of
// what obstacle meshes contain (--inspect).

#include <iomanip>
#include <iostream>
#include <memory>

#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "fprm/api/plate_mesh.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/mesh_file.hpp"
#include "fprm/io/output_file.hpp"
#include "fprm/io/plate_file.hpp"

namespace fprm::cli {

namespace {

struct MeshFlags {
  std::string plate_file;
  std::vector<double> grasp, translation{0, 0, 0}, rotation{0, 0, 0};
  bool solid = false;
  double chordal_tolerance = PlateMeshOptions{}.chordal_tolerance;
  std::string out;
  std::vector<std::string> inspect;
};

int write_plate_mesh(const MeshFlags& flags) {
  if (flags.plate_file.empty() || flags.grasp.empty() || flags.out.empty())
    throw InputError("", "--plate/--grasp/--out", "",
                     "meshing a plate needs --plate, --grasp and --out (or use --inspect)");
  const PlateSpec spec = read_plate_file(flags.plate_file);
  require_safe_output(flags.out, "--out", {flags.plate_file});
  const Grasp grasp = grasp_flag(flags.grasp);
  const Pose pose = pose_flags(flags.translation, flags.rotation);
  const SolvedShape shape = solve_shape(spec.plate, grasp);
  if (!shape.elastic.admissible)
    std::cerr << "fprm: warning: this shape is not admissible: " << shape.elastic.reason << "\n";

  PlateMeshOptions options;
  options.chordal_tolerance = flags.chordal_tolerance;
  options.solid = flags.solid;
  options.thickness = spec.plate.thickness;
  const TriangleMesh mesh = transformed(plate_mesh(spec.plate, shape, options), pose);
  write_mesh(flags.out, mesh);
  std::cout << "wrote " << mesh.faces.rows() << " triangles (" << (flags.solid ? "solid" : "sheet")
            << ", chordal tolerance " << options.chordal_tolerance << " m) to " << flags.out
            << "\n";
  return exit_code::ok;
}

int inspect_meshes(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    const ObstacleAssembly assembly = ObstacleAssembly::load({ObstaclePart{path, Pose{}}});
    const ObstaclePartInfo& info = assembly.parts().front();
    const Eigen::AlignedBox3d& box = info.bounds;
    std::cout << std::setprecision(6) << path << "\n"
              << "  vertices " << info.vertices << ", triangles " << info.triangles << "\n"
              << "  bounds [" << box.min().transpose() << "] .. [" << box.max().transpose()
              << "] m\n"
              << "  components " << info.components << " (" << info.closed_components
              << " closed: solids)\n"
              << "  " << (info.closed() ? "closed" : "open") << "; boundary edges "
              << info.boundary_edges << ", non-manifold edges " << info.non_manifold_edges
              << ", self-intersecting face pairs " << info.self_intersections << "\n";
    for (const std::string& warning : assembly.warnings())
      std::cout << "  warning: " << warning << "\n";
  }
  return exit_code::ok;
}

}  // namespace

void add_mesh_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<MeshFlags>();
  CLI::App* command = app.add_subcommand(
      "mesh",
      "Write the plate's triangulated surface at an equilibrium and pose (--out OFF/PLY), "
      "or report on obstacle meshes (--inspect)");
  command->add_option("--plate", flags->plate_file, "Plate JSON file, or a scene file");
  command->add_option("--grasp", flags->grasp, "X1 X3 (m) THETA (rad)")->expected(3);
  command->add_option("--translation", flags->translation, "x y z (m), default 0 0 0")->expected(3);
  command->add_option("--rotation", flags->rotation, "Rotation vector rx ry rz (rad), default 0")
      ->expected(3);
  command->add_flag("--solid", flags->solid,
                    "A closed solid of the plate's thickness, not a sheet");
  command->add_option("--chordal-tolerance", flags->chordal_tolerance,
                      "Largest mesh-to-surface distance, m (default 1e-4)");
  command->add_option("--out", flags->out, "Output mesh, .off or .ply");
  command->add_option("--inspect", flags->inspect, "Obstacle meshes to report on (OFF/PLY/OBJ/STL)")
      ->expected(1, -1)
      ->excludes("--plate");
  command->callback([flags, &action] {
    action = [flags] {
      return flags->inspect.empty() ? write_plate_mesh(*flags) : inspect_meshes(flags->inspect);
    };
  });
}

}  // namespace fprm::cli
