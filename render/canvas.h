#pragma once
// A 2D drawing surface in pixels (x right, y down from the top-left corner). The field drawing
// and the figures are written once against it; GL (PNG, video) and SVG implement it.
#include <cmath>
#include <string>
#include <vector>

#include "render/color.h"

namespace fieldcov::render {

/// A point in pixels, y down.
struct Px {
  double x = 0, y = 0;
};

/// Horizontal text alignment at the anchor.
enum class HAlign : unsigned char { Left, Center, Right };
/// Vertical text alignment at the anchor.
enum class VAlign : unsigned char { Top, Middle, Baseline, Bottom };

/// How a text run is placed.
struct TextStyle {
  int pixel_size = 14;  ///< em height in pixels
  Rgba color{20, 20, 24, 255};
  HAlign h = HAlign::Left;
  VAlign v = VAlign::Baseline;
  bool vertical = false;  ///< rotated 90 degrees anticlockwise (reads bottom to top)
};

/// Where a text run goes: `anchor`, moved to whole pixels for horizontal text, and the offset
/// (dx, dy) of the font layout's pen from it.
struct TextOrigin {
  Px anchor;
  double dx = 0, dy = 0;
};

/// The origin of a run of advance width `width` for `style` at `anchor`, from the atlas's
/// ascent and descent; what every canvas that draws the font's glyph quads applies to them.
inline TextOrigin text_origin(Px anchor, double width, float ascent, float descent,
                              const TextStyle& style) {
  TextOrigin o{anchor};
  o.dx = style.h == HAlign::Left ? 0.0 : style.h == HAlign::Center ? -width / 2 : -width;
  o.dy = style.v == VAlign::Top      ? ascent
         : style.v == VAlign::Middle ? (ascent + descent) / 2
         : style.v == VAlign::Bottom ? descent
                                     : 0.0;
  if (!style.vertical) {  // whole pixels keep stems crisp
    o.anchor.x = std::round(anchor.x + o.dx);
    o.anchor.y = std::round(anchor.y + o.dy);
    o.dx = o.dy = 0;
  }
  return o;
}

/// Drawing operations shared by all outputs.
class Canvas {
 public:
  virtual ~Canvas() = default;
  /// Width in pixels.
  virtual int width() const = 0;
  /// Height in pixels.
  virtual int height() const = 0;
  /// An axis-aligned filled rectangle, corners in pixels.
  virtual void fill_rect(Px a, Px b, Rgba color) = 0;
  /// A filled simple polygon (concave allowed).
  virtual void fill_polygon(const std::vector<Px>& points, Rgba color) = 0;
  /// A stroked polyline `width` pixels wide; `dash` > 0 draws dashes of that length in pixels.
  virtual void polyline(const std::vector<Px>& points, Rgba color, double width, bool closed,
                        double dash = 0.0) = 0;
  /// A filled disc of radius `r` pixels.
  virtual void disc(Px centre, double r, Rgba color) = 0;
  /// A run of UTF-8 text.
  virtual void text(Px anchor, const std::string& text, const TextStyle& style) = 0;
  /// Advance width of `text` in pixels.
  virtual double text_width(const std::string& text, int pixel_size) = 0;
};

}  // namespace fieldcov::render
