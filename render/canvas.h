#pragma once
// A 2D drawing surface in pixels (x right, y down from the top-left corner). The field drawing
// and the figures are written once against it; GL (PNG, video) and SVG implement it.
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
