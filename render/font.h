#pragma once
// TrueType text with stb_truetype: glyph atlases baked per pixel size, and text measurement.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fieldcov::render {

/// The default face: DejaVu Sans from Debian's fonts-dejavu-core.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// One glyph placed relative to the pen: quad corners in pixels (y down) and atlas coordinates.
struct GlyphQuad {
  float x0, y0, x1, y1;  ///< pixels, relative to the pen at the baseline
  float s0, t0, s1, t1;  ///< atlas texture coordinates
};

/// A glyph atlas of one pixel size: single-channel coverage, `size` x `size` texels.
struct FontAtlas {
  int pixel_size = 0;               ///< em height in pixels
  int size = 0;                     ///< atlas side in texels
  std::vector<std::uint8_t> alpha;  ///< size * size coverage values
  float ascent = 0, descent = 0;    ///< pixels above / below the baseline (descent < 0)
};

/// A loaded TrueType face.
class Font {
 public:
  /// Loads a .ttf file; throws RenderError naming the file (and the package that ships it).
  explicit Font(const std::string& path = kDefaultFontPath);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The atlas for `pixel_size` (baked on first use, then cached).
  const FontAtlas& atlas(int pixel_size);
  /// Quads of `text` (UTF-8) laid out from pen x = 0 on the baseline; returns the advance width.
  float layout(const std::string& text, int pixel_size, std::vector<GlyphQuad>* quads);
  /// Width of `text` in pixels: the advance layout() returns, from the face's metrics alone (no
  /// atlas is baked, so measuring a line at the sizes it is shrunk through costs nothing).
  float width(const std::string& text, int pixel_size);
  /// Path the face was loaded from.
  const std::string& path() const { return m_path; }

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  std::string m_path;
};

/// The code points of a UTF-8 string (invalid bytes become U+FFFD).
std::vector<std::uint32_t> decode_utf8(const std::string& text);

}  // namespace fieldcov::render
