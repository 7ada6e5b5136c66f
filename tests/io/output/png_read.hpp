#pragma once
/// Reads a PNG back with libpng's own simplified API (not pkmfe's code), for the image tests.
#include <png.h>

#include <cstdint>
#include <cstring>
#include <pkmfe/io/output/png.hpp>
#include <string>
#include <vector>

namespace pkmfe::test {

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, 3 bytes per pixel
  std::string error;              ///< empty on success
  Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return Rgb{rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

inline PngImage read_png_file(const std::string& path) {
  PngImage out;
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    out.error = img.message;
    return out;
  }
  img.format = PNG_FORMAT_RGB;
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) {
    out.error = img.message;
    png_image_free(&img);
    return out;
  }
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  return out;
}

}  // namespace pkmfe::test
