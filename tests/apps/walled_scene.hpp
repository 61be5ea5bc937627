#pragma once
// A scene fprm plan never solves, for tests that need a plan still at work when they act.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace fprm::test {

/// A scene whose goal lies behind a wall spanning the whole workspace: plan never finds a path
/// and runs until its budget (60 s) or a signal ends it.
inline std::string walled_scene(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "wall.off") << "OFF\n8 12 0\n"
                                     "0.1 -3 -3\n0.15 -3 -3\n0.15 3 -3\n0.1 3 -3\n"
                                     "0.1 -3 3\n0.15 -3 3\n0.15 3 3\n0.1 3 3\n"
                                     "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
                                     "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
  const nlohmann::json scene = {
      {"format", "fprm-scene"},
      {"version", 1},
      {"plate",
       {{"length", 0.5}, {"width", 0.06}, {"thickness", 0.0005}, {"material", "spring_steel"}}},
      {"obstacles", {{{"mesh", "wall.off"}}}},
      {"workspace", {{"min", {-1, -1, -1}}, {"max", {1, 1, 1}}}},
      {"start", {{"grasp", {0.5, 0, 0}}, {"translation", {-0.9, 0, 0}}, {"rotation", {0, 0, 0}}}},
      {"goal", {{"grasp", {0.5, 0, 0}}, {"translation", {0.4, 0, 0}}, {"rotation", {0, 0, 0}}}},
      {"planner", {{"seed", 1}, {"max_time", 60}}}};
  std::ofstream(dir / "scene.json") << scene.dump();
  return (dir / "scene.json").string();
}

}  // namespace fprm::test
