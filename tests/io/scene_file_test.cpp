#include "fprm/io/scene_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "fprm/geometry/input_error.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A scratch directory with one tiny mesh, removed at the end of each test.
class SceneFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fprm_scene_file_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_ / "parts");
    std::ofstream(dir_ / "parts" / "wall.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const json& document, const std::string& name = "scene.json") const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << document.dump(2);
    return path;
  }

  std::string write_text(const std::string& text) const {
    const std::string path = (dir_ / "scene.json").string();
    std::ofstream(path) << text;
    return path;
  }

  // A valid scene exercising every key; a 6-point plate so control points are short to write.
  static json good_scene() {
    return json::parse(R"({
      "format": "fprm-scene", "version": 1,
      "plate": {"length": 0.5, "width": 0.06, "thickness": 0.0005, "control_points": 6,
                "material": "spring_steel"},
      "obstacles": [{"mesh": "parts/wall.off"},
                    {"mesh": "parts/wall.off",
                     "transform": {"translation": [0, 0, 0.1], "rotation": [0, 0, 1.5]}}],
      "workspace": {"min": [-1, -2, -3], "max": [1, 2, 3]},
      "clearance": 0.002,
      "start": {"grasp": [0.5, 0.0, 0.0], "translation": [-0.8, 0, 0.2], "rotation": [0, 0, 0]},
      "goal": {"grasp": [0.3, 0.1, 1.0], "translation": [0.1, 0, 0.05], "rotation": [0, 0.5, 0],
               "control_points": [[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0.05], [0.25, 0, 0.1],
                                  [0.245969769413186, 0, 0.015852901519210], [0.3, 0, 0.1]]},
      "planner": {"seed": 7, "max_time": 30, "resolution": 0.004}
    })");
  }

  fs::path dir_;
};

TEST_F(SceneFileTest, GoodSceneReadsBackEveryValue) {
  const std::string path = write(good_scene());
  const Scene scene = read_scene(path);
  EXPECT_EQ(scene.path, path);
  EXPECT_DOUBLE_EQ(scene.plate.length, 0.5);
  EXPECT_DOUBLE_EQ(scene.plate.width, 0.06);
  EXPECT_DOUBLE_EQ(scene.plate.thickness, 0.0005);
  EXPECT_EQ(scene.plate.control_points, 6);
  EXPECT_TRUE(scene.control_points_given);
  EXPECT_EQ(scene.plate.material.name, "spring_steel");

  ASSERT_EQ(scene.obstacles.size(), 2u);
  // Mesh paths are resolved against the scene file's directory.
  EXPECT_TRUE(fs::equivalent(scene.obstacles[0].path, dir_ / "parts" / "wall.off"));
  EXPECT_TRUE(test::near(scene.obstacles[0].pose.translation, Eigen::Vector3d::Zero(), 0.0));
  EXPECT_TRUE(test::near(scene.obstacles[1].pose.translation, Eigen::Vector3d(0, 0, 0.1), 0.0));
  EXPECT_TRUE(test::near(scene.obstacles[1].pose.rotation, Eigen::Vector3d(0, 0, 1.5), 0.0));

  EXPECT_TRUE(test::near(scene.workspace.min(), Eigen::Vector3d(-1, -2, -3), 0.0));
  EXPECT_TRUE(test::near(scene.workspace.max(), Eigen::Vector3d(1, 2, 3), 0.0));
  EXPECT_DOUBLE_EQ(scene.clearance, 0.002);

  EXPECT_DOUBLE_EQ(scene.start.grasp.x1, 0.5);
  EXPECT_DOUBLE_EQ(scene.start.grasp.x3, 0.0);
  EXPECT_DOUBLE_EQ(scene.start.grasp.theta, 0.0);
  EXPECT_TRUE(test::near(scene.start.pose.translation, Eigen::Vector3d(-0.8, 0, 0.2), 0.0));
  EXPECT_FALSE(scene.start.control_points.has_value());

  EXPECT_DOUBLE_EQ(scene.goal.grasp.x1, 0.3);
  EXPECT_DOUBLE_EQ(scene.goal.grasp.x3, 0.1);
  EXPECT_DOUBLE_EQ(scene.goal.grasp.theta, 1.0);
  EXPECT_TRUE(test::near(scene.goal.pose.rotation, Eigen::Vector3d(0, 0.5, 0), 0.0));
  ASSERT_TRUE(scene.goal.control_points.has_value());
  ASSERT_EQ(scene.goal.control_points->cols(), 6);
  EXPECT_TRUE(test::near(Eigen::Vector2d(scene.goal.control_points->col(3)),
                         Eigen::Vector2d(0.25, 0.1), 0.0));

  EXPECT_EQ(scene.planner, json::parse(R"({"seed": 7, "max_time": 30, "resolution": 0.004})"));
}

TEST_F(SceneFileTest, OptionalKeysTakeTheirDefaults) {
  json document = good_scene();
  document.erase("clearance");
  document.erase("planner");
  document["plate"].erase("control_points");
  document["goal"].erase("control_points");
  document["obstacles"] = json::array();
  const Scene scene = read_scene(write(document));
  EXPECT_EQ(scene.clearance, 0.0);
  EXPECT_EQ(scene.planner, json::object());
  EXPECT_FALSE(scene.control_points_given);
  EXPECT_GE(scene.plate.control_points, 5);
  EXPECT_TRUE(scene.obstacles.empty());
  EXPECT_FALSE(scene.goal.control_points.has_value());
}

struct BadCase {
  const char* name;
  std::function<void(json&)> edit;
  const char* field;
};

TEST_F(SceneFileTest, EachBadInputNamesFileKeyAndValue) {
  const std::vector<BadCase> cases = {
      {"wrong format", [](json& s) { s["format"] = "fprm-path"; }, "format"},
      {"wrong version", [](json& s) { s["version"] = 2; }, "version"},
      {"version not a number", [](json& s) { s["version"] = "1"; }, "version"},
      {"unknown top-level key", [](json& s) { s["goals"] = s["goal"]; }, "goals"},
      {"missing goal", [](json& s) { s.erase("goal"); }, "goal"},
      {"missing plate", [](json& s) { s.erase("plate"); }, "plate"},
      {"bad plate value", [](json& s) { s["plate"]["thickness"] = -1e-3; }, "plate.thickness"},
      {"misspelt plate key", [](json& s) { s["plate"]["lenght"] = 0.5; }, "plate.lenght"},
      {"obstacles not an array", [](json& s) { s["obstacles"] = "wall.off"; }, "obstacles"},
      {"misspelt obstacle key",
       [](json& s) { s["obstacles"][1]["transfrom"] = s["obstacles"][1]["transform"]; },
       "obstacles[1].transfrom"},
      {"missing mesh file", [](json& s) { s["obstacles"][0]["mesh"] = "parts/none.off"; },
       "obstacles[0].mesh"},
      {"mesh not a string", [](json& s) { s["obstacles"][0]["mesh"] = 3; }, "obstacles[0].mesh"},
      {"bad transform",
       [](json& s) {
         s["obstacles"][1]["transform"]["rotation"] = {0, 1};
       },
       "obstacles[1].transform.rotation"},
      {"misspelt transform key", [](json& s) { s["obstacles"][1]["transform"]["scale"] = 2; },
       "obstacles[1].transform.scale"},
      {"workspace min above max", [](json& s) { s["workspace"]["min"][1] = 2.5; }, "workspace.min"},
      {"workspace max missing", [](json& s) { s["workspace"].erase("max"); }, "workspace.max"},
      {"negative clearance", [](json& s) { s["clearance"] = -0.001; }, "clearance"},
      {"clearance not a number", [](json& s) { s["clearance"] = "0"; }, "clearance"},
      {"short grasp",
       [](json& s) {
         s["start"]["grasp"] = {0.5, 0.0};
       },
       "start.grasp"},
      {"text in a translation", [](json& s) { s["start"]["translation"][0] = "x"; },
       "start.translation"},
      {"missing rotation", [](json& s) { s["goal"].erase("rotation"); }, "goal.rotation"},
      {"misspelt configuration key", [](json& s) { s["start"]["pose"] = 0; }, "start.pose"},
      {"too few control points", [](json& s) { s["goal"]["control_points"].erase(5); },
       "goal.control_points"},
      {"control point off the plane", [](json& s) { s["goal"]["control_points"][2][1] = 0.01; },
       "goal.control_points[2]"},
      {"control point not a point", [](json& s) { s["goal"]["control_points"][3] = 0.2; },
       "goal.control_points[3]"},
      {"control point against its grasp",
       [](json& s) {
         s["goal"]["control_points"][5] = {0.3, 0, 0.2};
       },
       "goal.control_points[5]"},
      {"planner not an object", [](json& s) { s["planner"] = 3; }, "planner"},
  };
  for (const BadCase& bad : cases) {
    SCOPED_TRACE(bad.name);
    json document = good_scene();
    bad.edit(document);
    const std::string path = write(document);
    try {
      read_scene(path);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), path);
      EXPECT_EQ(error.field(), bad.field);
      EXPECT_FALSE(error.reason().empty());
      if (std::string(bad.name).find("missing") == std::string::npos) {
        EXPECT_FALSE(error.value().empty());
      }
    }
  }
}

TEST_F(SceneFileTest, NonFiniteNumbersAndBadJsonAreInputErrors) {
  // JSON has no NaN; a number too large for a double reads as infinity and must be refused.
  json document = good_scene();
  std::string text = document.dump();
  const std::string key = "\"max\":[1,2,3]";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "\"max\":[1e999,2,3]");
  const std::string path = write_text(text);
  try {
    read_scene(path);
    ADD_FAILURE() << "no InputError for 1e999";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path);
    EXPECT_EQ(error.field(), "workspace.max[0]");
    EXPECT_EQ(error.value(), "1e999");
  }
  EXPECT_THROW(read_scene(write_text("{\"format\": \"fprm-scene\", NaN}")), InputError);
  EXPECT_THROW(read_scene((dir_ / "absent.json").string()), InputError);
}

TEST(BundledScenes, ParseWithGoalsInsideTheirWorkspaces) {
  for (const char* name : {"pipes", "box", "slot"}) {
    SCOPED_TRACE(name);
    const Scene scene = read_scene(std::string(FPRM_MESHES_DIR) + "/" + name + "/scene.json");
    EXPECT_FALSE(scene.obstacles.empty());
    for (const ObstaclePart& part : scene.obstacles) EXPECT_TRUE(fs::is_regular_file(part.path));
    EXPECT_TRUE(scene.workspace.contains(scene.start.pose.translation));
    EXPECT_TRUE(scene.workspace.contains(scene.goal.pose.translation));
    // Start flat, goal bent with the warm start that names its equilibrium.
    EXPECT_DOUBLE_EQ(scene.start.grasp.x1, scene.plate.length);
    EXPECT_TRUE(scene.goal.control_points.has_value());
    EXPECT_TRUE(scene.control_points_given);
  }
}

}  // namespace
}  // namespace fprm
