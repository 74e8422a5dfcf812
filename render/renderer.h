#pragma once
// The offscreen renderer: draws a Scene (or a Figure) with OpenGL into an RGBA image.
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
