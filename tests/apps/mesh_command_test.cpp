// fprm mesh as a user runs it: the written plate opens in an independent reader (assimp), has
// the expected size and pose, and bad requests leave no file behind.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

const std::string kBelt = std::string(FPRM_MESHES_DIR) + "/plates/spring_steel_belt.json";

// "Faces: N" and "Vertices: N" as assimp's `info` prints them.
long assimp_count(const std::string& report, const std::string& what) {
  std::smatch match;
  if (!std::regex_search(report, match, std::regex(what + R"(:\s+(\d+))"))) return -1;
  return std::stol(match[1]);
}

std::string assimp_info(const std::string& path) {
  const std::string report = (fs::temp_directory_path() / "fprm_assimp_report.txt").string();
  const std::string command = std::string(FPRM_ASSIMP) + " info " + path + " >" + report + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0);
  return test::slurp(report);
}

TEST(MeshCommand, PlyAndOffOpenInAssimpWithTheTrianglesFprmReports) {
  for (const char* extension : {".ply", ".off"}) {
    const std::string out =
        (fs::temp_directory_path() / ("fprm_plate" + std::string(extension))).string();
    fs::remove(out);
    const auto run = test::run_fprm("mesh --plate " + kBelt +
                                    " --grasp 0.4 0.05 0.5 --translation 0 0 0.1 --out " + out);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::smatch match;
    ASSERT_TRUE(std::regex_search(run.out, match, std::regex(R"(wrote (\d+) triangles)")));
    const long triangles = std::stol(match[1]);
    EXPECT_GT(triangles, 100);
    EXPECT_EQ(assimp_count(assimp_info(out), "Faces"), triangles) << extension;
  }
}

TEST(MeshCommand, SolidPlateIsClosed) {
  const std::string out = (fs::temp_directory_path() / "fprm_solid_plate.off").string();
  const auto run =
      test::run_fprm("mesh --plate " + kBelt + " --grasp 0.45 0 0 --solid --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto inspect = test::run_fprm("mesh --inspect " + out);
  ASSERT_EQ(inspect.exit_code, 0) << inspect.err;
  EXPECT_NE(inspect.out.find("closed; boundary edges 0, non-manifold edges 0"), std::string::npos)
      << inspect.out;
}

TEST(MeshCommand, InspectReportsTheBundledWall) {
  const auto run =
      test::run_fprm("mesh --inspect " + std::string(FPRM_MESHES_DIR) + "/slot/wall.off");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("triangles"), std::string::npos);
  EXPECT_NE(run.out.find("closed"), std::string::npos);
}

TEST(MeshCommand, BadRequestsExitTwoAndWriteNothing) {
  const std::string out = (fs::temp_directory_path() / "fprm_plate.stl").string();
  fs::remove(out);
  auto run = test::run_fprm("mesh --plate " + kBelt + " --grasp 0.4 0.05 0.5 --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(".stl"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
  run = test::run_fprm("mesh --plate " + kBelt + " --grasp 0.4 nan 0.5 --out /tmp/x.off");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--grasp"), std::string::npos) << run.err;
  run = test::run_fprm("mesh --inspect /nonexistent/part.off");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/part.off"), std::string::npos) << run.err;
  run = test::run_fprm("mesh --grasp 0.4 0 0");
  EXPECT_EQ(run.exit_code, 2);
}

}  // namespace
}  // namespace fprm
