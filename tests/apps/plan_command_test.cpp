// fprm plan and fprm validate end to end on a small open scene: a path is found, written as a
// valid fprm-path file, is the same for any thread count, and a tampered path is rejected; a saved
// roadmap (--roadmap) solves the scene again with less work and is refused for another scene.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

TEST(PlanCommand, FindsAValidPathThatTheValidatorAccepts) {
  const std::string scene = test::open_scene();
  const std::string out = (fs::temp_directory_path() / "fprm_plan_path.json").string();
  fs::remove(out);
  const auto plan = test::run_fprm("plan " + scene + " --out " + out + " --quiet");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const auto path = nlohmann::json::parse(test::slurp(out));
  EXPECT_EQ(path["format"], "fprm-path");
  ASSERT_GE(path["waypoints"].size(), 2u);
  EXPECT_EQ(path["waypoints"].front()["grasp"], nlohmann::json({0.5, 0.0, 0.0}));
  EXPECT_EQ(path["waypoints"].back()["grasp"], nlohmann::json({0.45, 0.0, 0.0}));

  const auto validate = test::run_fprm("validate " + scene + " " + out + " --json");
  ASSERT_EQ(validate.exit_code, 0) << validate.out << validate.err;
  const auto report = nlohmann::json::parse(validate.out);
  EXPECT_TRUE(report["valid"].get<bool>());
  EXPECT_LE(report["largest_step"].get<double>(), report["resolution"].get<double>());
}

TEST(PlanCommand, TheSummaryGivesTheCertifiedClearanceToFourDigits) {
  // Clearances of a few millimetres must not print as 0.00 m.
  const std::string scene = test::open_scene();
  const std::string out = (fs::temp_directory_path() / "fprm_plan_summary_path.json").string();
  fs::remove(out);
  const auto plan = test::run_fprm("plan " + scene + " --out " + out);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const auto path = nlohmann::json::parse(test::slurp(out));
  std::ostringstream expected;
  expected << "certified clearance " << std::setprecision(4)
           << path["stats"]["certified_clearance"].get<double>() << " m";
  EXPECT_NE(plan.err.find(expected.str()), std::string::npos) << expected.str() << "\n" << plan.err;
}

TEST(PlanCommand, TheSamePathForOneAndTwoThreads) {
  const std::string scene = test::open_scene();
  std::string paths[2];
  for (int threads : {1, 2}) {
    const std::string out =
        (fs::temp_directory_path() / ("fprm_plan_threads_" + std::to_string(threads) + ".json"))
            .string();
    const auto plan = test::run_fprm("plan " + scene + " --out " + out + " --quiet --threads " +
                                     std::to_string(threads));
    ASSERT_EQ(plan.exit_code, 0) << plan.err;
    paths[threads - 1] = nlohmann::json::parse(test::slurp(out))["waypoints"].dump();
  }
  EXPECT_EQ(paths[0], paths[1]);
}

// Also on one thread and two, with the same report.
TEST(PlanCommand, ValidateRejectsATamperedPath) {
  const std::string scene = test::open_scene();
  const std::string out = (fs::temp_directory_path() / "fprm_plan_tampered.json").string();
  ASSERT_EQ(test::run_fprm("plan " + scene + " --out " + out + " --quiet").exit_code, 0);
  auto path = nlohmann::json::parse(test::slurp(out));
  const std::size_t middle = path["waypoints"].size() / 2;
  // Move one waypoint's plate by 5 cm: the steps around it exceed the resolution (L/100 = 5 mm).
  path["waypoints"][middle]["translation"][2] =
      path["waypoints"][middle]["translation"][2].get<double>() + 0.05;
  std::ofstream(out) << path.dump();
  const auto validate = test::run_fprm("validate " + scene + " " + out + " --json");
  EXPECT_EQ(validate.exit_code, 5) << validate.err;
  EXPECT_FALSE(nlohmann::json::parse(validate.out)["valid"].get<bool>());
  for (const char* threads : {"1", "2"}) {
    const auto on =
        test::run_fprm("validate " + scene + " " + out + " --json --threads " + threads);
    EXPECT_EQ(on.exit_code, 5) << on.err;
    EXPECT_EQ(on.out, validate.out) << threads << " threads";
  }
}

TEST(PlanCommand, BadInputExitsTwoBeforePlanning) {
  const std::string scene = test::open_scene();
  auto run = test::run_fprm("plan " + scene + " --max-time -1");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  run = test::run_fprm("validate " + scene + " /nonexistent/path.json");
  EXPECT_EQ(run.exit_code, 2);
  const std::string path = (fs::temp_directory_path() / "fprm_plan_bad_threads.json").string();
  ASSERT_EQ(test::run_fprm("plan " + scene + " --out " + path + " --quiet").exit_code, 0);
  run = test::run_fprm("validate " + scene + " " + path + " --threads 5000");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("'--threads' = 5000"), std::string::npos) << run.err;
}

/// The open scene with `planner` merged into its planner object and the goal moved to
/// `goal_translation` if given, written to a temporary file (mesh path made absolute).
std::string open_scene_variant(const std::string& name, const nlohmann::json& planner,
                               const std::optional<nlohmann::json>& goal_translation = {}) {
  auto scene = nlohmann::json::parse(test::slurp(test::open_scene()));
  scene["obstacles"][0]["mesh"] =
      (fs::path(test::open_scene()).parent_path() / "cube.off").string();
  scene["planner"].update(planner);
  if (goal_translation) scene["goal"]["translation"] = *goal_translation;
  return test::temp_file(name, scene.dump());
}

TEST(PlanCommand, ASavedRoadmapSolvesTheSceneAgainWithFewerEquilibria) {
  // Goal 0.25 m sideways, behind the cube: the straight motion hits it, so the first run needs a
  // basic step of sampling while the second connects to the saved roadmap.
  const std::string scene =
      open_scene_variant("behind_cube.json", nlohmann::json::object(), nlohmann::json{0, 0.25, 0});
  const std::string roadmap = (fs::temp_directory_path() / "fprm_plan_roadmap.json").string();
  const std::string out = (fs::temp_directory_path() / "fprm_plan_roadmap_path.json").string();
  fs::remove(roadmap);
  nlohmann::json stats[2];
  for (int run = 0; run < 2; ++run) {
    const auto plan = test::run_fprm("plan " + scene + " --roadmap " + roadmap + " --out " + out +
                                     " --json-stats");
    ASSERT_EQ(plan.exit_code, 0) << plan.err;
    stats[run] = nlohmann::json::parse(plan.out);
    ASSERT_TRUE(fs::exists(roadmap));
    // Not a terminal: no progress line.
    EXPECT_EQ(plan.err.find('\r'), std::string::npos);
  }
  EXPECT_EQ(stats[0]["roadmap"]["loaded_nodes"], 0);
  EXPECT_EQ(stats[1]["roadmap"]["loaded_nodes"], stats[0]["nodes"]);
  EXPECT_GT(stats[0]["basic_steps"].get<int>(), 0);
  EXPECT_EQ(stats[1]["basic_steps"].get<int>(), 0);
  // The same query again: its start and goal are the saved nodes, not new copies.
  EXPECT_EQ(stats[1]["nodes"], stats[0]["nodes"]);
  EXPECT_LT(stats[1]["equilibria"].get<double>(), 0.6 * stats[0]["equilibria"].get<double>());
  EXPECT_EQ(nlohmann::json::parse(test::slurp(roadmap))["format"], "fprm-roadmap");
  const auto validate = test::run_fprm("validate " + scene + " " + out);
  EXPECT_EQ(validate.exit_code, 0) << validate.err;
  fs::remove(roadmap);
}

TEST(PlanCommand, ARoadmapOfAnotherResolutionOrADamagedOneExitsTwoNamingTheFile) {
  const std::string roadmap = (fs::temp_directory_path() / "fprm_plan_other.json").string();
  fs::remove(roadmap);
  const std::string out = (fs::temp_directory_path() / "fprm_plan_other_path.json").string();
  ASSERT_EQ(test::run_fprm("plan " + test::open_scene() + " --quiet --roadmap " + roadmap +
                           " --out " + out)
                .exit_code,
            0);
  const std::string saved = test::slurp(roadmap);
  const std::string finer = open_scene_variant("finer.json", {{"resolution", 0.004}});
  auto plan = test::run_fprm("plan " + finer + " --quiet --roadmap " + roadmap + " --out " + out);
  EXPECT_EQ(plan.exit_code, 2) << plan.err;
  EXPECT_NE(plan.err.find(roadmap), std::string::npos) << plan.err;
  EXPECT_NE(plan.err.find("built_for.resolution"), std::string::npos) << plan.err;
  EXPECT_EQ(test::slurp(roadmap), saved);  // a refused roadmap is left as it was

  std::ofstream(roadmap, std::ios::trunc) << saved.substr(0, saved.size() / 2);
  plan = test::run_fprm("plan " + test::open_scene() + " --quiet --roadmap " + roadmap);
  EXPECT_EQ(plan.exit_code, 2) << plan.err;
  EXPECT_NE(plan.err.find(roadmap), std::string::npos) << plan.err;
  fs::remove(roadmap);
}

TEST(PlanCommand, OnATerminalAProgressLineIsRedrawnAndErasedBeforeTheSummary) {
  // util-linux `script` runs the command on a pseudo-terminal (stdout and stderr both go to it).
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  const std::string scene =
      open_scene_variant("tty.json", nlohmann::json::object(), nlohmann::json{0, 0.25, 0});
  const std::string out = (fs::temp_directory_path() / "fprm_plan_tty_path.json").string();
  const std::string log = (fs::temp_directory_path() / "fprm_plan_tty.log").string();
  const std::string command = "script -qec '" + std::string(FPRM_EXECUTABLE) + " plan " + scene +
                              " --no-smooth --out " + out + "' /dev/null >" + log + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string text = test::slurp(log);
  const std::size_t line = text.find("\rfprm plan: ");
  ASSERT_NE(line, std::string::npos) << text;
  EXPECT_NE(text.find(" nodes, ", line), std::string::npos) << text;
  EXPECT_NE(text.find(" components, ", line), std::string::npos) << text;
  // Erased (carriage return, erase to end of line) before the summary line.
  const std::size_t erased = text.find("\r\x1b[Kfprm plan: solved");
  EXPECT_NE(erased, std::string::npos) << text;
  EXPECT_LT(line, erased);
  fs::remove(log);
}

}  // namespace
}  // namespace fprm
