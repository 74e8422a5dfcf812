#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "render/geometry2d.h"

namespace fieldcov::render {

namespace {

struct Vertex {
  float x, y, u, v;
  std::uint8_t c[4];
};

// A run of triangles drawn with one state: solid (pixel_size 0) or text of one atlas; opaque
// solid runs are drawn without blending (llvmpipe's blend is most of the fill cost).
struct Batch {
  int pixel_size;
  bool opaque;
  std::size_t first, count;
};

}  // namespace

/// Accumulates triangles (solid and text) and draws them in submission order.
class Renderer::GlCanvas final : public Canvas {
 public:
  explicit GlCanvas(Font& font) : m_font(font) {}
  ~GlCanvas() override {
    for (auto& [size, tex] : m_textures) glDeleteTextures(1, &tex);
  }

  void begin(int width, int height) {
    m_width = width;
    m_height = height;
    m_vertices.clear();
    m_batches.clear();
  }
  int width() const override { return m_width; }
  int height() const override { return m_height; }

  void fill_rect(Px a, Px b, Rgba c) override {
    tri({a.x, a.y}, {b.x, a.y}, {b.x, b.y}, c, c, c, c.a == 255);
    tri({a.x, a.y}, {b.x, b.y}, {a.x, b.y}, c, c, c, c.a == 255);
  }

  void fill_polygon(const std::vector<Px>& points, Rgba c) override {
    for (const auto& t : triangulate(points))
      tri(points[t[0]], points[t[1]], points[t[2]], c, c, c, c.a == 255);
  }

  void polyline(const std::vector<Px>& pts, Rgba c, double width, bool closed,
                double dash) override {
    const std::size_t n = pts.size();
    if (n < 2) return;
    const std::size_t segs = closed ? n : n - 1;
    double phase = 0.0;
    for (std::size_t i = 0; i < segs; ++i) {
      const Px a = pts[i], b = pts[(i + 1) % n];
      if (dash <= 0.0) {
        segment(a, b, c, width);
        continue;
      }
      // Dashes of `dash` pixels with gaps of 0.7 dash, continuing across vertices.
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const double period = dash * 1.7;
      double t = 0.0;
      while (t < len) {
        const double in_period = std::fmod(phase + t, period);
        const double step = in_period < dash ? dash - in_period : period - in_period;
        const double t1 = std::min(len, t + step);
        if (in_period < dash && t1 > t) {
          segment({a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len},
                  {a.x + (b.x - a.x) * t1 / len, a.y + (b.y - a.y) * t1 / len}, c, width);
        }
        t = t1 + 1e-9;
      }
      phase = std::fmod(phase + len, period);
    }
  }

  void disc(Px o, double r, Rgba c) override {
    // One quad textured with an anti-aliased disc (mipmapped): 2 triangles instead of a fan.
    const double e = r * kDiscSize / (kDiscSize - 4.0);  // the texture's disc leaves a margin
    open_batch(kDiscBatch);
    push({o.x - e, o.y - e}, 0, 0, c);
    push({o.x + e, o.y - e}, 1, 0, c);
    push({o.x + e, o.y + e}, 1, 1, c);
    push({o.x - e, o.y - e}, 0, 0, c);
    push({o.x + e, o.y + e}, 1, 1, c);
    push({o.x - e, o.y + e}, 0, 1, c);
  }

  void text(Px anchor, const std::string& s, const TextStyle& st) override {
    const FontAtlas& atlas = m_font.atlas(st.pixel_size);
    m_quads.clear();
    const double w = m_font.layout(s, st.pixel_size, &m_quads);
    const TextOrigin origin = text_origin(anchor, w, atlas.ascent, atlas.descent, st);
    anchor = origin.anchor;
    const double dx = origin.dx, dy = origin.dy;
    auto place = [&](double qx, double qy) -> Px {
      const double x = qx + dx, y = qy + dy;
      return st.vertical ? Px{anchor.x + y, anchor.y - x} : Px{anchor.x + x, anchor.y + y};
    };
    open_batch(st.pixel_size);
    for (const GlyphQuad& q : m_quads) {
      const Px p00 = place(q.x0, q.y0), p10 = place(q.x1, q.y0);
      const Px p11 = place(q.x1, q.y1), p01 = place(q.x0, q.y1);
      push(p00, q.s0, q.t0, st.color);
      push(p10, q.s1, q.t0, st.color);
      push(p11, q.s1, q.t1, st.color);
      push(p00, q.s0, q.t0, st.color);
      push(p11, q.s1, q.t1, st.color);
      push(p01, q.s0, q.t1, st.color);
    }
  }

  double text_width(const std::string& s, int pixel_size) override {
    return m_font.width(s, pixel_size);
  }

  // Draws everything submitted since begin().
  void flush(const Rgba& clear) {
    glViewport(0, 0, m_width, m_height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    // Pixel y grows downward and maps to GL window row y: row 0 of the buffer (GL's bottom row)
    // then holds the image's top row, so no flip is needed after read-back.
    glOrtho(0, m_width, 0, m_height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(clear.r / 255.f, clear.g / 255.f, clear.b / 255.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (m_vertices.empty()) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &m_vertices[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &m_vertices[0].c);
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &m_vertices[0].u);
    for (const Batch& b : m_batches) {
      if (b.opaque) {
        glDisable(GL_BLEND);
      } else {
        glEnable(GL_BLEND);
      }
      if (b.pixel_size == 0) {
        glDisable(GL_TEXTURE_2D);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      } else {
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, texture(b.pixel_size));
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      }
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(b.first), static_cast<GLsizei>(b.count));
    }
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_TEXTURE_2D);
  }

 private:
  void open_batch(int pixel_size, bool opaque = false) {
    if (m_batches.empty() || m_batches.back().pixel_size != pixel_size ||
        m_batches.back().opaque != opaque) {
      m_batches.push_back({pixel_size, opaque, m_vertices.size(), 0});
    }
  }
  void push(Px p, double u, double v, Rgba c) {
    m_vertices.push_back({static_cast<float>(p.x),
                          static_cast<float>(p.y),
                          static_cast<float>(u),
                          static_cast<float>(v),
                          {c.r, c.g, c.b, c.a}});
    ++m_batches.back().count;
  }
  // `opaque`: may be drawn without blending (fills only; keeps anti-aliased strokes and discs
  // in one blended run, since every state change costs a draw call).
  void tri(Px a, Px b, Px c, Rgba ca, Rgba cb, Rgba cc, bool opaque = false) {
    open_batch(0, opaque);
    push(a, 0, 0, ca);
    push(b, 0, 0, cb);
    push(c, 0, 0, cc);
  }
  // A segment as a solid core with one-pixel feathered edges (cheap anti-aliasing).
  void segment(Px a, Px b, Rgba c, double width) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-9) return;
    const double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;
    const double core = std::max(0.0, width / 2 - 0.5), edge = width / 2 + 0.5;
    Rgba clear = c;
    clear.a = 0;
    if (width < 1.0) c.a = static_cast<std::uint8_t>(c.a * width);
    auto off = [&](Px p, double d) { return Px{p.x + nx * d, p.y + ny * d}; };
    const Px a0 = off(a, -core), a1 = off(a, core), b0 = off(b, -core), b1 = off(b, core);
    if (core > 0) {
      tri(a0, b0, b1, c, c, c);
      tri(a0, b1, a1, c, c, c);
    }
    const Px ao = off(a, edge), bo = off(b, edge), ai = off(a, -edge), bi = off(b, -edge);
    tri(a1, b1, bo, c, c, clear);
    tri(a1, bo, ao, c, clear, clear);
    tri(a0, bi, b0, c, clear, c);
    tri(a0, ai, bi, c, clear, clear);
  }
  static constexpr int kDiscBatch = -1;  // batch key of the disc texture
  static constexpr int kDiscSize = 256;  // disc texture side in texels

  GLuint texture(int pixel_size) {
    auto it = m_textures.find(pixel_size);
    if (it != m_textures.end()) return it->second;
    if (pixel_size == kDiscBatch) return disc_texture();
    const FontAtlas& a = m_font.atlas(pixel_size);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, a.size, a.size, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                 a.alpha.data());
    m_textures[pixel_size] = tex;
    return tex;
  }

  GLuint disc_texture() {
    std::vector<std::uint8_t> alpha(static_cast<std::size_t>(kDiscSize) * kDiscSize);
    const double c = kDiscSize / 2.0, r = kDiscSize / 2.0 - 2.0;
    for (int y = 0; y < kDiscSize; ++y)
      for (int x = 0; x < kDiscSize; ++x) {
        const double d = std::hypot(x + 0.5 - c, y + 0.5 - c);
        alpha[static_cast<std::size_t>(y) * kDiscSize + x] =
            static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(r + 0.5 - d, 0.0, 1.0)));
      }
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, kDiscSize, kDiscSize, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                 alpha.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    m_textures[kDiscBatch] = tex;
    return tex;
  }

  Font& m_font;
  int m_width = 0, m_height = 0;
  std::vector<Vertex> m_vertices;
  std::vector<Batch> m_batches;
  std::vector<GlyphQuad> m_quads;
  std::map<int, GLuint> m_textures;
};

Renderer::Renderer(const RendererConfig& config)
    : m_font(std::make_unique<Font>(config.font_path)),
      m_context(make_gl_context(64, 64, config.backend)),
      m_canvas(std::make_unique<GlCanvas>(*m_font)) {}

Renderer::~Renderer() {
  m_context->bind(m_context->width(), m_context->height());
  m_canvas.reset();  // deletes its textures while the context is current
}

template <typename Draw>
void Renderer::draw(int width, int height, Image& out, Draw&& draw_fn) {
  m_context->bind(width, height);
  m_canvas->begin(width, height);
  draw_fn(static_cast<Canvas&>(*m_canvas));
  m_canvas->flush(colors::kBackground);
  const std::uint8_t* pixels = m_context->finish();
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  std::memcpy(out.rgba.data(), pixels, out.rgba.size());
}

void Renderer::render(const Scene& scene, int width, int height, Image& out) {
  draw(width, height, out, [&](Canvas& c) { draw_scene(scene, c); });
}

Image Renderer::render(const Scene& scene, int width, int height) {
  Image out;
  render(scene, width, height, out);
  return out;
}

Image Renderer::render(const Figure& figure) {
  Image out;
  draw(figure.width, figure.height, out, [&](Canvas& c) { draw_figure(figure, c); });
  return out;
}

}  // namespace fieldcov::render
