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

/// How a PNG is compressed.
enum class PngCompression : unsigned char {
  /// stb_image_write's encoder: every row tried with all five filters, its own deflate at level
  /// 8. Slow (about 0.1 s for an 800 x 880 picture) but the bytes every frame has always had.
  Standard,
  /// No row filter and zlib's fastest deflate: about ten times faster, files about as small
  /// for fieldcov's flat-coloured pictures. The train figures use it (written once per run).
  Fast,
};

/// Encodes `image` as PNG bytes.
std::string encode_png(const Image& image, PngCompression compression = PngCompression::Standard);
/// Writes `image` as a PNG file atomically; throws std::runtime_error when it cannot.
void write_png(const std::string& path, const Image& image,
               PngCompression compression = PngCompression::Standard);

}  // namespace fieldcov::render
