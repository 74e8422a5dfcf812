// The OSMesa backend (Mesa's software offscreen GL; llvmpipe on Debian 12).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <vector>

#include "render/gl_context.h"

namespace fieldcov::render {

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width, int height) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           0};
    m_ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!m_ctx) m_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!m_ctx) {
      throw RenderError(
          "render: cannot create an OSMesa OpenGL context (is libosmesa6 installed? run "
          "scripts/setup.sh)");
    }
    bind(width, height);
  }
  ~OsMesaContext() override { OSMesaDestroyContext(m_ctx); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void bind(int width, int height) override {
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
      throw RenderError("render: image size " + std::to_string(width) + "x" +
                        std::to_string(height) + " is outside 1..16384 pixels");
    }
    if (width == m_width && height == m_height && OSMesaGetCurrentContext() == m_ctx) return;
    if (width != m_width || height != m_height) {
      m_pixels.assign(static_cast<std::size_t>(width) * height * 4, 0);
      m_width = width;
      m_height = height;
    }
    if (!OSMesaMakeCurrent(m_ctx, m_pixels.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw RenderError("render: OSMesaMakeCurrent failed for " + std::to_string(width) + "x" +
                        std::to_string(height));
    }
  }
  const std::uint8_t* finish() override {
    glFinish();
    return m_pixels.data();
  }
  int width() const override { return m_width; }
  int height() const override { return m_height; }
  std::string describe() const override {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string("osmesa: ") + (r ? r : "unknown renderer");
  }

 private:
  OSMesaContext m_ctx = nullptr;
  std::vector<std::uint8_t> m_pixels;
  int m_width = 0, m_height = 0;
};

}  // namespace

std::unique_ptr<GlContext> make_gl_context(int width, int height, GlBackend backend) {
  switch (backend) {
    case GlBackend::Auto:
    case GlBackend::OsMesa:
      return std::make_unique<OsMesaContext>(width, height);
  }
  throw RenderError("render: unknown GL backend");
}

}  // namespace fieldcov::render
