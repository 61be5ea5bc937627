#pragma once
/// 8-bit RGB images and their PNG files (libpng's simplified API, so no setjmp in our code).

#include <cstdint>
#include <string>
#include <vector>

namespace fprm {

/// A width x height picture, rows top to bottom, 3 bytes (R, G, B) per pixel, sRGB-encoded.
/// Plain value.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< size 3 * width * height, row-major

  RgbImage() = default;
  /// A width x height image filled with black. Precondition: width, height >= 0.
  RgbImage(int width, int height);

  std::uint8_t* pixel(int x, int y) { return &pixels[3 * (std::size_t(y) * width + x)]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &pixels[3 * (std::size_t(y) * width + x)];
  }
};

/// Writes `image` as an 8-bit RGB PNG, atomically (io/atomic_file.hpp): on any failure `path` is
/// untouched and no temporary remains. Throws InputError naming `path` when the file cannot be
/// written, std::invalid_argument for an empty image or a pixel buffer of the wrong size.
void write_png(const std::string& path, const RgbImage& image);

/// Reads any PNG that libpng reads, converted to 8-bit RGB (alpha composited on black). Throws
/// InputError naming `path` when it cannot be read or is not a PNG.
RgbImage read_png(const std::string& path);

}  // namespace fprm
