// The hostile-input catalogue (docs/input-limits.md): inputs a careless or hostile user gives
// every command — files that are not regular files, outputs that would destroy inputs, broken
// and ambiguous JSON, values beyond their documented ranges, meshes whose headers lie, flags out
// of bounds. Each case asserts the exit code, that the one-line message names the file, key or
// flag and the value, and that nothing in the case's directory was created or changed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "tests/hostile/hostile_workspace.hpp"

namespace fprm::test {
namespace {

using nlohmann::json;

struct Invocation {
  std::string args;
  std::vector<std::string> needles;  ///< each must appear in the command's output
};

struct Case {
  std::string name;
  int exit_code;
  std::function<Invocation(const HostileWorkspace&)> make;
};

/// gtest shows a case by its name (not its bytes) in test lists and failures.
void PrintTo(const Case& hostile, std::ostream* out) { *out << hostile.name; }

using W = const HostileWorkspace&;

/// A scene change that sets the value at a JSON pointer.
std::function<void(json&)> set(const std::string& pointer, json value) {
  return [pointer, value](json& j) { j[json::json_pointer(pointer)] = value; };
}

/// The planned path with `value` at `pointer` in every inner waypoint.
std::function<void(json&)> set_inner(const std::string& pointer, json value) {
  return [pointer, value](json& path) {
    json& waypoints = path["waypoints"];
    for (std::size_t i = 1; i + 1 < waypoints.size(); ++i)
      waypoints[i][json::json_pointer(pointer)] = value;
  };
}

/// The planned path with an elastica plate, every waypoint given `midline` (2 x K points [x1, 0,
/// x3]) and the start wrench (`curvature`, `force`).
std::function<void(json&)> as_elastica(json midline, double curvature, json force) {
  return [midline, curvature, force](json& path) {
    path["plate"]["model"] = "elastica";
    for (json& waypoint : path["waypoints"])
      waypoint["elastica"] = {
          {"start_curvature", curvature}, {"force", force}, {"midline", midline}};
  };
}

/// 129 points along the x1 axis over the plate's 0.5 m.
json straight_midline() {
  json points = json::array();
  for (int j = 0; j <= 128; ++j) points.push_back({0.5 * j / 128, 0.0, 0.0});
  return points;
}

std::string check_args(const std::string& scene) {
  return "check " + scene + " --grasp 0.5 0 0 --translation 0 0 0 --rotation 0 0 0";
}

std::string plan_args(W w, const std::string& scene) {
  return "plan " + scene + " --quiet --out " + w.at("out.json");
}

/// A scene whose only obstacle is the mesh `name` with content `text`.
std::string scene_with_mesh(W w, const std::string& name, const std::string& text) {
  w.file(name, text);
  return w.scene(set("/obstacles/0/mesh", name));
}

const std::string kCubeOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

std::string nested(char open, char close, int depth) {
  return std::string(depth, open) + std::string(depth, close);
}

std::vector<Case> catalogue() {
  std::vector<Case> cases;
  const auto add = [&](std::string name, int exit_code, std::function<Invocation(W)> make) {
    cases.push_back({std::move(name), exit_code, std::move(make)});
  };

  // --- Inputs that are not regular files -------------------------------------------------
  add("PlanSceneIsAFifo", 2, [](W w) {
    const std::string scene = w.fifo("scene.json");
    return Invocation{plan_args(w, scene), {scene, "FIFO"}};
  });
  add("PlanSceneIsADevice", 2, [](W w) {
    return Invocation{plan_args(w, "/dev/zero"), {"/dev/zero", "device"}};
  });
  add("PlanSceneIsADirectory", 2, [](W w) {
    const std::string scene = w.directory("scene.json");
    return Invocation{plan_args(w, scene), {scene, "directory"}};
  });
  add("PlanSceneIsASymlinkLoop", 2, [](W w) {
    const std::string scene = w.symlink("scene.json", w.at("scene.json"));
    return Invocation{plan_args(w, scene), {scene}};
  });
  add("CheckSceneIsADevice", 2, [](W) {
    return Invocation{check_args("/dev/zero"), {"/dev/zero", "device"}};
  });
  add("CheckSceneIsAFifo", 2, [](W w) {
    const std::string scene = w.fifo("scene.json");
    return Invocation{check_args(scene), {scene, "FIFO"}};
  });
  add("SceneMeshIsAFifo", 2, [](W w) {
    w.fifo("pipe.off");
    return Invocation{check_args(w.scene(set("/obstacles/0/mesh", "pipe.off"))),
                      {"obstacles[0].mesh", "pipe.off", "FIFO"}};
  });
  add("SceneMeshIsADirectory", 2, [](W w) {
    w.directory("dir.off");
    return Invocation{check_args(w.scene(set("/obstacles/0/mesh", "dir.off"))),
                      {"obstacles[0].mesh", "dir.off", "directory"}};
  });
  add("SceneMeshIsADevice", 2, [](W w) {
    w.symlink("zero.off", "/dev/zero");
    return Invocation{check_args(w.scene(set("/obstacles/0/mesh", "zero.off"))),
                      {"obstacles[0].mesh", "zero.off", "device"}};
  });
  add("SceneMeshIsASymlinkLoop", 2, [](W w) {
    w.symlink("loop.off", w.at("loop.off"));
    return Invocation{check_args(w.scene(set("/obstacles/0/mesh", "loop.off"))),
                      {"obstacles[0].mesh", "loop.off", "symbolic links"}};
  });
  add("SceneMeshIsMissing", 2, [](W w) {
    return Invocation{check_args(w.scene(set("/obstacles/0/mesh", "missing.off"))),
                      {"obstacles[0].mesh", "missing.off", "no such file"}};
  });
  add("ValidatePathIsAFifo", 2, [](W w) {
    const std::string path = w.fifo("path.json");
    return Invocation{"validate " + w.scene() + " " + path, {path, "FIFO"}};
  });
  add("ValidatePathIsADevice", 2, [](W w) {
    return Invocation{"validate " + w.scene() + " /dev/zero", {"/dev/zero", "device"}};
  });
  add("SweepPathIsAFifo", 2, [](W w) {
    const std::string path = w.fifo("path.json");
    return Invocation{"sweep " + w.scene() + " " + path + " --out " + w.at("swept.off"),
                      {path, "FIFO"}};
  });
  add("RenderPathIsADevice", 2, [](W w) {
    return Invocation{"render " + w.scene() + " --path /dev/zero --out " + w.at("picture.png"),
                      {"/dev/zero", "device"}};
  });
  add("SolvePlateIsAFifo", 2, [](W w) {
    const std::string plate = w.fifo("plate.json");
    return Invocation{"solve --plate " + plate + " --grasp 0.5 0 0", {plate, "FIFO"}};
  });
  add("MeshPlateIsADevice", 2, [](W w) {
    return Invocation{"mesh --plate /dev/zero --grasp 0.5 0 0 --out " + w.at("plate.off"),
                      {"/dev/zero", "device"}};
  });
  add("MeshInspectIsAFifo", 2, [](W w) {
    const std::string mesh = w.fifo("pipe.off");
    return Invocation{"mesh --inspect " + mesh, {mesh, "FIFO"}};
  });
  add("MeshInspectIsADirectory", 2, [](W w) {
    const std::string mesh = w.directory("dir.off");
    return Invocation{"mesh --inspect " + mesh, {mesh, "directory"}};
  });
  add("PlanRoadmapIsAFifo", 2, [](W w) {
    const std::string roadmap = w.fifo("roadmap.json");
    return Invocation{plan_args(w, w.scene()) + " --roadmap " + roadmap,
                      {"--roadmap", roadmap, "not a regular file"}};
  });

  // --- Outputs that would destroy an input or a device ---------------------------------------
  add("PlanOutIsTheScene", 2, [](W w) {
    const std::string scene = w.scene();
    return Invocation{"plan " + scene + " --quiet --out " + scene, {"--out", scene, "input"}};
  });
  add("PlanOutIsTheSceneThroughASymlink", 2, [](W w) {
    const std::string scene = w.scene();
    const std::string link = w.symlink("link.json", scene);
    return Invocation{"plan " + scene + " --quiet --out " + link, {"--out", link, "input"}};
  });
  add("PlanOutIsTheSceneByAnotherSpelling", 2, [](W w) {
    const std::string scene = w.scene();
    return Invocation{"plan " + scene + " --quiet --out " + w.at("./sub/../scene.json"),
                      {"--out", "input"}};
  });
  add("PlanOutIsAnObstacleMesh", 2, [](W w) {
    return Invocation{"plan " + w.scene() + " --quiet --out " + w.at("cube.off"),
                      {"--out", "cube.off", "input"}};
  });
  add("PlanOutIsTheRoadmap", 2, [](W w) {
    const std::string roadmap = w.at("both.json");
    return Invocation{"plan " + w.scene() + " --quiet --roadmap " + roadmap + " --out " + roadmap,
                      {"--out", roadmap}};
  });
  add("PlanRoadmapIsTheScene", 2, [](W w) {
    const std::string scene = w.scene();
    return Invocation{plan_args(w, scene) + " --roadmap " + scene, {"--roadmap", scene, "input"}};
  });
  add("PlanOutIsADevice", 2, [](W w) {
    return Invocation{"plan " + w.scene() + " --quiet --out /dev/full",
                      {"--out", "/dev/full", "not a regular file"}};
  });
  add("PlanOutIsAFifo", 2, [](W w) {
    const std::string out = w.fifo("out.json");
    return Invocation{"plan " + w.scene() + " --quiet --out " + out,
                      {"--out", out, "not a regular file"}};
  });
  add("PlanOutIsADirectory", 2, [](W w) {
    const std::string out = w.directory("out.json");
    return Invocation{"plan " + w.scene() + " --quiet --out " + out, {"--out", out, "directory"}};
  });
  add("PlanOutInAMissingDirectory", 2, [](W w) {
    const std::string out = w.at("missing/out.json");
    return Invocation{"plan " + w.scene() + " --quiet --out " + out,
                      {"--out", out, "does not exist"}};
  });
  add("SweepOutIsAnObstacleMesh", 2, [](W w) {
    return Invocation{"sweep " + w.scene() + " " + w.path() + " --out " + w.at("cube.off"),
                      {"--out", "cube.off", "input"}};
  });
  add("SweepOutIsAFifo", 2, [](W w) {
    const std::string out = w.fifo("swept.off");
    return Invocation{"sweep " + w.scene() + " " + w.path() + " --out " + out,
                      {"--out", out, "not a regular file"}};
  });
  add("SweepOutIsADirectory", 2, [](W w) {
    const std::string out = w.directory("swept.off");
    return Invocation{"sweep " + w.scene() + " " + w.path() + " --out " + out,
                      {"--out", out, "directory"}};
  });
  add("RenderOutIsTheScene", 2, [](W w) {
    const std::string scene = w.scene();
    return Invocation{"render " + scene + " --out " + scene, {"--out", scene, "input"}};
  });
  add("RenderOutIsTheMeshThroughASymlink", 2, [](W w) {
    const std::string scene = w.scene();
    const std::string out = w.symlink("picture.png", w.at("cube.off"));
    return Invocation{"render " + scene + " --out " + out, {"--out", out, "input"}};
  });
  add("RenderOutIsADevice", 2, [](W w) {
    return Invocation{"render " + w.scene() + " --out /dev/full",
                      {"--out", "/dev/full", "regular"}};
  });
  add("MeshOutIsThePlateFile", 2, [](W w) {
    const std::string plate = w.file("plate.json", R"({"length": 0.5, "width": 0.06,
      "thickness": 0.0005, "material": "spring_steel"})");
    const std::string out = w.symlink("plate.off", plate);
    return Invocation{"mesh --plate " + plate + " --grasp 0.5 0 0 --out " + out,
                      {"--out", out, "input"}};
  });

  // --- Broken, ambiguous or oversized JSON -----------------------------------------------------
  add("SceneIsEmpty", 2, [](W w) {
    const std::string scene = w.file("scene.json", "");
    return Invocation{check_args(scene), {scene, "not valid JSON"}};
  });
  add("SceneIsTruncated", 2, [](W w) {
    const std::string text = w.scene().empty() ? "" : slurp(w.at("scene.json"));
    const std::string scene = w.file("scene.json", text.substr(0, text.size() / 2));
    return Invocation{check_args(scene), {scene, "not valid JSON", "line"}};
  });
  add("SceneIsAnArray", 2, [](W w) {
    const std::string scene = w.file("scene.json", "[1, 2, 3]");
    return Invocation{check_args(scene), {scene, "(top level)", "[1,2,3]", "object"}};
  });
  add("SceneHasNulBytes", 2, [](W w) {
    const std::string scene = w.file("scene.json", std::string("{\"format\"\0\0:", 13));
    return Invocation{check_args(scene), {scene, "not valid JSON"}};
  });
  add("SceneHasInvalidUtf8", 2, [](W w) {
    const std::string scene = w.file("scene.json", "{\"format\": \"fprm-\xff\xfe\"}");
    return Invocation{check_args(scene), {scene, "'format'", "not valid JSON"}};
  });
  add("SceneRepeatsATopLevelKey", 2, [](W w) {
    std::string text = slurp(w.scene());
    text.insert(1, "\"clearance\": 0.5, \"clearance\": 0,");
    const std::string scene = w.file("scene.json", text);
    return Invocation{check_args(scene), {scene, "'clearance'", "twice"}};
  });
  add("SceneRepeatsANestedKey", 2, [](W w) {
    std::string text = slurp(w.scene());
    text.replace(text.find("\"length\""), 8, "\"length\": 2, \"length\"");
    const std::string scene = w.file("scene.json", text);
    return Invocation{check_args(scene), {scene, "'plate.length'", "twice"}};
  });
  add("SceneRepeatsAKeyInAnArray", 2, [](W w) {
    std::string text = slurp(w.scene());
    text.replace(text.find("\"mesh\""), 6, "\"mesh\": \"a.off\", \"mesh\"");
    const std::string scene = w.file("scene.json", text);
    return Invocation{check_args(scene), {scene, "'obstacles[0].mesh'", "twice"}};
  });
  add("SceneNestsArraysDeeply", 2, [](W w) {
    const std::string scene = w.file("scene.json", nested('[', ']', 100000));
    return Invocation{check_args(scene), {scene, "64 levels"}};
  });
  add("SceneNestsObjectsDeeplyInAKey", 2, [](W w) {
    std::string value;
    for (int i = 0; i < 100000; ++i) value += "{\"a\":";
    value += "1" + std::string(100000, '}');
    std::string text = slurp(w.scene());
    text.insert(1, "\"planner_extra\": " + value + ",");
    const std::string scene = w.file("scene.json", text);
    return Invocation{check_args(scene), {scene, "planner_extra", "64 levels"}};
  });
  add("SceneNumberBeyondDouble", 2, [](W w) {
    std::string text = slurp(w.scene());
    text.replace(text.find("0.0005"), 6, "1e999");
    const std::string scene = w.file("scene.json", text);
    return Invocation{check_args(scene),
                      {scene, "'plate.thickness'", "1e999", "range of a double"}};
  });
  add("SceneHugeStringIsCutInTheMessage", 2, [](W w) {
    const std::string scene = w.scene(set("/format", std::string(500'000, 'x')));
    return Invocation{check_args(scene), {scene, "'format'", "500000 characters"}};
  });
  add("SceneFileBeyondOneMebibyte", 2, [](W w) {
    const std::string scene = w.scene(set("/extra", std::string(2'000'000, 'x')));
    return Invocation{check_args(scene), {scene, "bytes", "1048576"}};
  });
  add("SceneHugeUnknownArrayIsCutInTheMessage", 2, [](W w) {
    const std::string scene = w.scene(set("/extra", json(std::vector<int>(200'000, 7))));
    return Invocation{check_args(scene), {scene, "'extra'", "[7,7,7", "unknown key"}};
  });
  add("SceneUnknownKey", 2, [](W w) {
    const std::string scene = w.scene(set("/clearence", 0.1));
    return Invocation{check_args(scene), {scene, "'clearence'", "0.1", "unknown key"}};
  });
  add("SceneWrongFormat", 2, [](W w) {
    const std::string scene = w.scene(set("/format", "fprm-path"));
    return Invocation{check_args(scene), {scene, "'format'", "fprm-path"}};
  });
  add("SceneWrongVersion", 2, [](W w) {
    const std::string scene = w.scene(set("/version", 2));
    return Invocation{check_args(scene), {scene, "'version'", "2"}};
  });
  add("SceneVersionBeyondInt", 2, [](W w) {
    const std::string scene = w.scene(set("/version", 18446744073709551615ULL));
    return Invocation{check_args(scene),
                      {scene, "'version'", "18446744073709551615", "out of range"}};
  });

  // --- Numbers outside their documented ranges -----------------------------------------------
  struct SceneValue {
    const char* name;
    const char* pointer;
    json value;
    const char* key;
    const char* shown;
  };
  const std::vector<SceneValue> scene_values = {
      {"PlateLengthHuge", "/plate/length", 1e308, "'plate.length'", "1e+308"},
      {"PlateLengthNegative", "/plate/length", -1, "'plate.length'", "-1"},
      {"PlateWidthZero", "/plate/width", 0, "'plate.width'", "0"},
      {"PlateThicknessAboveLength", "/plate/thickness", 0.6, "'plate.thickness'", "0.59999"},
      {"PlateThicknessAString", "/plate/thickness", "thin", "'plate.thickness'", "thin"},
      {"PlateControlPointsHuge", "/plate/control_points", 10000, "'plate.control_points'", "10000"},
      {"PlateControlPointsFraction", "/plate/control_points", 7.5, "'plate.control_points'", "7.5"},
      {"PlateControlPointsBeyondInt", "/plate/control_points", 1e20, "'plate.control_points'",
       "1e+20"},
      {"PlateControlPointsFew", "/plate/control_points", 4, "'plate.control_points'", "4"},
      {"PlateUnknownMaterial", "/plate/material", "unobtainium", "'plate.material'", "unobtainium"},
      {"PlateUnknownModel", "/plate/model", "rod", "'plate.model'", "rod"},
      {"PlateModelNotAString", "/plate/model", 7, "'plate.model'", "7"},
      {"StartRotationHuge", "/start/rotation", {1e300, 0, 0}, "'start.rotation'", "1e+300"},
      {"StartRotationJustBeyondBound",
       "/start/rotation",
       {1000.5, 0, 0},
       "'start.rotation'",
       "1000.5"},
      {"StartTranslationHuge",
       "/start/translation",
       {1e7, 0, 0},
       "'start.translation'",
       "10000000"},
      {"StartTranslationTwoNumbers", "/start/translation", {0, 0}, "'start.translation'", "[0,0]"},
      {"GoalGraspHuge", "/goal/grasp", {1e300, 0, 0}, "'goal.grasp'", "1e+300"},
      {"GoalGraspAngleHuge", "/goal/grasp", {0.45, 0, 1e10}, "'goal.grasp'", "10000000000"},
      {"GoalRotationNull", "/goal/rotation", {nullptr, 0, 0}, "'goal.rotation'", "null"},
      {"WorkspaceMinHuge", "/workspace/min", {-1e308, -1, -1}, "'workspace.min'", "-1e+308"},
      {"WorkspaceMinAboveMax", "/workspace/min", {2, -1, -1}, "'workspace.min'", "2"},
      {"ClearanceNegative", "/clearance", -0.1, "'clearance'", "-0.1"},
      {"ClearanceHuge", "/clearance", 1e300, "'clearance'", "1e+300"},
      {"ObstacleRotationHuge",
       "/obstacles/0/transform",
       {{"rotation", {0, 0, 1e20}}},
       "'obstacles[0].transform.rotation'",
       "1e+20"},
      {"ObstacleTranslationHuge",
       "/obstacles/0/transform",
       {{"translation", {1e300, 0, 0}}},
       "'obstacles[0].transform.translation'",
       "1e+300"},
      {"ObstacleMeshEmptyName", "/obstacles/0/mesh", "", "'obstacles[0].mesh'", "\"\""},
      {"SeedNegative", "/planner/seed", -1, "'planner.seed'", "-1"},
      {"SeedBeyond64Bits", "/planner/seed", 1e20, "'planner.seed'", "1e+20"},
      {"SeedFraction", "/planner/seed", 1.5, "'planner.seed'", "1.5"},
      {"MaxTimeHuge", "/planner/max_time", 1e300, "'planner.max_time'", "1e+300"},
      {"MaxTimeZero", "/planner/max_time", 0, "'planner.max_time'", "0"},
      {"NeighborsHuge", "/planner/neighbors", 2000000000, "'planner.neighbors'", "2000000000"},
      {"MaxNodesNegative", "/planner/max_nodes", -5, "'planner.max_nodes'", "-5"},
      {"ResolutionZero", "/planner/resolution", 0, "'planner.resolution'", "0"},
      {"ResolutionAboveLength", "/planner/resolution", 3, "'planner.resolution'", "3"},
      {"GraspBoundsHuge",
       "/planner/grasp_bounds",
       {{"min", {-1e300, 0, 0}}, {"max", {1, 1, 1}}},
       "'planner.grasp_bounds.min'",
       "-1e+300"},
      {"StartControlPointsWrongCount",
       "/start/control_points",
       {{0, 0, 0}, {0.1, 0, 0}},
       "'start.control_points'",
       "[[0,0,0]"},
      {"StartControlPointHuge",
       "/start/control_points",
       {{0, 0, 0},
        {1e300, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0},
        {0, 0, 0}},
       "'start.control_points",
       "0"},
  };
  for (const SceneValue& value : scene_values) {
    // plan reads the planner object, so it sees every one of these.
    add(std::string("SceneValue") + value.name, 2, [value](W w) {
      const std::string scene = w.scene(set(value.pointer, value.value));
      return Invocation{plan_args(w, scene), {scene, value.key, value.shown}};
    });
  }

  // --- Paths: no value may make validate say "valid" -------------------------------------------
  add("ValidateInnerRotationHuge", 2, [](W w) {
    const std::string path = w.path(set_inner("/rotation", {1e300, 0, 0}));
    return Invocation{"validate " + w.scene() + " " + path,
                      {path, "'waypoints[1].rotation'", "1e+300"}};
  });
  add("ValidateInnerTranslationHuge", 2, [](W w) {
    const std::string path = w.path(set_inner("/translation", {0, 1e300, 0}));
    return Invocation{"validate " + w.scene() + " " + path,
                      {path, "'waypoints[1].translation'", "1e+300"}};
  });
  add("ValidateInnerGraspAngleHuge", 2, [](W w) {
    const std::string path = w.path(set_inner("/grasp", {0.5, 0, 1e300}));
    return Invocation{"validate " + w.scene() + " " + path,
                      {path, "'waypoints[1].grasp'", "1e+300"}};
  });
  add("ValidateInnerControlPointHuge", 2, [](W w) {
    const std::string path =
        w.path([](json& p) { p["waypoints"][1]["control_points"][3][0] = 1e300; });
    return Invocation{"validate " + w.scene() + " " + path,
                      {path, "'waypoints[1].control_points[3]'", "1e+300"}};
  });
  add("ValidateInnerRotationLargeButInRange", 5, [](W w) {
    const std::string path = w.path(set_inner("/rotation", {999, 0, 0}));
    return Invocation{"validate " + w.scene() + " " + path, {"NOT valid"}};
  });
  add("ValidateInnerTranslationThroughTheCube", 5, [](W w) {
    const std::string path = w.path(set_inner("/translation", {0.22, 0.12, 0.02}));
    return Invocation{"validate " + w.scene() + " " + path, {"NOT valid"}};
  });
  add("ValidateNoWaypoints", 2, [](W w) {
    const std::string path = w.path(set("/waypoints", json::array()));
    return Invocation{"validate " + w.scene() + " " + path, {path, "'waypoints'", "non-empty"}};
  });
  add("ValidateWaypointWrongControlPointCount", 2, [](W w) {
    const std::string path = w.path([](json& p) {
      p["waypoints"][1]["control_points"] = json::array({{0, 0, 0}, {0.1, 0, 0}});
    });
    return Invocation{"validate " + w.scene() + " " + path,
                      {path, "'waypoints[1].control_points'"}};
  });
  add("ValidatePathRepeatsAKey", 2, [](W w) {
    std::string text = slurp(w.path());
    const std::size_t second = text.find("\"rotation\"", text.find("\"rotation\"") + 1);
    text.replace(second, 10, "\"rotation\": [0, 0, 0], \"rotation\"");
    const std::string path = w.file("path.json", text);
    return Invocation{"validate " + w.scene() + " " + path,
                      {path, "'waypoints[1].rotation'", "twice"}};
  });
  add("ValidatePathNestsDeeply", 2, [](W w) {
    const std::string path = w.path(set("/stats", json::parse(nested('[', ']', 60))));
    std::string text = slurp(path);
    text.replace(text.find("\"stats\""), 7, "\"stats\":" + nested('[', ']', 100) + ",\"x\"");
    w.file("path.json", text);
    return Invocation{"validate " + w.scene() + " " + path, {path, "'stats", "64 levels"}};
  });
  add("ValidatePathOfAnotherPlate", 2, [](W w) {
    const std::string path = w.path(set("/plate/width", 0.07));
    return Invocation{"validate " + w.scene() + " " + path, {path, "'plate'", "scene's plate"}};
  });
  // A Bézier path that says its plate is an elastica has no midlines to check.
  add("ValidatePathOfTheElasticaModel", 2, [](W w) {
    const std::string path = w.path(set("/plate/model", "elastica"));
    return Invocation{"validate " + w.scene(set("/plate/model", "elastica")) + " " + path,
                      {path, "'waypoints[0].elastica'", "missing"}};
  });
  add("ValidateElasticaMidlineOfTwoPoints", 2, [](W w) {
    const std::string path = w.path(as_elastica({{0, 0, 0}, {0.5, 0, 0}}, 0.0, {0.0, 0.0}));
    return Invocation{"validate " + w.scene(set("/plate/model", "elastica")) + " " + path,
                      {path, "'waypoints[0].elastica.midline'", "3 to"}};
  });
  add("ValidateElasticaForceOfOneNumber", 2, [](W w) {
    const std::string path = w.path(as_elastica(straight_midline(), 0.0, {1.0}));
    return Invocation{"validate " + w.scene(set("/plate/model", "elastica")) + " " + path,
                      {path, "'waypoints[0].elastica.force'", "[n1, n3]"}};
  });
  // Straight midlines whatever the grasps, shot from huge wrenches: nothing to re-solve them to,
  // never a crash or a "valid".
  add("ValidateElasticaWrenchesHuge", 5, [](W w) {
    const std::string path = w.path(as_elastica(straight_midline(), 1e300, {1e300, -1e300}));
    return Invocation{"validate " + w.scene(set("/plate/model", "elastica")) + " " + path,
                      {"NOT valid"}};
  });
  add("ValidatePathWrongFormat", 2, [](W w) {
    const std::string path = w.path(set("/format", "fprm-scene"));
    return Invocation{"validate " + w.scene() + " " + path, {path, "'format'", "fprm-scene"}};
  });
  add("SweepInnerRotationHuge", 2, [](W w) {
    const std::string path = w.path(set_inner("/rotation", {1e300, 0, 0}));
    return Invocation{"sweep " + w.scene() + " " + path + " --out " + w.at("swept.off"),
                      {path, "'waypoints[1].rotation'", "1e+300"}};
  });
  add("RenderInnerRotationHuge", 2, [](W w) {
    const std::string path = w.path(set_inner("/rotation", {1e300, 0, 0}));
    return Invocation{"render " + w.scene() + " --path " + path + " --out " + w.at("picture.png"),
                      {path, "'waypoints[1].rotation'", "1e+300"}};
  });

  // --- Meshes whose content or header lies -------------------------------------------------------
  struct MeshText {
    const char* name;
    const char* file;
    std::string text;
    std::vector<std::string> needles;
  };
  std::string binary_stl(84, '\0');
  binary_stl[80] = '\xff';
  binary_stl[81] = '\xff';
  binary_stl[82] = '\xff';
  binary_stl[83] = '\x3f';
  binary_stl += std::string(50, '\0');
  const std::vector<MeshText> meshes = {
      {"OffDeclaresBillionsOfFaces",
       "m.off",
       "OFF\n3 300000000 0\n0 0 0\n1 0 0\n0 1 0\n",
       {"face count", "300000000", "bytes"}},
      {"OffDeclaresBillionsOfVertices",
       "m.off",
       "OFF\n1000000000 1 0\n0 0 0\n",
       {"vertex count", "1000000000"}},
      {"OffCoordinateHuge",
       "m.off",
       "OFF\n3 1 0\n1e308 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       {"vertex 0", "1e+308", "1e6"}},
      {"OffCoordinateNan", "m.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", {"m.off"}},
      {"OffIndexOutOfRange", "m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", {"m.off"}},
      {"OffFaceOfTwoVertices", "m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", {"m.off"}},
      {"OffRepeatedVertex",
       "m.off",
       "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n",
       {"face 0", "repeated"}},
      {"OffBinary",
       "m.off",
       "OFF BINARY\n\x7f\xff\xff\xff\x7f\xff\xff\xff\0\0\0\0",
       {"format", "binary OFF"}},
      {"OffEmpty", "m.off", "", {"m.off"}},
      // Found by fuzz_off_mesh: CGAL read "-3" as a face of 2^64 - 3 vertices (std::length_error).
      {"OffNegativeFaceCount",
       "m.off",
       "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n",
       {"face 0", "-3", "vertex count"}},
      // Found by fuzz_off_mesh: CGAL converted the facet index -5 of "0-5" to unsigned long
      // (undefined behaviour); fprm's reader takes "0-5" as one word that is not an index.
      {"OffIndicesJoinedByAMinus",
       "m.off",
       "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0-5 4\n",
       {"face 0", "0-5", "vertex index"}},
      {"OffNegativeIndex",
       "m.off",
       "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -5 4\n",
       {"face 0", "-5", "negative"}},
      // Found by fuzz_ply_mesh: a property before any element crashed CGAL's PLY reader.
      {"PlyPropertyBeforeElement",
       "m.ply",
       "ply\nformat ascii 1.0\nproperty float x\nelement vertex 3\nend_header\n0\n",
       {"header", "property float x", "before any element"}},
      // Found by fuzz_ply_mesh: a header that never ends crashed CGAL's PLY reader.
      {"PlyHeaderWithoutEnd",
       "m.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n0 0 0\n",
       {"header", "end_header"}},
      {"OffGarbage", "m.off", "this is not a mesh\n", {"m.off"}},
      {"PlyIntCoordinateBeyondItsType",
       "m.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty int y\nproperty int "
       "z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n3000000000 0 0\n1 "
       "0 0\n0 1 0\n3 0 1 2\n",
       {"vertex 0 x", "3000000000", "int"}},
      {"PlyDeclaresATrillionVertices",
       "m.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float "
       "x\nproperty float y\nproperty float z\nend_header\n",
       {"element vertex", "1000000000000"}},
      {"PlyBinaryTruncated",
       "m.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float "
       "y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "\0\0\0\0",
       {"element vertex", "3"}},
      {"PlyCountNotANumber",
       "m.ply",
       "ply\nformat ascii 1.0\nelement vertex lots\nproperty float x\nend_header\n",
       {"element vertex", "lots"}},
      {"StlBinaryDeclaresBillionsOfFacets", "m.stl", binary_stl, {"facet count", "1073741823"}},
      {"StlGarbage", "m.stl", "solid x\nfacet normal oops\n", {"m.stl"}},
      {"ObjFaceIndexZero", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", {"m.obj"}},
      {"ObjFaceIndexOutOfRange", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", {"m.obj"}},
      {"ObjCoordinateHuge",
       "m.obj",
       "v 0 0 0\nv 1e308 0 0\nv 0 1 0\nf 1 2 3\n",
       {"vertex 1", "1e6"}},
      {"MeshUnsupportedExtension", "m.3ds", kCubeOff, {"m.3ds", ".3ds", "unsupported"}},
  };
  for (const MeshText& mesh : meshes) {
    add("Inspect" + std::string(mesh.name), 2, [mesh](W w) {
      const std::string file = w.file(mesh.file, mesh.text);
      std::vector<std::string> needles = mesh.needles;
      needles.push_back(file);
      return Invocation{"mesh --inspect " + file, needles};
    });
  }
  add("CheckSceneMeshDeclaresBillionsOfFaces", 2, [](W w) {
    const std::string scene =
        scene_with_mesh(w, "m.off", "OFF\n3 300000000 0\n0 0 0\n1 0 0\n0 1 0\n");
    return Invocation{check_args(scene), {"m.off", "face count", "300000000"}};
  });
  add("CheckSceneMeshCoordinateHuge", 2, [](W w) {
    const std::string scene =
        scene_with_mesh(w, "m.off", "OFF\n3 1 0\n-1e308 0 0\n1e308 0 0\n0 1e308 0\n3 0 1 2\n");
    return Invocation{check_args(scene), {"m.off", "vertex 0", "1e6"}};
  });

  // --- Flags out of bounds -----------------------------------------------------------------------
  struct FlagCase {
    const char* name;
    std::string (*args)(W);
    std::vector<std::string> needles;
  };
  const std::vector<FlagCase> flags = {
      {"PlanSeedNegative",
       [](W w) { return plan_args(w, w.scene()) + " --seed -1"; },
       {"--seed", "-1"}},
      {"PlanSeedBeyond64Bits",
       [](W w) { return plan_args(w, w.scene()) + " --seed 99999999999999999999"; },
       {"--seed", "99999999999999999999"}},
      {"PlanSeedNotANumber",
       [](W w) { return plan_args(w, w.scene()) + " --seed 12abc"; },
       {"--seed", "12abc"}},
      {"PlanMaxTimeInfinite",
       [](W w) { return plan_args(w, w.scene()) + " --max-time inf"; },
       {"--max-time"}},
      {"PlanMaxTimeNan",
       [](W w) { return plan_args(w, w.scene()) + " --max-time nan"; },
       {"--max-time"}},
      {"PlanMaxTimeNegative",
       [](W w) { return plan_args(w, w.scene()) + " --max-time -1"; },
       {"--max-time", "-1"}},
      {"PlanThreadsHuge",
       [](W w) { return plan_args(w, w.scene()) + " --threads 100000"; },
       {"--threads", "100000"}},
      {"PlanThreadsNegative",
       [](W w) { return plan_args(w, w.scene()) + " --threads -1"; },
       {"--threads", "-1"}},
      {"SolveSamplesHuge",
       [](W w) { return "solve --plate " + w.scene() + " --grasp 0.5 0 0 --samples 2000000000"; },
       {"--samples", "2000000000"}},
      {"SolveSamplesOne",
       [](W w) { return "solve --plate " + w.scene() + " --grasp 0.5 0 0 --samples 1"; },
       {"--samples", "1"}},
      {"SolveControlPointsHuge",
       [](W w) { return "solve --plate " + w.scene() + " --grasp 0.5 0 0 --control-points 10000"; },
       {"--control-points", "10000"}},
      {"SolveGraspHuge",
       [](W w) { return "solve --plate " + w.scene() + " --grasp 1e300 0 0"; },
       {"--grasp", "1e+300"}},
      {"SolveGraspNan",
       [](W w) { return "solve --plate " + w.scene() + " --grasp nan 0 0"; },
       {"--grasp"}},
      {"CheckRotationHuge",
       [](W w) {
         return "check " + w.scene() + " --grasp 0.5 0 0 --translation 0 0 0 --rotation 1e300 0 0";
       },
       {"--rotation", "1e+300"}},
      {"CheckTranslationHuge",
       [](W w) {
         return "check " + w.scene() + " --grasp 0.5 0 0 --translation 1e7 0 0 --rotation 0 0 0";
       },
       {"--translation", "1e+07"}},
      {"CheckGraspInfinite",
       [](W w) {
         return "check " + w.scene() + " --grasp inf 0 0 --translation 0 0 0 --rotation 0 0 0";
       },
       {"--grasp", "inf"}},
      {"SweepFrameCountHuge",
       [](W w) {
         return "sweep " + w.scene() + " " + w.path() + " --out " + w.at("swept.off") +
                " --frames " + w.at("frames") + " --frame-count 1000000";
       },
       {"--frame-count", "1000000"}},
      {"SweepAlphaTiny",
       [](W w) {
         return "sweep " + w.scene() + " " + w.path() + " --out " + w.at("swept.off") +
                " --alpha 1e-7";
       },
       {"--alpha", "margin"}},
      {"SweepAlphaNegative",
       [](W w) {
         return "sweep " + w.scene() + " " + w.path() + " --out " + w.at("swept.off") +
                " --alpha -1";
       },
       {"--alpha", "-1"}},
      {"SweepOffsetHuge",
       [](W w) {
         return "sweep " + w.scene() + " " + w.path() + " --out " + w.at("swept.off") +
                " --offset 1e300";
       },
       {"--offset"}},
      {"SweepOutNotAMesh",
       [](W w) { return "sweep " + w.scene() + " " + w.path() + " --out " + w.at("swept.txt"); },
       {"--out", "swept.txt", ".off or .ply"}},
      {"RenderSizeHuge",
       [](W w) {
         return "render " + w.scene() + " --out " + w.at("p.png") + " --size 100000x100000";
       },
       {"--size", "100000x100000"}},
      {"RenderSizeZero",
       [](W w) { return "render " + w.scene() + " --out " + w.at("p.png") + " --size 0x10"; },
       {"--size", "0x10"}},
      {"RenderFramesHuge",
       [](W w) { return "render " + w.scene() + " --out " + w.at("p.png") + " --frames 100000"; },
       {"--frames", "100000"}},
      {"MeshChordalToleranceTiny",
       [](W w) {
         return "mesh --plate " + w.scene() + " --grasp 0.4 0 0 --chordal-tolerance 1e-300 --out " +
                w.at("p.off");
       },
       {"chordal_tolerance", "1e-300", "segments"}},
      {"MeshRotationHuge",
       [](W w) {
         return "mesh --plate " + w.scene() + " --grasp 0.5 0 0 --rotation 1e300 0 0 --out " +
                w.at("p.off");
       },
       {"--rotation", "1e+300"}},
  };
  for (const FlagCase& flag : flags)
    add(std::string("Flag") + flag.name, 2, [flag](W w) {
      return Invocation{flag.args(w), flag.needles};
    });

  // --- Saved roadmaps ----------------------------------------------------------------------------
  const auto roadmap_case = [&](const std::string& name, std::function<void(std::string&)> damage,
                                std::vector<std::string> needles) {
    add("PlanRoadmap" + name, 2, [damage, needles](W w) {
      const std::string roadmap = w.roadmap(damage);
      std::vector<std::string> all = needles;
      all.push_back(roadmap);
      return Invocation{plan_args(w, w.scene()) + " --roadmap " + roadmap, all};
    });
  };
  roadmap_case("Truncated", [](std::string& text) { text.resize(text.size() / 2); },
               {"not valid JSON"});
  // A Bézier plate's roadmap node with an elastica start wrench, and one of the wrong form.
  roadmap_case("ElasticaStartOnABezierPlate",
               [](std::string& text) {
                 text.replace(text.find("\"attempts\""), 0, "\"elastica_start\":[1,2,3],");
               },
               {"'nodes[0].elastica_start'", "elastica plate"});
  roadmap_case("ElasticaStartOfTwoNumbers",
               [](std::string& text) {
                 text.replace(text.find("\"attempts\""), 0, "\"elastica_start\":[1,2],");
               },
               {"'nodes[0].elastica_start'", "three numbers"});
  roadmap_case("RepeatsANodeKey",
               [](std::string& text) {
                 text.replace(text.find("\"attempts\""), 10, "\"attempts\":1,\"attempts\"");
               },
               {"'nodes[0].attempts'", "twice"});
  roadmap_case("NodeRotationHuge",
               [](std::string& text) {
                 const std::size_t at = text.find("\"rotation\":[") + 12;
                 text.insert(at, "1e300,0,0],\"x\":[");
               },
               {"nodes[0]"});
  roadmap_case(
      "NestsDeeply",
      [](std::string& text) { text.insert(1, "\"deep\":" + nested('[', ']', 1000) + ","); },
      {"64 levels"});
  roadmap_case("EdgeToAMissingNode",
               [](std::string& text) {
                 const std::size_t at = text.rfind("]}");
                 text.insert(at, ",\n[0,999999]");
               },
               {"edges[", "999999"});
  roadmap_case("IsEmpty", [](std::string& text) { text.clear(); }, {"not valid JSON"});
  return cases;
}

class HostileInput : public ::testing::TestWithParam<Case> {};

TEST_P(HostileInput, IsRefusedCleanly) {
  const Case& hostile = GetParam();
  const HostileWorkspace workspace(hostile.name);
  const Invocation run = hostile.make(workspace);
  const auto before = workspace.snapshot();
  const CommandOutput output = run_fprm(run.args, workspace.dir().string());
  EXPECT_EQ(output.exit_code, hostile.exit_code) << run.args << "\n" << output.out << output.err;
  const std::string said = output.err + output.out;
  for (const std::string& needle : run.needles)
    EXPECT_NE(said.find(needle), std::string::npos) << "missing '" << needle << "' in: " << said;
  if (hostile.exit_code == 2) {
    // One line, "fprm: ...", short whatever the input held.
    EXPECT_EQ(output.err.rfind("fprm: ", 0), 0u) << output.err;
    EXPECT_EQ(std::count(output.err.begin(), output.err.end(), '\n'), 1) << output.err;
    EXPECT_LT(output.err.size(), 1000u) << output.err.substr(0, 1000);
    EXPECT_TRUE(output.out.empty()) << output.out;
  }
  EXPECT_EQ(workspace.snapshot(), before) << "the refused run created or changed a file";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, HostileInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace fprm::test
