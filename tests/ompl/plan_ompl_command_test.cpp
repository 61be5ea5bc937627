// fprm plan --planner ompl:NAME end to end on the small open scene: RRTConnect finds paths for
// most seeds and fprm validate accepts every one; unknown planner names and bad planner
// parameters are refused (exit 2);
// Ctrl-C stops an OMPL planner at work without writing a path.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_runner.hpp"
#include "tests/apps/interrupted_run.hpp"
#include "tests/apps/walled_scene.hpp"
#include "tests/support/sanitizer_scale.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

TEST(PlanOmplCommand, RrtConnectPathsPassTheValidatorForMostSeeds) {
  const std::string scene = test::open_scene();
  // Fewer seeds under sanitizers, where each run is some 25 times slower; the budget scales.
  const int seeds = test::case_count(4, 2);
  int solved = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::string out =
        (fs::temp_directory_path() / ("fprm_ompl_plan_" + std::to_string(seed) + ".json")).string();
    fs::remove(out);
    const auto plan = test::run_fprm("plan " + scene + " --planner ompl:RRTConnect --seed " +
                                     std::to_string(seed) + " --max-time " +
                                     std::to_string(test::time_budget(120)) + " --quiet --out " +
                                     out + " --json-stats");
    ASSERT_TRUE(plan.exit_code == 0 || plan.exit_code == 3) << plan.err;
    const auto stats = nlohmann::json::parse(plan.out);
    EXPECT_EQ(stats["planner"], "ompl:RRTConnect");
    if (plan.exit_code != 0) continue;
    ++solved;
    EXPECT_EQ(stats["status"], "solved");
    const auto validate = test::run_fprm("validate " + scene + " " + out + " --json");
    ASSERT_EQ(validate.exit_code, 0) << validate.out << validate.err;
    EXPECT_TRUE(nlohmann::json::parse(validate.out)["valid"].get<bool>());
  }
  EXPECT_GE(solved, seeds - 1) << "of " << seeds << " seeds";
}

TEST(PlanOmplCommand, UnknownPlannerNamesExitTwoNamingThem) {
  const std::string scene = test::open_scene();
  auto run = test::run_fprm("plan " + scene + " --planner ompl:NoSuchPlanner");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("ompl:NoSuchPlanner"), std::string::npos) << run.err;
  run = test::run_fprm("plan " + scene + " --planner rrt");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("rrt"), std::string::npos) << run.err;
  run = test::run_fprm("bench " + scene + " --planners fprm,ompl:Nope --runs 1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("ompl:Nope"), std::string::npos) << run.err;
}

TEST(PlanOmplCommand, FprmOnlyFlagsAreRefusedWithOmplPlanners) {
  const std::string scene = test::open_scene();
  const auto run = test::run_fprm("plan " + scene + " --planner ompl:PRM --rigid");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--rigid"), std::string::npos) << run.err;
}

TEST(PlanOmplCommand, PlannerParametersReachThePlannerAndTheStatistics) {
  const std::string scene = test::open_scene();
  const std::string out =
      (fs::temp_directory_path() / ("fprm_ompl_param_" + std::to_string(::getpid()) + ".json"))
          .string();
  const auto plan = test::run_fprm("plan " + scene +
                                   " --planner ompl:RRTConnect --planner-param range=0.25 "
                                   "--max-time 0.5 --quiet --no-smooth --json-stats --out " +
                                   out);
  ASSERT_TRUE(plan.exit_code == 0 || plan.exit_code == 3) << plan.err;
  const auto stats = nlohmann::json::parse(plan.out);
  EXPECT_EQ(std::stod(stats["planner_settings"]["range"].get<std::string>()), 0.25);
  EXPECT_TRUE(stats["planner_settings"].contains("intermediate_states")) << stats.dump();
  fs::remove(out);
}

TEST(PlanOmplCommand, BadPlannerParametersExitTwoNamingThem) {
  const std::string scene = test::open_scene();
  const std::string plan = "plan " + scene + " --planner ompl:RRTConnect --planner-param ";
  for (const auto& [given, named] :
       std::vector<std::pair<std::string, std::string>>{{"rnge=0.1", "'rnge'"},
                                                        {"range=abc", "'abc'"},
                                                        {"range", "NAME=VALUE"},
                                                        {"=0.1", "NAME=VALUE"}}) {
    const auto run = test::run_fprm(plan + given);
    EXPECT_EQ(run.exit_code, 2) << given << "\n" << run.err;
    EXPECT_NE(run.err.find(named), std::string::npos) << given << "\n" << run.err;
  }
  const auto fprm = test::run_fprm("plan " + scene + " --planner-param range=0.1");
  EXPECT_EQ(fprm.exit_code, 2);
  EXPECT_NE(fprm.err.find("--planner-param"), std::string::npos) << fprm.err;
}

TEST(PlanOmplCommand, SigintStopsThePlannerWithoutAPath) {
  const fs::path dir =
      fs::temp_directory_path() / ("fprm_ompl_cancel_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string scene = test::walled_scene(dir);
  const std::string out = (dir / "path.json").string();
  const test::Interrupted run = test::interrupted_fprm(
      {"plan", scene, "--planner", "ompl:RRTConnect", "--quiet", "--out", out},
      std::chrono::milliseconds(1000), SIGINT);
  ASSERT_TRUE(run.signalled);
  EXPECT_EQ(run.exit_code, 130);
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fprm
