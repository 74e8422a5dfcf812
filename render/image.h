#pragma once
// RGBA images, top row first, and their PNG files.
#include <cstdint>
#include <string>
#include <vector>

#include "render/color.h"

namespace fieldcov::render {

/// An 8-bit RGBA image; row 0 is the top of the picture.
struct Image {
  int width = 0;                   ///< pixels
  int height = 0;                  ///< pixels
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, top row first

  /// Colour of pixel (x, y), y = 0 at the top.
  Rgba at(int x, int y) const {
    const std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    return {p[0], p[1], p[2], p[3]};
  }
};

/// Encodes `image` as PNG bytes (stb_image_write).
std::string encode_png(const Image& image);
/// Writes `image` as a PNG file atomically; throws std::runtime_error when it cannot.
void write_png(const std::string& path, const Image& image);

}  // namespace fieldcov::render
