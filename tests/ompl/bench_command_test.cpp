// fprm bench writes OMPL benchmark logs that OMPL's own ompl_benchmark_statistics loads into a
// SQLite database, read back here with Python's sqlite3: one experiment, every planner's runs
// with their properties.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

/// Runs `command` in a shell; its stdout.
std::string shell_output(const std::string& command) {
  const fs::path out =
      fs::temp_directory_path() / ("fprm_bench_shell_" + std::to_string(::getpid()));
  const int status = std::system((command + " >" + out.string() + " 2>&1").c_str());
  std::string text = test::slurp(out);
  fs::remove(out);
  EXPECT_EQ(status, 0) << command << "\n" << text;
  return text;
}

TEST(BenchCommand, LogLoadsIntoOmplsDatabase) {
  const fs::path dir =
      fs::temp_directory_path() / ("fprm_bench_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "open.log").string(), db = (dir / "open.db").string();
  const auto bench =
      test::run_fprm("bench " + test::open_scene() +
                     " --planners fprm,ompl:RRTConnect --runs 2 --max-time 60 --out " + log);
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_NE(bench.err.find("[4/4]"), std::string::npos) << bench.err;  // progress
  EXPECT_NE(bench.out.find("open_scene,fprm,2,"), std::string::npos) << bench.out;

  shell_output(std::string(FPRM_OMPL_BENCHMARK_STATISTICS) + " " + log + " -d " + db);
  const std::string query = R"(import json, sqlite3, sys
c = sqlite3.connect(sys.argv[1])
rows = c.execute('SELECT plannerConfigs.name, runs.seed, runs.solved, runs.status, runs.time, '
                 'runs.graph_states, runs.equilibria_solved, runs.collision_checks, '
                 'runs.correct_solution, runs.solution_length, runs.waypoints '
                 'FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id').fetchall()
experiments = c.execute('SELECT name, timelimit, runcount FROM experiments').fetchall()
settings = dict(c.execute('SELECT name, settings FROM plannerConfigs').fetchall())
print(json.dumps({'runs': rows, 'experiments': experiments, 'settings': settings})))";
  const fs::path script = dir / "query.py";
  std::ofstream(script) << query;
  const auto db_json = nlohmann::json::parse(
      shell_output(std::string(FPRM_PYTHON3) + " " + script.string() + " " + db));
  ASSERT_EQ(db_json["experiments"].size(), 1u);
  EXPECT_EQ(db_json["experiments"][0][0], "open_scene");
  EXPECT_EQ(db_json["experiments"][0][1], 60.0);
  EXPECT_EQ(db_json["experiments"][0][2], 2);
  ASSERT_EQ(db_json["runs"].size(), 4u);
  // Each planner's settings, as OMPL's own logs give a planner's parameters.
  const std::string fprm_settings = db_json["settings"]["fprm"];
  EXPECT_NE(fprm_settings.find("resolution = "), std::string::npos) << fprm_settings;
  EXPECT_NE(fprm_settings.find("poses_per_grasp = 200"), std::string::npos) << fprm_settings;
  EXPECT_NE(fprm_settings.find("sampler = grasp"), std::string::npos) << fprm_settings;
  EXPECT_NE(fprm_settings.find("tree_share = 0.5"), std::string::npos) << fprm_settings;
  const std::string rrt_settings = db_json["settings"]["ompl:RRTConnect"];
  EXPECT_NE(rrt_settings.find("range = "), std::string::npos) << rrt_settings;
  int fprm_solved = 0;
  for (const auto& run : db_json["runs"]) {
    const std::string planner = run[0];
    EXPECT_TRUE(planner == "fprm" || planner == "ompl:RRTConnect") << planner;
    EXPECT_TRUE(run[1] == 1 || run[1] == 2);
    EXPECT_GT(run[4].get<double>(), 0.0);  // time
    EXPECT_GT(run[6].get<int>(), 0);       // equilibria solved
    EXPECT_GT(run[7].get<int>(), 0);       // collision checks
    if (run[2] == 1) {
      EXPECT_EQ(run[3], 6);                                   // "Exact solution"
      EXPECT_EQ(run[8], 1) << planner << " seed " << run[1];  // the validator's verdict
      EXPECT_GT(run[9].get<double>(), 0.0);
      EXPECT_GE(run[10].get<int>(), 2);
      fprm_solved += planner == "fprm";
    }
  }
  EXPECT_EQ(fprm_solved, 2);  // fprm plans the open scene in well under a second
  fs::remove_all(dir);
}

TEST(BenchCommand, RunsThatFindNoPathAreRecordedToo) {
  const fs::path log =
      fs::temp_directory_path() / ("fprm_bench_timeout_" + std::to_string(::getpid()) + ".log");
  const auto bench =
      test::run_fprm("bench " + test::open_scene() +
                     " --planners ompl:RRTConnect --runs 2 --max-time 1e-6 --out " + log.string());
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const std::string text = test::slurp(log);
  EXPECT_NE(text.find("2 runs\n"), std::string::npos) << text;
  EXPECT_NE(text.find("ompl:RRTConnect\n"), std::string::npos) << text;
  EXPECT_NE(bench.out.find("open_scene,ompl:RRTConnect,2,0,0,"), std::string::npos) << bench.out;
  fs::remove(log);
}

// One planner under two settings is two planners of the log, each run with its parameters.
TEST(BenchCommand, PlannerParametersMakeConfigurationsOfTheirOwn) {
  const fs::path dir =
      fs::temp_directory_path() / ("fprm_bench_spec_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "open.log").string();
  const auto bench = test::run_fprm(
      "bench " + test::open_scene() +
      " --planners ompl:RRTConnect:range=0.3:intermediate_states=0,ompl:RRTConnect --runs 1 "
      "--max-time 20 --out " +
      log);
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const std::string text = test::slurp(log);
  EXPECT_NE(text.find("ompl:RRTConnect:range=0.3:intermediate_states=0\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("ompl:RRTConnect\n"), std::string::npos) << text;
  EXPECT_NE(bench.out.find("open_scene,ompl:RRTConnect:range=0.3:intermediate_states=0,1,"),
            std::string::npos)
      << bench.out;
  fs::remove_all(dir);
}

TEST(BenchCommand, BadPlannerParametersExitTwoBeforeAnyRun) {
  for (const std::string planners :
       {"ompl:RRTConnect:rnge=1", "ompl:RRTConnect:range", "fprm:range=1", "ompl:PRM:range=1"}) {
    const auto bench =
        test::run_fprm("bench " + test::open_scene() + " --planners " + planners + " --runs 1");
    EXPECT_EQ(bench.exit_code, 2) << planners << "\n" << bench.err;
    EXPECT_NE(bench.err.find(planners), std::string::npos) << bench.err;
    EXPECT_EQ(bench.err.find("[1/"), std::string::npos) << bench.err;  // no run started
  }
}

}  // namespace
}  // namespace fprm
