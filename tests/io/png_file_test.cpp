#include "fprm/io/png_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fprm/geometry/input_error.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("fprm_png_file_test_" + name);
}

// Every byte different from its neighbours, so a swapped channel or row shows.
RgbImage pattern(int width, int height) {
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(7 * x + y);
      p[1] = static_cast<std::uint8_t>(3 * y + 11 * x + 1);
      p[2] = static_cast<std::uint8_t>(x * y + 5);
    }
  return image;
}

TEST(PngFile, RoundTripKeepsSizeAndEveryByte) {
  const fs::path path = scratch("round_trip.png");
  const RgbImage image = pattern(37, 21);
  write_png(path.string(), image);
  const RgbImage back = read_png(path.string());
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.pixels, image.pixels);
  fs::remove(path);
}

TEST(PngFile, StartsWithThePngSignature) {
  const fs::path path = scratch("signature.png");
  write_png(path.string(), pattern(4, 3));
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  fs::remove(path);
}

TEST(PngFile, UnwritableTargetThrowsAndLeavesNothing) {
  const fs::path directory = scratch("missing_directory");
  fs::remove_all(directory);
  EXPECT_THROW(write_png((directory / "a.png").string(), pattern(4, 3)), InputError);
  EXPECT_FALSE(fs::exists(directory));
}

TEST(PngFile, FailedWriteKeepsThePreviousFile) {
  const fs::path path = scratch("kept.png");
  write_png(path.string(), pattern(5, 5));
  RgbImage broken(5, 5);
  broken.pixels.pop_back();
  EXPECT_THROW(write_png(path.string(), broken), std::invalid_argument);
  EXPECT_EQ(read_png(path.string()).pixels, pattern(5, 5).pixels);
  fs::remove(path);
}

TEST(PngFile, EmptyImageIsRejected) {
  EXPECT_THROW(write_png(scratch("empty.png").string(), RgbImage()), std::invalid_argument);
  EXPECT_FALSE(fs::exists(scratch("empty.png")));
}

TEST(PngFile, ReadingANonPngNamesTheFile) {
  const fs::path path = scratch("not_a.png");
  std::ofstream(path) << "this is text";
  try {
    read_png(path.string());
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  fs::remove(path);
  EXPECT_THROW(read_png(scratch("does_not_exist.png").string()), InputError);
}

}  // namespace
}  // namespace fprm
