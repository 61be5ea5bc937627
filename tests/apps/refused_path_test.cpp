// fprm bench keeps a path the validator refused, with the validator's report, and says why.

#include "apps/refused_path.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/apps/cli_runner.hpp"

namespace fprm::cli {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("fprm_refused_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
  }
};

TEST(RefusedPath, DirectorySitsBesideTheLog) {
  EXPECT_EQ(refused_directory("out/bench-slot.log"), "out/bench-slot.refused");
  EXPECT_EQ(refused_directory("bench"), "bench.refused");
}

TEST(RefusedPath, KeepsThePathAndReportAndNamesTheFirstProblem) {
  const Scratch scratch;
  const std::string path = scratch.write("path.json", "{\"waypoints\": []}\n");
  const std::string report = scratch.write(
      "out.txt",
      R"({"valid": false, "problems": [{"problem": "the step to waypoint 8 moves the plate up to )"
      R"(0.006 m, more than the resolution 0.005 m", "waypoint": 7}, {"problem": "x", )"
      R"("waypoint": 9}]})");
  const std::string kept_dir = (scratch.dir / "bench.refused").string();
  const RefusedPath refused = keep_refused_path(kept_dir, "ompl:KPIECE1", 3, path, report);
  EXPECT_EQ(refused.kept, (fs::path(kept_dir) / "ompl-KPIECE1.seed3.path.json").string());
  EXPECT_EQ(refused.first_problem,
            "waypoint 7: the step to waypoint 8 moves the plate up to 0.006 m, more than the "
            "resolution 0.005 m");
  EXPECT_EQ(test::slurp(refused.kept), test::slurp(path));
  EXPECT_EQ(test::slurp(fs::path(kept_dir) / "ompl-KPIECE1.seed3.validate.json"),
            test::slurp(report));
  EXPECT_EQ(std::distance(fs::directory_iterator(kept_dir), fs::directory_iterator()), 2);
}

TEST(RefusedPath, AnUnreadableReportOrUnwritableDirectoryIsSaidNotThrown) {
  const Scratch scratch;
  const std::string path = scratch.write("path.json", "{}");
  const std::string report = scratch.write("out.txt", "not json");
  const std::string blocker = scratch.write("file", "a file where the directory would go");
  RefusedPath refused;
  EXPECT_NO_THROW(refused = keep_refused_path(blocker + "/bench.refused", "fprm", 1, path, report));
  EXPECT_EQ(refused.first_problem, "no readable report");
  EXPECT_EQ(refused.kept.rfind("nowhere: ", 0), 0u) << refused.kept;
}

}  // namespace
}  // namespace fprm::cli
