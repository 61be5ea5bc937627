// fprm check on the bundled slot scene: every verdict it can give, and its JSON contract.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

const std::string kSlot = std::string(FPRM_MESHES_DIR) + "/slot/scene.json";

nlohmann::json check_json(const std::string& configuration, int expected_exit) {
  const auto run = test::run_fprm("check " + kSlot + " " + configuration + " --json");
  EXPECT_EQ(run.exit_code, expected_exit) << run.err;
  return nlohmann::json::parse(run.out);
}

TEST(CheckCommand, TheSceneStartIsValidWithEveryContractKey) {
  const auto json = check_json("--grasp 0.5 0 0 --translation -0.75 0 0.2 --rotation 0 0 0", 0);
  for (const char* key : {"admissible", "in_collision", "in_workspace", "clearance", "valid"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_TRUE(json["valid"].get<bool>());
  // The flat plate at x = -0.75 .. -0.25 m: the wall's face is at x = -0.01 m.
  EXPECT_NEAR(json["clearance"].get<double>(), 0.24, 0.01);
  // No ray from the flat plate hits anything here: an unbounded estimate is written as null.
  const auto& rays = json["ray_clearance_upper_bound"];
  EXPECT_TRUE(rays.is_null() || rays.get<double>() >= json["clearance"].get<double>());
}

TEST(CheckCommand, AFlatPlateAtTheGoalPoseCollides) {
  const auto json = check_json("--grasp 0.5 0 0 --translation 0.0554 0 0.0408 --rotation 0 0 0", 5);
  EXPECT_TRUE(json["in_collision"].get<bool>());
  EXPECT_DOUBLE_EQ(json["midsurface_clearance"].get<double>(), 0.0);
  // The solid's clearance: the midsurface's less h/2 (0.25 mm) and the mesh error (0.1 mm).
  EXPECT_NEAR(json["clearance"].get<double>(), -0.00035, 1e-12);
  EXPECT_FALSE(json["valid"].get<bool>());
}

TEST(CheckCommand, OutsideTheWorkspaceIsNotValid) {
  const auto json = check_json("--grasp 0.5 0 0 --translation -5 0 0.2 --rotation 0 0 0", 5);
  EXPECT_FALSE(json["in_workspace"].get<bool>());
  EXPECT_FALSE(json["in_collision"].get<bool>());
}

TEST(CheckCommand, AnInadmissibleShapeIsNotValid) {
  // Pulling the far edge 10 % beyond the plate's length.
  const auto json = check_json("--grasp 0.55 0 0 --translation -0.75 0 0.2 --rotation 0 0 0", 5);
  EXPECT_FALSE(json["admissible"].get<bool>());
  EXPECT_FALSE(json["admissibility_reason"].get<std::string>().empty());
}

TEST(CheckCommand, WarmStartFromTheScenesGoalShape) {
  const auto json = check_json(
      "--grasp 0.0 0.3183 3.1416 --translation 0.0554 0 0.0408 --rotation 0 0 0 --warm-start goal",
      0);
  EXPECT_TRUE(json["valid"].get<bool>());
  // The goal's U-turn keeps its clearance to the opening's rim.
  EXPECT_GT(json["clearance"].get<double>(), 0.02);
  // The slot scene's start gives no control points to start from.
  const auto run = test::run_fprm("check " + kSlot +
                                  " --grasp 0.5 0 0 --translation 0 0 0 --rotation 0 0 0 "
                                  "--warm-start start");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("start.control_points"), std::string::npos) << run.err;
}

TEST(CheckCommand, BadInputExitsTwo) {
  auto run = test::run_fprm(
      "check /nonexistent/scene.json --grasp 0.5 0 0 --translation 0 0 0 "
      "--rotation 0 0 0");
  EXPECT_EQ(run.exit_code, 2);
  run = test::run_fprm("check " + kSlot + " --grasp 0.5 0 0 --translation 0 0 --rotation 0 0 0");
  EXPECT_EQ(run.exit_code, 2);
  const std::string broken = test::temp_file("broken_scene.json", R"({"format": "fprm-scene"})");
  run = test::run_fprm("check " + broken + " --grasp 0.5 0 0 --translation 0 0 0 --rotation 0 0 0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(broken), std::string::npos) << run.err;
}

}  // namespace
}  // namespace fprm
