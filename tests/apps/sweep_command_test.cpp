// fprm sweep as a user runs it: the swept volume of a hand-made path (a flat plate lifted, whose
// sweep is a box) and of a planned path is closed, contains the plate at every waypoint grown by
// the certified margin, has a plausible volume, opens in assimp; frames; bad input leaves no file.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>

#include "fprm/geometry/mesh_reader.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/path_file.hpp"
#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

constexpr double kLength = 0.5, kWidth = 0.06, kThickness = 0.0005;

// The flat plate (its straight shape is the equilibrium of grasp (L, 0, 0)) lifted along x3 by
// `height` in `steps` equal steps.
std::string lifted_path(double height, int steps, const std::string& name) {
  nlohmann::json control_points = nlohmann::json::array();
  for (int i = 0; i < 8; ++i) control_points.push_back({kLength * i / 7, 0.0, 0.0});
  nlohmann::json waypoints = nlohmann::json::array();
  for (int k = 0; k <= steps; ++k)
    waypoints.push_back({{"grasp", {kLength, 0, 0}},
                         {"translation", {0, 0, height * k / steps}},
                         {"rotation", {0, 0, 0}},
                         {"control_points", control_points}});
  const nlohmann::json path = {{"format", "fprm-path"},
                               {"version", 1},
                               {"plate",
                                {{"length", kLength},
                                 {"width", kWidth},
                                 {"thickness", kThickness},
                                 {"control_points", 8},
                                 {"material", "spring_steel"}}},
                               {"waypoints", waypoints},
                               {"stats", nlohmann::json::object()}};
  return test::temp_file(name, path.dump());
}

// Winding number of a closed mesh around p (Van Oosterom and Strackee's solid angle per face):
// 1 inside an outward mesh, 0 outside. An obvious, slow test independent of fprm and CGAL.
double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double total = 0.0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0)).transpose() - p;
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1)).transpose() - p;
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2)).transpose() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2 * std::atan2(a.dot(b.cross(c)),
                            la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total / (4 * std::numbers::pi);
}

long assimp_faces(const std::string& path) {
  const std::string report = (fs::temp_directory_path() / "fprm_sweep_assimp.txt").string();
  const std::string command = std::string(FPRM_ASSIMP) + " info " + path + " >" + report + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0);
  std::smatch match;
  const std::string text = test::slurp(report);
  if (!std::regex_search(text, match, std::regex(R"(Faces:\s+(\d+))"))) return -1;
  return std::stol(match[1]);
}

TEST(SweepCommand, LiftedFlatPlateSweepsABoxGrownByTheCertifiedMargin) {
  const std::string scene = test::open_scene();
  const double height = 0.04, offset = 0.002;
  const std::string path = lifted_path(height, 10, "sweep_lifted.json");  // 4 mm steps
  const std::string out = (fs::temp_directory_path() / "fprm_sweep_lifted.ply").string();
  const fs::path frames = fs::temp_directory_path() / "fprm_sweep_frames";
  fs::remove(out);
  fs::remove_all(frames);
  const auto run = test::run_fprm("sweep " + scene + " " + path + " --out " + out + " --offset " +
                                  std::to_string(offset) + " --frames " + frames.string() +
                                  " --frame-count 3 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  const double margin = report["margin"], wrap_offset = report["offset"];
  // offset + h/2 + T/2 + resolution/10 (plate_sweep_margin, sheets meshed to r/10), T the
  // largest speed bound of the path's steps, at most the 5 mm resolution for this lift.
  EXPECT_LE(report["required_margin"].get<double>(),
            offset + kThickness / 2 + 0.0025 + 0.0005 + 1e-12);
  EXPECT_GT(report["required_margin"].get<double>(), offset + kThickness / 2 + 0.0005);
  EXPECT_GE(margin, report["required_margin"].get<double>());

  const TriangleMesh swept = read_mesh(out);
  EXPECT_TRUE(is_closed(swept));
  EXPECT_EQ(swept.faces.rows(), report["triangles"].get<long>());
  EXPECT_EQ(assimp_faces(out), report["triangles"].get<long>());
  const double volume = enclosed_volume(swept);
  EXPECT_NEAR(volume, report["volume"].get<double>(), 1e-9);
  // Every point within `margin` of a sheet is inside, so the slab L x W x (H + 2 margin) is; the
  // wrap's vertices lie on the offset surface, so it is inside the box grown by the offset.
  EXPECT_GE(volume, kLength * kWidth * (height + 2 * margin));
  const double grow = 2 * 1.01 * wrap_offset;
  EXPECT_LE(volume, (kLength + grow) * (kWidth + grow) * (height + grow));

  // The thick plate's corners at every waypoint and at every instant between (any height),
  // pushed out by `offset` (--offset grows the volume by it) in x1, x2 and x3.
  const double reach = 0.999 * offset;
  for (double z = 0; z <= height + 1e-12; z += height / 40)
    for (double x : {0.0, kLength})
      for (double y : {-kWidth / 2, kWidth / 2})
        for (double side : {-1.0, 1.0}) {
          const Eigen::Vector3d corner(x, y, z + side * kThickness / 2);
          const Eigen::Vector3d out_dir(x > 0 ? 1 : -1, y > 0 ? 1 : -1, side);
          for (int axis = 0; axis < 3; ++axis) {
            Eigen::Vector3d q = corner;
            q[axis] += reach * out_dir[axis];
            EXPECT_NEAR(winding_number(swept, q), 1.0, 1e-6) << q.transpose();
          }
        }
  // Far outside: 0.
  EXPECT_NEAR(winding_number(swept, Eigen::Vector3d(0.25, 0, height + 3 * wrap_offset)), 0.0, 1e-6);

  // Three frames: start, middle, goal, as solid plates of the plate's thickness.
  for (int k = 0; k < 3; ++k) {
    const fs::path frame = frames / ("frame_00" + std::to_string(k) + ".ply");
    ASSERT_TRUE(fs::exists(frame)) << frame;
    const TriangleMesh plate = read_mesh(frame.string());
    EXPECT_TRUE(is_closed(plate));
    const Eigen::AlignedBox3d box = bounds(plate);
    EXPECT_NEAR(box.center().z(), height * k / 2, 1e-9);
    EXPECT_NEAR(box.sizes().z(), kThickness, 1e-9);
    EXPECT_NEAR(box.sizes().x(), kLength, 1e-9);
  }
  EXPECT_FALSE(fs::exists(frames / "frame_003.ply"));
}

TEST(SweepCommand, PlannedPathSweepContainsEveryWaypointPlate) {
  const std::string scene = test::open_scene();
  const std::string path = (fs::temp_directory_path() / "fprm_sweep_planned.json").string();
  ASSERT_EQ(test::run_fprm("plan " + scene + " --out " + path + " --quiet").exit_code, 0);
  const std::string out = (fs::temp_directory_path() / "fprm_sweep_planned.off").string();
  const auto run =
      test::run_fprm("sweep " + scene + " " + path + " --out " + out + " --offset 0.003 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  const TriangleMesh swept = read_mesh(out);
  EXPECT_TRUE(is_closed(swept));
  EXPECT_GT(enclosed_volume(swept), 0.0);
  EXPECT_EQ(assimp_faces(out), report["triangles"].get<long>());
  const PathFile planned = read_path_file(path);
  EXPECT_EQ(report["waypoints"].get<std::size_t>(), planned.waypoints.size());
  // Every vertex of every waypoint's plate (meshed independently of the sweep's sheets).
  PlateMeshOptions options;
  options.chordal_tolerance = 5e-4;
  options.width_segments = 1;
  for (const Configuration& c : planned.waypoints) {
    const TriangleMesh plate =
        transformed(triangulate_plate(BezierCurve(c.shape), kWidth, options), c.pose);
    for (Eigen::Index i = 0; i < plate.vertices.rows(); ++i)
      ASSERT_NEAR(winding_number(swept, plate.vertices.row(i).transpose()), 1.0, 1e-6);
  }
}

TEST(SweepCommand, BadInputExitsTwoAndLeavesNoFile) {
  const std::string scene = test::open_scene();
  const std::string path = lifted_path(0.01, 2, "sweep_small.json");
  const std::string far = lifted_path(0.05, 2, "sweep_far.json");  // 25 mm steps > 5 mm
  const fs::path out = fs::temp_directory_path() / "fprm_sweep_bad.ply";
  const fs::path frames = fs::temp_directory_path() / "fprm_sweep_bad_frames";
  for (const std::string& arguments :
       {path + " --out " + out.string() + " --offset -1",
        path + " --out " + out.string() + " --offset nan",
        path + " --out " + out.string() + " --alpha -0.01",
        path + " --out " + (fs::temp_directory_path() / "fprm_sweep_bad.stl").string(),
        path + " --out " + out.string() + " --frames " + frames.string() + " --frame-count 1",
        far + " --out " + out.string(), std::string("missing.json --out ") + out.string()}) {
    fs::remove(out);
    fs::remove_all(frames);
    const auto run = test::run_fprm("sweep " + scene + " " + arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.err;
    EXPECT_NE(run.err.find("fprm:"), std::string::npos) << arguments;
    EXPECT_FALSE(fs::exists(out)) << arguments;
    EXPECT_FALSE(fs::exists(frames)) << arguments;
  }
  const auto far_run = test::run_fprm("sweep " + scene + " " + far + " --out " + out.string());
  EXPECT_NE(far_run.err.find("waypoints[1]"), std::string::npos) << far_run.err;
}

}  // namespace
}  // namespace fprm
