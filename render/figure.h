#pragma once
// Line plots described once and drawn to PNG (through the GL renderer) or SVG.
#include <cstdint>
#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/color.h"

namespace fieldcov::render {

/// One data series of a line plot.
struct Series {
  std::string label;      ///< legend text ("" = not in the legend)
  std::vector<double> x;  ///< data coordinates
  std::vector<double> y;  ///< data coordinates, same length as x
  Rgba color{31, 119, 180, 255};
  double width = 1.5;  ///< pixels
  double dash = 0.0;   ///< dash length in pixels, 0 = solid
  /// Optional shaded band behind the line (e.g. the spread over seeds): lower and upper y at each
  /// x, same length as x; empty = none. Drawn in the series colour at `band_alpha`.
  std::vector<double> band_lo, band_hi;
  std::uint8_t band_alpha = 48;
};

/// A line plot: axes with ticks and labels, series, legend.
struct Figure {
  int width = 960;   ///< pixels (PNG) or user units (SVG)
  int height = 560;  ///< pixels
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_y = false;  ///< logarithmic y axis (decades labelled)
  std::vector<Series> series;
};

/// A tick of an axis: data value and label ("" = minor tick).
struct Tick {
  double value = 0;
  std::string label;
};

/// Ticks at 1, 2, 5 x 10^k covering [lo, hi] (about `target` of them).
std::vector<Tick> linear_ticks(double lo, double hi, int target = 6);
/// Decade ticks (labelled) with minor ticks at 2..9 x 10^k, covering [lo, hi] (lo > 0).
std::vector<Tick> log_ticks(double lo, double hi);

/// Draws `figure` onto any canvas of the figure's size.
void draw_figure(const Figure& figure, Canvas& canvas);

class Font;
/// The figure as an SVG document; `font` (may be null) measures text for the layout.
std::string figure_svg(const Figure& figure, Font* font);

}  // namespace fieldcov::render
