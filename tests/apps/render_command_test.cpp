// fprm render end to end: the PNG has the asked size, shows the plate colours, changes with the
// path, writes one frame per drawn configuration, and bad input exits 2 leaving no file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "fprm/io/png_file.hpp"
#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("fprm_render_" + name)).string();
}

// The planned path of test::open_scene(), planned once for the whole suite.
const std::string& planned_path() {
  static const std::string path = [] {
    const std::string out = temp_path("path.json");
    const auto plan = test::run_fprm("plan " + test::open_scene() + " --out " + out + " --quiet");
    EXPECT_EQ(plan.exit_code, 0) << plan.err;
    return out;
  }();
  return path;
}

// Pixels clearly blue (the start plate) and clearly orange (the goal plate).
struct ColourCounts {
  std::size_t distinct = 0, blue = 0, orange = 0;
};

ColourCounts count_colours(const RgbImage& image) {
  ColourCounts counts;
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
      if (p[2] > p[0] + 60) ++counts.blue;
      if (p[0] > p[2] + 60 && p[0] > p[1] + 20) ++counts.orange;
    }
  counts.distinct = colours.size();
  return counts;
}

TEST(RenderCommand, StartAndGoalPictureHasTheAskedSizeAndBothPlateColours) {
  const std::string out = temp_path("start_goal.png");
  fs::remove(out);
  const auto render =
      test::run_fprm("render " + test::open_scene() + " --out " + out + " --size 160x120");
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const RgbImage image = read_png(out);
  EXPECT_EQ(image.width, 160);
  EXPECT_EQ(image.height, 120);
  const ColourCounts counts = count_colours(image);
  EXPECT_GT(counts.distinct, 50u);
  EXPECT_GT(counts.blue, 100u);
  EXPECT_GT(counts.orange, 100u);
}

TEST(RenderCommand, PathPictureChangesWhenThePathChanges) {
  const std::string out = temp_path("path.png");
  const auto render = test::run_fprm("render " + test::open_scene() + " --path " + planned_path() +
                                     " --out " + out + " --size 160x120 --frames 2");
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const RgbImage original = read_png(out);
  EXPECT_EQ(original.width, 160);
  EXPECT_GT(count_colours(original).blue, 100u);

  // The same path with every intermediate waypoint lifted by 3 cm.
  auto path = nlohmann::json::parse(test::slurp(planned_path()));
  auto& waypoints = path["waypoints"];
  ASSERT_GE(waypoints.size(), 3u);
  for (std::size_t i = 1; i + 1 < waypoints.size(); ++i)
    waypoints[i]["translation"][2] = waypoints[i]["translation"][2].get<double>() + 0.03;
  const std::string lifted = test::temp_file("render_lifted.json", path.dump());
  const std::string out_lifted = temp_path("path_lifted.png");
  ASSERT_EQ(test::run_fprm("render " + test::open_scene() + " --path " + lifted + " --out " +
                           out_lifted + " --size 160x120 --frames 2")
                .exit_code,
            0);
  const RgbImage changed = read_png(out_lifted);
  ASSERT_EQ(changed.pixels.size(), original.pixels.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < original.pixels.size(); i += 3)
    differing += original.pixels[i] != changed.pixels[i] ||
                 original.pixels[i + 1] != changed.pixels[i + 1] ||
                 original.pixels[i + 2] != changed.pixels[i + 2];
  EXPECT_GT(differing, 200u);

  // Same input, same bytes.
  ASSERT_EQ(test::run_fprm("render " + test::open_scene() + " --path " + planned_path() +
                           " --out " + out + " --size 160x120 --frames 2")
                .exit_code,
            0);
  EXPECT_EQ(read_png(out).pixels, original.pixels);
}

TEST(RenderCommand, EachFrameWritesOnePicturePerDrawnConfiguration) {
  const fs::path frames = temp_path("frames");
  fs::remove_all(frames);
  const std::string out = temp_path("frames.png");
  const auto render =
      test::run_fprm("render " + test::open_scene() + " --path " + planned_path() + " --out " +
                     out + " --size 80x60 --frames 2 --each-frame " + frames.string());
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const std::size_t waypoints =
      nlohmann::json::parse(test::slurp(planned_path()))["waypoints"].size();
  const std::size_t expected = std::min<std::size_t>(4, waypoints);
  for (std::size_t i = 0; i < expected; ++i) {
    const fs::path frame = frames / ("frame_00" + std::to_string(i) + ".png");
    ASSERT_TRUE(fs::exists(frame)) << frame;
    EXPECT_EQ(read_png(frame.string()).height, 60);
  }
  EXPECT_FALSE(fs::exists(frames / ("frame_00" + std::to_string(expected) + ".png")));
  // The first frame shows only the start plate: blue, no orange.
  const ColourCounts first = count_colours(read_png((frames / "frame_000.png").string()));
  EXPECT_GT(first.blue, 20u);
  EXPECT_EQ(first.orange, 0u);
}

TEST(RenderCommand, BadInputExitsTwoAndLeavesNoFile) {
  const std::string scene = test::open_scene();
  const std::string out = temp_path("bad.png");
  const fs::path frames = temp_path("bad_frames");
  fs::remove(out);
  fs::remove_all(frames);
  for (const std::string& arguments :
       {"--out " + out + " --size 0x120", "--out " + out + " --size 160by120",
        "--out " + out + " --size 100000x2", "--out " + out + " --frames -1",
        "--out " + out + " --path " + temp_path("no_such_path.json"),
        "--out " + temp_path("no_such_dir") + "/x.png --each-frame " + frames.string(),
        "--out " + out + " --path " + scene,
        "--out " + fs::temp_directory_path().string() + " --each-frame " + frames.string()}) {
    const auto render = test::run_fprm("render " + scene + " " + arguments);
    EXPECT_EQ(render.exit_code, 2) << arguments << "\n" << render.err;
    EXPECT_NE(render.err.find("fprm: "), std::string::npos) << render.err;
    EXPECT_FALSE(fs::exists(out)) << arguments;
    EXPECT_FALSE(fs::exists(frames)) << arguments;
  }
}

}  // namespace
}  // namespace fprm
