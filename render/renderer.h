#pragma once
// The offscreen renderer: draws a Scene (or a Figure) with OpenGL into an RGBA image.
#include <cstdint>
#include <memory>
#include <string>

#include "render/canvas.h"
#include "render/figure.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/scene.h"

namespace fieldcov::render {

/// Where the field sits in an image: metres -> pixels (y down), and the text bands.
struct Viewport {
  double scale = 1.0;        ///< pixels per metre
  double left = 0.0;         ///< pixel x of field x = 0
  double top = 0.0;          ///< pixel y of field y = height
  double field_height = 0;   ///< metres
  int text_px = 14;          ///< overlay text size in pixels
  double overlay_top = 0.0;  ///< pixel y where the overlay band starts
  double legend_top = 0.0;   ///< pixel y where the legend band starts (if any)

  /// Pixel position of a point in metres.
  Px to_pixel(double x, double y) const {
    return {left + x * scale, top + (field_height - y) * scale};
  }
};

/// How `scene` is laid out in a `width` x `height` image.
Viewport layout_scene(const Scene& scene, int width, int height);

/// The largest image of at most `max_width` x `max_height` pixels, even sides, that holds
/// `scene`'s field and text bands with no slack beyond the margins (the field's aspect: the
/// size along which the field does not fill the box shrinks to fit it).
struct ImageSize {
  int width = 0;
  int height = 0;
};
ImageSize fit_scene_size(const Scene& scene, int max_width, int max_height);

/// Grid lines fade with the cells' size on screen, so they never hide a large field: opaque (as
/// lines always were) from kGridOpaquePx pixels per cell, fading linearly below it, not drawn
/// under kGridHiddenPx.
inline constexpr double kGridHiddenPx = 4.0;
inline constexpr double kGridOpaquePx = 8.0;
/// Alpha of the grid lines when a cell is `cell_px` pixels wide (0: not drawn).
std::uint8_t grid_line_alpha(double cell_px);

/// Smallest radius in pixels a robot disc is drawn with (tiny cells); sensing windows stay
/// at least 2 pixels beyond it, and their dashed outline is at least 1 pixel wide.
inline constexpr double kMinRobotRadiusPx = 4.0;

/// Legends list every robot up to this many; a larger team gets the compact legend: a caption
/// (compact_legend_caption) and a strip of the robots' colours in index order with ticks.
inline constexpr int kLegendListMax = 16;
/// The caption of the compact legend for `robots` robots: "64 robots, coloured by index".
std::string compact_legend_caption(int robots);
/// True when `scene`'s legend is the compact one.
inline bool compact_legend(const Scene& scene) { return scene.legend_robots > kLegendListMax; }

/// Draws `scene` onto any canvas (GL or SVG).
void draw_scene(const Scene& scene, Canvas& canvas);

/// Renderer settings.
struct RendererConfig {
  std::string font_path = kDefaultFontPath;  ///< TrueType face for all text
  GlBackend backend = GlBackend::Auto;       ///< offscreen GL backend
};

/// Owns a GL context and a font. Not thread-safe; make one per thread.
class Renderer {
 public:
  /// Creates the context and loads the font; throws RenderError when either is unavailable.
  explicit Renderer(const RendererConfig& config = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` at `width` x `height` pixels into `out` (reusing its storage).
  void render(const Scene& scene, int width, int height, Image& out);
  /// The same, returning a new image.
  Image render(const Scene& scene, int width, int height);
  /// Draws a figure at its own size.
  Image render(const Figure& figure);

  /// The font the renderer draws with (also used to measure SVG text).
  Font& font() { return *m_font; }
  /// Backend and GL renderer names.
  std::string describe() const { return m_context->describe(); }

 private:
  class GlCanvas;
  template <typename Draw>
  void draw(int width, int height, Image& out, Draw&& draw);

  std::unique_ptr<Font> m_font;
  std::unique_ptr<GlContext> m_context;
  std::unique_ptr<GlCanvas> m_canvas;
};

}  // namespace fieldcov::render
