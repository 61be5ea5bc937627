// fprm plan on the bundled scenes end to end (the acceptance in CI): each is solved within the
// scenes' own 60 s budget (scaled under sanitizers, tests/support/sanitizer_scale.hpp) and fprm
// validate accepts the path; the box scene — solved by edge turns and slides run in parallel —
// gives the same path for one and two threads.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/cli_runner.hpp"
#include "tests/support/sanitizer_scale.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

std::string bundled_scene(const std::string& name) {
  return std::string(FPRM_MESHES_DIR) + "/" + name + "/scene.json";
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("fprm_bundled_" + name + ".json")).string();
}

class BundledPlan : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledPlan, IsSolvedAndTheValidatorAcceptsThePath) {
  const std::string scene = bundled_scene(GetParam());
  const std::string out = temp_path(GetParam());
  fs::remove(out);
  const auto plan = test::run_fprm("plan " + scene + " --out " + out + " --quiet" +
                                   test::scaled_max_time_flag(scene));
  ASSERT_EQ(plan.exit_code, 0) << plan.out << plan.err;
  const auto validate = test::run_fprm("validate " + scene + " " + out + " --json");
  ASSERT_EQ(validate.exit_code, 0) << validate.out << validate.err;
  const auto report = nlohmann::json::parse(validate.out);
  EXPECT_TRUE(report["valid"].get<bool>());
  EXPECT_LE(report["largest_step"].get<double>(), report["resolution"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Meshes, BundledPlan, ::testing::Values("pipes", "box", "slot"));

TEST(BundledPlan, BoxGivesTheSamePathForOneAndTwoThreads) {
  std::string waypoints[2];
  for (int threads : {1, 2}) {
    const std::string out = temp_path("box_threads_" + std::to_string(threads));
    const auto plan =
        test::run_fprm("plan " + bundled_scene("box") + " --out " + out + " --quiet --threads " +
                       std::to_string(threads) + test::scaled_max_time_flag(bundled_scene("box")));
    ASSERT_EQ(plan.exit_code, 0) << plan.err;
    waypoints[threads - 1] = nlohmann::json::parse(test::slurp(out))["waypoints"].dump();
  }
  EXPECT_EQ(waypoints[0], waypoints[1]);
}

}  // namespace
}  // namespace fprm
