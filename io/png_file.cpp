#include "fprm/io/png_file.hpp"

#include <png.h>

#include <stdexcept>

#include "fprm/geometry/input_error.hpp"
#include "fprm/io/atomic_file.hpp"

namespace fprm {

namespace {

// png_image owns libpng state until png_image_free; this releases it on every exit path.
struct PngImageGuard {
  png_image& image;
  ~PngImageGuard() { png_image_free(&image); }
};

png_image rgb_header(int width, int height) {
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  header.width = static_cast<png_uint_32>(width);
  header.height = static_cast<png_uint_32>(height);
  header.format = PNG_FORMAT_RGB;
  return header;
}

}  // namespace

RgbImage::RgbImage(int width_, int height_)
    : width(width_), height(height_), pixels(3 * std::size_t(width_) * std::size_t(height_), 0) {}

void write_png(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("write_png: the image is empty");
  if (image.pixels.size() != 3 * std::size_t(image.width) * std::size_t(image.height))
    throw std::invalid_argument("write_png: the pixel buffer does not match width x height");
  png_image header = rgb_header(image.width, image.height);
  PngImageGuard guard{header};
  // First call asks for the encoded size, the second encodes; both in memory, so the file
  // itself is written in one atomic step.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&header, nullptr, &size, 0, image.pixels.data(), 0, nullptr))
    throw std::runtime_error(std::string("libpng: ") + header.message);
  std::vector<char> encoded(size);
  if (!png_image_write_to_memory(&header, encoded.data(), &size, 0, image.pixels.data(), 0,
                                 nullptr))
    throw std::runtime_error(std::string("libpng: ") + header.message);
  write_file_atomically(
      path,
      [&](std::ostream& out) { out.write(encoded.data(), static_cast<std::streamsize>(size)); },
      true);
}

RgbImage read_png(const std::string& path) {
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  PngImageGuard guard{header};
  if (!png_image_begin_read_from_file(&header, path.c_str()))
    throw InputError(path, "", "", std::string("cannot read the PNG: ") + header.message);
  header.format = PNG_FORMAT_RGB;
  RgbImage image(static_cast<int>(header.width), static_cast<int>(header.height));
  const png_color black{0, 0, 0};
  if (!png_image_finish_read(&header, &black, image.pixels.data(), 0, nullptr))
    throw InputError(path, "", "", std::string("cannot decode the PNG: ") + header.message);
  return image;
}

}  // namespace fprm
