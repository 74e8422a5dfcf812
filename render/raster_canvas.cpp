#include "render/raster_canvas.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/renderer.h"  // draw_scene (declared there; nothing of GL is used here)

namespace fieldcov::render {

namespace {

// Signed-area coverage of one shape over a pixel box (the accumulation rasterizer of font-rs):
// each edge adds its winding-weighted area to the cells it crosses, a prefix sum along each
// row gives the coverage. Contours wound the same way add up and are clamped to 1, so a union
// of overlapping pieces (a stroke's quads and joins) is blended once, without seams or
// double-darkened overlaps. For a simple polygon (concave included) this is its exact area.
class Coverage {
 public:
  // `cells` is reused scratch; the box is [x0, x0 + w) x [y0, y0 + h) in image pixels.
  Coverage(std::vector<float>& cells, int x0, int y0, int w, int h)
      : m_cells(cells), m_x0(x0), m_y0(y0), m_w(w), m_h(h), m_stride(w + 2) {
    m_cells.assign(static_cast<std::size_t>(m_stride) * h, 0.0f);
  }

  // An edge in image pixels; parts left of the box act as if on its left side (they cover the
  // whole row to their right), parts right of it cover nothing inside.
  void edge(Px p, Px q) {
    p = {p.x - m_x0, p.y - m_y0};
    q = {q.x - m_x0, q.y - m_y0};
    if (std::max(p.y, q.y) <= 0 || std::min(p.y, q.y) >= m_h) return;  // another band's
    // Split where the edge crosses the box's left or right side (at most twice, in order).
    double ts[4] = {0.0, 0.0, 0.0, 1.0};
    int n = 1;
    for (double bound : {0.0, static_cast<double>(m_w)}) {
      if ((p.x < bound) != (q.x < bound)) ts[n++] = (bound - p.x) / (q.x - p.x);
    }
    if (n == 3 && ts[1] > ts[2]) std::swap(ts[1], ts[2]);
    ts[n++] = 1.0;
    for (int i = 0; i + 1 < n; ++i) {
      auto at = [&](double t) {
        return Px{std::clamp(p.x + (q.x - p.x) * t, 0.0, static_cast<double>(m_w)),
                  p.y + (q.y - p.y) * t};
      };
      line(at(ts[i]), at(ts[i + 1]));
    }
  }

  // Calls `out(x, y, coverage)` for every pixel of the box with some coverage.
  template <class Out>
  void resolve(Out&& out) const {
    for (int y = 0; y < m_h; ++y) {
      const float* row = &m_cells[static_cast<std::size_t>(y) * m_stride];
      float acc = 0.0f;
      for (int x = 0; x < m_w; ++x) {
        acc += row[x];
        const float c = std::min(1.0f, std::abs(acc));
        if (c > 1.0f / 512) out(m_x0 + x, m_y0 + y, c);
      }
    }
  }

 private:
  // A line in box coordinates with 0 <= x <= w: the area right of it, row by row.
  void line(Px p, Px q) {
    if (p.y == q.y) return;
    double dir = 1.0;
    if (p.y > q.y) {
      std::swap(p, q);
      dir = -1.0;
    }
    const double dxdy = (q.x - p.x) / (q.y - p.y);
    double x = p.x;
    if (p.y < 0) x -= p.y * dxdy;
    const int y_end = std::min(m_h, static_cast<int>(std::ceil(q.y)));
    for (int y = std::max(0, static_cast<int>(std::floor(p.y))); y < y_end; ++y) {
      const double dy = std::min(y + 1.0, q.y) - std::max(static_cast<double>(y), p.y);
      const double x_next = x + dxdy * dy;
      span(&m_cells[static_cast<std::size_t>(y) * m_stride], x, x_next, dy * dir);
      x = x_next;
    }
  }

  // One row's share of a line from x0 to x1 (in either order) with signed height d.
  static void span(float* row, double x0, double x1, double d) {
    const double xa = std::min(x0, x1), xb = std::max(x0, x1);
    const double xa_floor = std::floor(xa), xb_ceil = std::ceil(xb);
    const int ia = static_cast<int>(xa_floor), ib = static_cast<int>(xb_ceil);
    if (ib <= ia + 1) {  // within one pixel: split by the line's mean x
      const double xm = 0.5 * (x0 + x1) - xa_floor;
      row[ia] += static_cast<float>(d - d * xm);
      row[ia + 1] += static_cast<float>(d * xm);
      return;
    }
    const double s = 1.0 / (xb - xa);
    const double fa = xa - xa_floor, fb = xb - xb_ceil + 1.0;
    const double a0 = 0.5 * s * (1.0 - fa) * (1.0 - fa), am = 0.5 * s * fb * fb;
    row[ia] += static_cast<float>(d * a0);
    if (ib == ia + 2) {
      row[ia + 1] += static_cast<float>(d * (1.0 - a0 - am));
    } else {
      const double a1 = s * (1.5 - fa);
      row[ia + 1] += static_cast<float>(d * (a1 - a0));
      for (int i = ia + 2; i < ib - 1; ++i) row[i] += static_cast<float>(d * s);
      const double a2 = a1 + (ib - ia - 3) * s;
      row[ib - 1] += static_cast<float>(d * (1.0 - a2 - am));
    }
    row[ib] += static_cast<float>(d * am);
  }

  std::vector<float>& m_cells;
  int m_x0, m_y0, m_w, m_h, m_stride;
};

// A regular polygon approximating a circle, wound like the stroke quads below.
std::vector<Px> circle(Px o, double r) {
  const int n = std::clamp(static_cast<int>(std::ceil(r * 3.0)), 8, 64);
  std::vector<Px> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    out[static_cast<std::size_t>(i)] = {o.x + r * std::cos(t), o.y + r * std::sin(t)};
  }
  return out;
}

// Appends the outline of a stroke along `pts` (open unless `loop`): one quad per segment with
// butt ends, a round join at every vertex where two segments meet, so corners have no gaps.
void stroke_outline(const std::vector<Px>& pts, bool loop, double half,
                    std::vector<std::vector<Px>>& out) {
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Px a = pts[i], b = pts[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-9) continue;
    // The normal is the direction turned by +90 degrees, so every quad has the same winding.
    const double nx = -(b.y - a.y) / len * half, ny = (b.x - a.x) / len * half;
    out.push_back(
        {{a.x - nx, a.y - ny}, {b.x - nx, b.y - ny}, {b.x + nx, b.y + ny}, {a.x + nx, a.y + ny}});
  }
  for (std::size_t i = loop ? 0 : 1; i + 1 < n; ++i) out.push_back(circle(pts[i], half));
}

// The dashes of a polyline as open pieces: `dash` pixels on, 0.7 `dash` off, the pattern
// continuing across vertices (as the GL canvas draws them).
std::vector<std::vector<Px>> dash_pieces(const std::vector<Px>& pts, bool closed, double dash) {
  std::vector<std::vector<Px>> pieces(1);
  const std::size_t n = pts.size(), segs = closed ? n : n - 1;
  const double period = dash * 1.7;
  double phase = 0.0;
  auto end_piece = [&] {
    if (!pieces.back().empty()) pieces.emplace_back();
  };
  for (std::size_t i = 0; i < segs; ++i) {
    const Px a = pts[i], b = pts[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-9) continue;
    auto at = [&](double t) {
      return Px{a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len};
    };
    for (double t = 0.0; t < len;) {
      const double in_period = std::fmod(phase + t, period);
      const bool on = in_period < dash;
      const double t1 = std::min(len, t + (on ? dash - in_period : period - in_period));
      if (on) {
        if (pieces.back().empty()) pieces.back().push_back(at(t));
        pieces.back().push_back(at(t1));
        if (t1 < len) end_piece();
      } else {
        end_piece();
      }
      t = t1 + 1e-9;
    }
    phase = std::fmod(phase + len, period);
  }
  if (pieces.back().empty()) pieces.pop_back();
  return pieces;
}

// Bilinear sample of an atlas at texel coordinates (u, v) in texels, as GL_LINEAR samples it.
float sample_atlas(const FontAtlas& a, double u, double v) {
  u -= 0.5;
  v -= 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const int x0 = static_cast<int>(fu), y0 = static_cast<int>(fv);
  const double tx = u - fu, ty = v - fv;
  auto texel = [&](int x, int y) -> double {
    if (x < 0 || y < 0 || x >= a.size || y >= a.size) return 0.0;
    return a.alpha[static_cast<std::size_t>(y) * a.size + x];
  };
  const double top = texel(x0, y0) * (1 - tx) + texel(x0 + 1, y0) * tx;
  const double bottom = texel(x0, y0 + 1) * (1 - tx) + texel(x0 + 1, y0 + 1) * tx;
  return static_cast<float>((top * (1 - ty) + bottom * ty) / 255.0);
}

}  // namespace

RasterCanvas::RasterCanvas(int width, int height, Font& font, Rgba background) : m_font(font) {
  m_image.width = width;
  m_image.height = height;
  m_image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < m_image.rgba.size(); i += 4) {
    m_image.rgba[i] = background.r;
    m_image.rgba[i + 1] = background.g;
    m_image.rgba[i + 2] = background.b;
    m_image.rgba[i + 3] = background.a;
  }
}

void RasterCanvas::blend(int x, int y, Rgba c, float coverage) {
  std::uint8_t* p = m_image.rgba.data() + (static_cast<std::size_t>(y) * m_image.width + x) * 4;
  const float a = coverage * static_cast<float>(c.a) / 255.0f;
  if (a >= 1.0f) {
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
    return;
  }
  // Straight alpha "over", as the GL canvas blends (SRC_ALPHA, ONE_MINUS_SRC_ALPHA; alpha ONE).
  auto mix = [a](float src, std::uint8_t dst) {
    return static_cast<std::uint8_t>(std::lround(src * a + dst * (1.0f - a)));
  };
  p[0] = mix(c.r, p[0]);
  p[1] = mix(c.g, p[1]);
  p[2] = mix(c.b, p[2]);
  p[3] = mix(255.0f, p[3]);
}

void RasterCanvas::fill_rect(Px a, Px b, Rgba c) {
  // Pixels whose centres are inside, as GL rasterizes the two triangles: no anti-aliasing, so
  // cells tiling the field meet without seams.
  auto first = [](double v, int limit) {
    return std::clamp(static_cast<int>(std::ceil(v - 0.5)), 0, limit);
  };
  const int x0 = first(std::min(a.x, b.x), width()), x1 = first(std::max(a.x, b.x), width());
  const int y0 = first(std::min(a.y, b.y), height()), y1 = first(std::max(a.y, b.y), height());
  for (int y = y0; y < y1; ++y) {
    if (c.a == 255) {
      std::uint8_t* p = m_image.rgba.data() + (static_cast<std::size_t>(y) * width() + x0) * 4;
      for (int x = x0; x < x1; ++x, p += 4) p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
    } else {
      for (int x = x0; x < x1; ++x) blend(x, y, c, 1.0f);
    }
  }
}

void RasterCanvas::fill_contours(const std::vector<std::vector<Px>>& contours, Rgba c) {
  double xlo = width(), ylo = height(), xhi = 0, yhi = 0;
  for (const auto& contour : contours) {
    for (const Px& p : contour) {
      xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x);
      ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
    }
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(xlo)));
  const int y0 = std::max(0, static_cast<int>(std::floor(ylo)));
  const int x1 = std::min(width(), static_cast<int>(std::ceil(xhi)) + 1);
  const int y1 = std::min(height(), static_cast<int>(std::ceil(yhi)) + 1);
  if (x1 <= x0 || y1 <= y0) return;
  // In bands of rows: the scratch stays small (fresh memory is slow to touch on small VMs, and
  // a long stroke's box can be the whole picture), at the cost of offering every edge to
  // every band.
  constexpr int kBand = 32;
  for (int band = y0; band < y1; band += kBand) {
    Coverage cover(m_cover, x0, band, x1 - x0, std::min(kBand, y1 - band));
    for (const auto& contour : contours) {
      for (std::size_t i = 0; i < contour.size(); ++i)
        cover.edge(contour[i], contour[(i + 1) % contour.size()]);
    }
    cover.resolve([&](int x, int y, float coverage) { blend(x, y, c, coverage); });
  }
}

void RasterCanvas::fill_polygon(const std::vector<Px>& points, Rgba c) {
  if (points.size() >= 3) fill_contours({points}, c);
}

void RasterCanvas::polyline(const std::vector<Px>& pts, Rgba c, double width, bool closed,
                            double dash) {
  if (pts.size() < 2 || width <= 0) return;
  std::vector<std::vector<Px>> outline;
  if (dash > 0) {
    for (const auto& piece : dash_pieces(pts, closed, dash))
      stroke_outline(piece, false, width / 2, outline);
  } else {
    std::vector<Px> path = pts;
    if (closed) path.push_back(pts.front());
    stroke_outline(path, closed, width / 2, outline);
  }
  fill_contours(outline, c);
}

void RasterCanvas::disc(Px o, double r, Rgba c) {
  // The GL canvas's disc texture: coverage falls from 1 to 0 over the pixel across the rim.
  const int x0 = std::max(0, static_cast<int>(std::floor(o.x - r - 1)));
  const int x1 = std::min(width(), static_cast<int>(std::ceil(o.x + r + 1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(o.y - r - 1)));
  const int y1 = std::min(height(), static_cast<int>(std::ceil(o.y + r + 1)));
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const double d = std::hypot(x + 0.5 - o.x, y + 0.5 - o.y);
      const double coverage = std::clamp(r + 0.5 - d, 0.0, 1.0);
      if (coverage > 0) blend(x, y, c, static_cast<float>(coverage));
    }
  }
}

void RasterCanvas::text(Px anchor, const std::string& s, const TextStyle& st) {
  // The GL canvas's layout (same atlas, quads and anchoring); each glyph quad is sampled at the
  // pixel centres it covers, as GL's bilinear texture lookup does.
  const FontAtlas& atlas = m_font.atlas(st.pixel_size);
  m_quads.clear();
  const double w = m_font.layout(s, st.pixel_size, &m_quads);
  const TextOrigin origin = text_origin(anchor, w, atlas.ascent, atlas.descent, st);
  anchor = origin.anchor;
  const double dx = origin.dx, dy = origin.dy;
  // Pixel position -> layout position (the inverse of the GL canvas's `place`).
  auto layout_of = [&](double px, double py) -> Px {
    return st.vertical ? Px{anchor.y - py - dx, px - anchor.x - dy}
                       : Px{px - anchor.x - dx, py - anchor.y - dy};
  };
  for (const GlyphQuad& q : m_quads) {
    if (q.x1 <= q.x0 || q.y1 <= q.y0) continue;
    const double lx0 = q.x0 + dx, lx1 = q.x1 + dx, ly0 = q.y0 + dy, ly1 = q.y1 + dy;
    const double bx0 = st.vertical ? anchor.x + ly0 : anchor.x + lx0;
    const double bx1 = st.vertical ? anchor.x + ly1 : anchor.x + lx1;
    const double by0 = st.vertical ? anchor.y - lx1 : anchor.y + ly0;
    const double by1 = st.vertical ? anchor.y - lx0 : anchor.y + ly1;
    const int x0 = std::max(0, static_cast<int>(std::floor(bx0)));
    const int x1 = std::min(width(), static_cast<int>(std::ceil(bx1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(by0)));
    const int y1 = std::min(height(), static_cast<int>(std::ceil(by1)));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const Px l = layout_of(x + 0.5, y + 0.5);
        const double fx = (l.x - q.x0) / (q.x1 - q.x0), fy = (l.y - q.y0) / (q.y1 - q.y0);
        if (fx < 0 || fx > 1 || fy < 0 || fy > 1) continue;
        const double u = (q.s0 + fx * (q.s1 - q.s0)) * atlas.size;
        const double v = (q.t0 + fy * (q.t1 - q.t0)) * atlas.size;
        const float coverage = sample_atlas(atlas, u, v);
        if (coverage > 0) blend(x, y, st.color, coverage);
      }
    }
  }
}

double RasterCanvas::text_width(const std::string& s, int pixel_size) {
  return m_font.width(s, pixel_size);
}

Image raster_figure(const Figure& figure, Font& font) {
  RasterCanvas canvas(figure.width, figure.height, font);
  draw_figure(figure, canvas);
  return canvas.take();
}

Image raster_scene(const Scene& scene, int width, int height, Font& font) {
  RasterCanvas canvas(width, height, font);
  draw_scene(scene, canvas);
  return canvas.take();
}

}  // namespace fieldcov::render
