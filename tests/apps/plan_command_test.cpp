// fprm plan and fprm validate end to end on a small open scene: a path is found, written as a
// valid fprm-path file, is the same for any thread count, and a tampered path is rejected.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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
}

TEST(PlanCommand, BadInputExitsTwoBeforePlanning) {
  const std::string scene = test::open_scene();
  auto run = test::run_fprm("plan " + scene + " --max-time -1");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  run = test::run_fprm("validate " + scene + " /nonexistent/path.json");
  EXPECT_EQ(run.exit_code, 2);
}

}  // namespace
}  // namespace fprm
