// The plate's "model" key as a user meets it: solve, mesh and check follow the exact elastica
// when it says "elastica" (checked against the elliptic-integral buckle, which the locking
// 8-point Bézier model misses by millimetres), and plan (f-PRM, OMPL, saved roadmaps), validate,
// sweep and render its paths.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fprm/geometry/mesh_reader.hpp"
#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

using nlohmann::json;

constexpr double kLength = 0.5;
// The clamped buckle of modulus k (sin(theta/2) = k sn(lambda s), lambda L = 4 K(k)): its far
// edge at x1 = L (2 E(k) / K(k) - 1) and its top k L / K(k) above the x1 axis.
constexpr double kModulus = 0.5;
const double kBuckleX1 =
    kLength * (2.0 * std::comp_ellint_2(kModulus) / std::comp_ellint_1(kModulus) - 1.0);
const double kBuckleHeight = kModulus * kLength / std::comp_ellint_1(kModulus);

// The belt with the paper's 8 control points, which lock: the Bézier buckle is mm off.
json plate_object(const std::string& model) {
  json plate = json::parse(R"({"length": 0.5, "width": 0.06, "thickness": 0.0005,
                               "control_points": 8, "material": "spring_steel"})");
  if (!model.empty()) plate["model"] = model;
  return plate;
}

std::string plate_file(const std::string& model) {
  return test::temp_file("plate_" + model + ".json", plate_object(model).dump());
}

// The open test scene with this plate.
std::string scene_file(const std::string& model) {
  json scene = json::parse(test::slurp(test::open_scene()));
  scene["plate"] = plate_object(model);
  scene["obstacles"][0]["mesh"] = std::string(FPRM_TEST_DATA_DIR) + "/open_scene/cube.off";
  return test::temp_file("scene_" + model + ".json", scene.dump());
}

std::string text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string buckle_grasp() { return text(kBuckleX1) + " 0 0"; }

TEST(PlateModel, SolveFollowsTheExactElastica) {
  const auto run = test::run_fprm("solve --plate " + plate_file("elastica") + " --grasp " +
                                  buckle_grasp() + " --samples 201 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = json::parse(run.out);
  EXPECT_EQ(result["model"]["name"], "elastica");
  EXPECT_EQ(result["stretching_energy"].get<double>(), 0.0);
  EXPECT_TRUE(result["stable"].get<bool>());
  EXPECT_EQ(result["conjugate_points"].get<int>(), 0);
  EXPECT_EQ(result["curve"].size(), 201u);
  EXPECT_NEAR(result["curve"][100][2].get<double>(), kBuckleHeight, 1e-6 * kLength);
  EXPECT_NEAR(result["curve"][200][0].get<double>(), kBuckleX1, 1e-9);
  EXPECT_EQ(result["control_points"].size(), 8u);
  for (const char* flag : {"--method cg", "--quadrature simpson", "--max-iterations 5"}) {
    const auto refused = test::run_fprm("solve --plate " + plate_file("elastica") + " --grasp " +
                                        buckle_grasp() + " " + flag);
    EXPECT_EQ(refused.exit_code, 2) << flag;
    EXPECT_NE(refused.err.find("bezier model only"), std::string::npos) << refused.err;
  }
}

// No inextensible plate reaches edges further apart than L: solve finds no equilibrium (its
// control points are then the Bézier model's start, not a fit of a failed trace), mesh has
// nothing to mesh.
TEST(PlateModel, UnreachableGraspHasNoElasticaEquilibrium) {
  const auto solved =
      test::run_fprm("solve --plate " + plate_file("elastica") + " --grasp 0.6 0 0 --json");
  EXPECT_EQ(solved.exit_code, 6) << solved.err;
  const json result = json::parse(solved.out);
  EXPECT_FALSE(result["admissible"].get<bool>());
  for (const json& point : result["control_points"])
    EXPECT_LE(std::abs(point[0].get<double>()), 0.6 + 1e-12) << point;
  const auto meshed =
      test::run_fprm("mesh --plate " + plate_file("elastica") + " --grasp 0.6 0 0 --out " +
                     test::temp_file("unreachable.off", ""));
  EXPECT_EQ(meshed.exit_code, 2);
  EXPECT_NE(meshed.err.find("grasp"), std::string::npos) << meshed.err;
}

// The mesh is within the chordal tolerance of the elastica: its highest vertex is the buckle's
// top, less at most the tolerance.
TEST(PlateModel, MeshIsTheElasticasSurface) {
  const std::string out = test::temp_file("elastica_plate.off", "");
  const auto run = test::run_fprm("mesh --plate " + plate_file("elastica") + " --grasp " +
                                  buckle_grasp() + " --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const TriangleMesh mesh = read_mesh(out);
  EXPECT_LE(mesh.vertices.col(2).maxCoeff(), kBuckleHeight + 1e-6 * kLength);
  EXPECT_GE(mesh.vertices.col(2).maxCoeff(), kBuckleHeight - 1e-4);
  EXPECT_NEAR(mesh.vertices.col(0).maxCoeff(), kBuckleX1, 1e-9);
  EXPECT_LT(mesh.faces.rows(), 1000);
}

// Under the cube, 1 cm below its bottom face: the clearance is the elastica's.
TEST(PlateModel, CheckMeasuresTheElasticasClearance) {
  const std::string translation =
      text(0.22 - kBuckleX1 / 2) + " 0.12 " + text(-0.01 - kBuckleHeight);
  const auto run = test::run_fprm("check " + scene_file("elastica") + " --grasp " + buckle_grasp() +
                                  " --translation " + translation + " --rotation 0 0 0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = json::parse(run.out);
  EXPECT_TRUE(result["valid"].get<bool>());
  EXPECT_NEAR(result["midsurface_clearance"].get<double>(), 0.01, 1e-4);
}

// Without a path, render draws the scene's start and goal solved in the plate's model.
TEST(PlateModel, RenderDrawsTheElasticasStartAndGoal) {
  const std::string picture = test::temp_file("plate_model_scene.png", "");
  const auto run =
      test::run_fprm("render " + scene_file("elastica") + " --size 64x48 --out " + picture);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_GT(std::filesystem::file_size(picture), 100u);
}

TEST(PlateModel, UnknownModelIsBadInputNamingTheKey) {
  const auto run =
      test::run_fprm("solve --plate " + plate_file("rod") + " --grasp " + buckle_grasp());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("model"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("rod"), std::string::npos) << run.err;
}

// The elastica's path: planned, written with each waypoint's midline and start wrench,
// validated by shooting each again, swept and drawn; a midline moved off its equilibrium is not
// valid.
TEST(PlateModel, PlanValidateSweepAndRenderFollowTheElastica) {
  const std::string scene = scene_file("elastica");
  const std::string path = test::temp_file("plate_model_path.json", "");
  const auto planned = test::run_fprm("plan " + scene + " --quiet --max-time 30 --out " + path);
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const json written = json::parse(test::slurp(path));
  const json& first = written["waypoints"][0];
  EXPECT_EQ(first["control_points"].size(), 8u);
  EXPECT_EQ(first["elastica"]["midline"].size(), 129u);
  EXPECT_TRUE(first["elastica"]["force"].is_array());

  const auto validated = test::run_fprm("validate " + scene + " " + path);
  EXPECT_EQ(validated.exit_code, 0) << validated.out << validated.err;
  const std::string swept = test::temp_file("plate_model_swept.off", "");
  EXPECT_EQ(test::run_fprm("sweep " + scene + " " + path + " --out " + swept).exit_code, 0);
  EXPECT_GT(read_mesh(swept).faces.rows(), 0);
  const std::string picture = test::temp_file("plate_model_path.png", "");
  EXPECT_EQ(test::run_fprm("render " + scene + " --path " + path + " --size 64x48 --out " + picture)
                .exit_code,
            0);

  json moved = written;
  const std::size_t middle = moved["waypoints"].size() / 2;
  moved["waypoints"][middle]["elastica"]["midline"][64][2] =
      moved["waypoints"][middle]["elastica"]["midline"][64][2].get<double>() + 0.002;
  const std::string moved_path = test::temp_file("plate_model_moved.json", moved.dump());
  const auto refused = test::run_fprm("validate " + scene + " " + moved_path);
  EXPECT_EQ(refused.exit_code, 5) << refused.out;
  EXPECT_NE(refused.out.find("not an equilibrium"), std::string::npos) << refused.out;
}

// The OMPL planners plan the elastica too (fprm bench runs them beside f-PRM, every path
// validated), and a saved roadmap is planned on again: its nodes' start wrenches come back with
// it, so the path through them validates.
TEST(PlateModel, OmplAndSavedRoadmapsPlanTheElastica) {
  const std::string scene = scene_file("elastica");
  const auto benched = test::run_fprm(
      "bench " + scene + " --runs 1 --max-time 20 --planners fprm,ompl:RRTConnect --out " +
      test::temp_file("plate_model_bench.log", ""));
  EXPECT_EQ(benched.exit_code, 0) << benched.err;
  EXPECT_NE(benched.out.find(",fprm,1,1,1,"), std::string::npos) << benched.out;
  EXPECT_NE(benched.out.find(",ompl:RRTConnect,1,1,1,"), std::string::npos) << benched.out;
  const std::string roadmap = test::temp_file("plate_model_roadmap.json", "");
  std::filesystem::remove(roadmap);
  const std::string path = test::temp_file("plate_model_roadmap_path.json", "");
  for (int run = 0; run < 2; ++run) {
    const auto planned =
        test::run_fprm("plan " + scene + " --quiet --roadmap " + roadmap + " --out " + path);
    ASSERT_EQ(planned.exit_code, 0) << planned.err;
  }
  const json saved = json::parse(test::slurp(roadmap));
  EXPECT_TRUE(saved["nodes"][0]["elastica_start"].is_array());
  const auto validated = test::run_fprm("validate " + scene + " " + path);
  EXPECT_EQ(validated.exit_code, 0) << validated.out;
}

}  // namespace
}  // namespace fprm
