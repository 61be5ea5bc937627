// Ctrl-C and SIGTERM during fprm plan, fprm sweep and fprm bench, sent once the command is at
// work: the run stops with 130 or 143, writes no path or mesh and leaves no temporary; plan saves
// the roadmap it was asked to keep; bench's log holds exactly the runs that finished.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "tests/apps/cli_runner.hpp"
#include "tests/apps/interrupted_run.hpp"
#include "tests/apps/walled_scene.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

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
  const std::string scene = test::walled_scene(dir);
  const std::string out = (dir / "path.json").string();
  const std::string roadmap = (dir / "roadmap.json").string();
  const test::Interrupted run =
      test::interrupted_fprm({"plan", scene, "--quiet", "--out", out, "--roadmap", roadmap},
                             std::chrono::milliseconds(1000), signal_number);
  ASSERT_TRUE(run.signalled);
  EXPECT_EQ(run.exit_code, signal_number == SIGINT ? 130 : 143);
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
  const test::Interrupted run =
      test::interrupted_fprm({"sweep", test::open_scene(), path, "--out", out, "--alpha", "0.0012",
                              "--frames", (dir / "frames").string()},
                             std::chrono::milliseconds(1000), SIGTERM);
  if (run.exit_code == 0) GTEST_SKIP() << "sweep finished before the signal";
  EXPECT_EQ(run.exit_code, 143);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

/// The run lines of every planner in an OMPL benchmark log, checked for completeness: each
/// planner's "N runs" is followed by N lines of one value per property and then ".".
std::vector<std::size_t> complete_runs_per_planner(const std::string& log) {
  std::istringstream in(log);
  std::vector<std::size_t> runs;
  std::string line;
  std::size_t properties = 0;
  while (std::getline(in, line)) {
    const auto number = [&line] { return std::stoul(line.substr(0, line.find(' '))); };
    if (line.find(" properties for each run") != std::string::npos) properties = number();
    if (line.size() < 5 || line.compare(line.size() - 5, 5, " runs") != 0) continue;
    runs.push_back(number());
    for (std::size_t r = 0; r < runs.back(); ++r) {
      if (!std::getline(in, line)) return {};
      std::size_t fields = 0;
      for (std::size_t at = line.find("; "); at != std::string::npos; at = line.find("; ", at + 2))
        ++fields;
      if (fields != properties) return {};
    }
    if (!std::getline(in, line) || line != ".") return {};
  }
  return runs;
}

TEST(BenchCancellation, StopsTheRunInProgressAndKeepsTheFinishedRuns) {
  const fs::path dir =
      fs::temp_directory_path() / ("fprm_cancel_bench_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string scene = test::walled_scene(dir);
  const fs::path log = dir / "bench.log";
  const int runs = 50;
  // Each run ends at its 1 s budget; the signal comes once the first one is in the log.
  const test::Interrupted run = test::interrupted_fprm(
      {"bench", scene, "--planners", "fprm", "--runs", std::to_string(runs), "--max-time", "1",
       "--out", log.string()},
      std::chrono::milliseconds(500), SIGINT, [&log] { return fs::exists(log); });
  ASSERT_TRUE(run.signalled);
  EXPECT_EQ(run.exit_code, 130);
  const std::vector<std::size_t> recorded = complete_runs_per_planner(test::slurp(log));
  ASSERT_EQ(recorded.size(), 1u) << test::slurp(log);
  EXPECT_GE(recorded[0], 1u);
  EXPECT_LT(recorded[0], std::size_t(runs));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

TEST(BenchCancellation, WritesNoLogWhenNoRunFinished) {
  const fs::path dir =
      fs::temp_directory_path() / ("fprm_cancel_bench_none_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string scene = test::walled_scene(dir);
  const fs::path log = dir / "bench.log";
  const test::Interrupted run =
      test::interrupted_fprm({"bench", scene, "--planners", "fprm", "--runs", "2", "--max-time",
                              "60", "--out", log.string()},
                             std::chrono::milliseconds(1000), SIGTERM);
  ASSERT_TRUE(run.signalled);
  EXPECT_EQ(run.exit_code, 143);
  EXPECT_FALSE(fs::exists(log));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fprm
