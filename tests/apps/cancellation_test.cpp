// Ctrl-C and SIGTERM during fprm plan and fprm sweep: the run stops with 130 or 143, writes no
// path or mesh and leaves no temporary; plan saves the roadmap it was asked to keep.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "tests/apps/cli_runner.hpp"

extern char** environ;

namespace fprm {
namespace {

namespace fs = std::filesystem;

/// A scene whose goal lies behind a wall spanning the whole workspace: plan never finds a path
/// and runs until its budget (60 s) or a signal ends it.
std::string walled_scene(const fs::path& dir) {
  fs::create_directories(dir);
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

/// Starts fprm with `arguments`, lets it run for `delay`, sends `signal_number`, and returns
/// its exit code (-1 if it did not exit normally).
int interrupted_fprm(const std::vector<std::string>& arguments, std::chrono::milliseconds delay,
                     int signal_number) {
  std::vector<std::string> words = {FPRM_EXECUTABLE};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -2;
  std::this_thread::sleep_for(delay);
  ::kill(pid, signal_number);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().string().find(".tmp.") != std::string::npos)
      found.push_back(entry.path().string());
  return found;
}

class PlanCancellation : public ::testing::TestWithParam<int> {};

TEST_P(PlanCancellation, StopsWithoutAPathAndSavesTheRoadmap) {
  const int signal_number = GetParam();
  const fs::path dir =
      fs::temp_directory_path() /
      ("fprm_cancel_plan_" + std::to_string(::getpid()) + "_" + std::to_string(signal_number));
  fs::remove_all(dir);
  const std::string scene = walled_scene(dir);
  const std::string out = (dir / "path.json").string();
  const std::string roadmap = (dir / "roadmap.json").string();
  const int code = interrupted_fprm({"plan", scene, "--quiet", "--out", out, "--roadmap", roadmap},
                                    std::chrono::milliseconds(1500), signal_number);
  EXPECT_EQ(code, signal_number == SIGINT ? 130 : 143);
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(roadmap));
  EXPECT_EQ(nlohmann::json::parse(test::slurp(roadmap))["format"], "fprm-roadmap");
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, PlanCancellation, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param == SIGINT ? std::string("Sigint")
                                                       : std::string("Sigterm");
                         });

TEST(SweepCancellation, StopsAtOnceWithoutOutput) {
  const fs::path dir =
      fs::temp_directory_path() / ("fprm_cancel_sweep_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "path.json").string();
  ASSERT_EQ(test::run_fprm("plan " + test::open_scene() + " --quiet --out " + path).exit_code, 0);
  const std::string out = (dir / "swept.off").string();
  // A fine wrap (alpha 0.3 of the margin) takes seconds: the signal comes during the work.
  const int code = interrupted_fprm({"sweep", test::open_scene(), path, "--out", out, "--alpha",
                                     "0.0012", "--frames", (dir / "frames").string()},
                                    std::chrono::milliseconds(1000), SIGTERM);
  if (code == 0) GTEST_SKIP() << "sweep finished before the signal";
  EXPECT_EQ(code, 143);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fprm
