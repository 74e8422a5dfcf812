#pragma once
// A Canvas drawn on the CPU into an RGBA image: no GL context, so a process that writes a few
// figures (a `train` run) skips OSMesa's start-up and shader compiles. Output matches the GL
// canvas (render/renderer.cpp) apart from anti-aliasing details: the same font atlases and
// metrics, the same straight-alpha "over" blending, fills snapped to pixel centres.
#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/figure.h"
#include "render/font.h"
#include "render/image.h"
#include "render/scene.h"

namespace fieldcov::render {

/// Draws into an image of its own, cleared to `background`. Shapes other than rectangles are
/// anti-aliased by exact area coverage; text is sampled from the font's glyph atlases.
class RasterCanvas final : public Canvas {
 public:
  RasterCanvas(int width, int height, Font& font, Rgba background = colors::kBackground);
  int width() const override { return m_image.width; }
  int height() const override { return m_image.height; }
  void fill_rect(Px a, Px b, Rgba color) override;
  void fill_polygon(const std::vector<Px>& points, Rgba color) override;
  void polyline(const std::vector<Px>& points, Rgba color, double width, bool closed,
                double dash = 0.0) override;
  void disc(Px centre, double r, Rgba color) override;
  void text(Px anchor, const std::string& text, const TextStyle& style) override;
  double text_width(const std::string& text, int pixel_size) override;

  /// The picture drawn so far.
  const Image& image() const { return m_image; }
  /// Moves the picture out (the canvas is empty afterwards).
  Image take() { return std::move(m_image); }

 private:
  /// Fills the union of closed `contours` (all wound the same way, or disjoint).
  void fill_contours(const std::vector<std::vector<Px>>& contours, Rgba color);
  /// Blends `color` at `coverage` in [0, 1] over pixel (x, y), which must be inside.
  void blend(int x, int y, Rgba color, float coverage);

  Font& m_font;
  Image m_image;
  std::vector<float> m_cover;  ///< scratch: coverage accumulation of one shape
  std::vector<GlyphQuad> m_quads;
};

/// `figure` drawn at its own size on a RasterCanvas.
Image raster_figure(const Figure& figure, Font& font);
/// `scene` drawn at `width` x `height` on a RasterCanvas.
Image raster_scene(const Scene& scene, int width, int height, Font& font);

}  // namespace fieldcov::render
