#pragma once
// A Canvas that writes SVG markup.
#include <string>

#include "render/canvas.h"
#include "render/font.h"

namespace fieldcov::render {

/// Collects drawing operations as SVG elements.
class SvgCanvas final : public Canvas {
 public:
  /// A `width` x `height` document; `font` (may be null) measures text widths.
  SvgCanvas(int width, int height, Font* font);
  int width() const override { return m_width; }
  int height() const override { return m_height; }
  void fill_rect(Px a, Px b, Rgba color) override;
  void fill_polygon(const std::vector<Px>& points, Rgba color) override;
  void polyline(const std::vector<Px>& points, Rgba color, double width, bool closed,
                double dash) override;
  void disc(Px centre, double r, Rgba color) override;
  void text(Px anchor, const std::string& text, const TextStyle& style) override;
  double text_width(const std::string& text, int pixel_size) override;
  /// The finished document.
  std::string str() const;

 private:
  int m_width, m_height;
  Font* m_font;
  std::string m_body;
};

}  // namespace fieldcov::render
