// The field drawing, written once against Canvas.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "render/renderer.h"

namespace fieldcov::render {

namespace {

// The compact legend's band, in text lines: the caption, a gap, the colour strip, tick labels.
constexpr double kCompactLegendLines = 2.4;

// The legend listing each robot: a box in its covered colour rimmed in its robot colour, then
// its number, after the title; the text shrinks (to 8 px at least) when the row is wider than
// the image.
void draw_list_legend(const Scene& s, const Viewport& v, Canvas& c) {
  const double line = std::round(v.text_px * 1.35);
  const double y = v.legend_top + line / 2;
  auto row_width = [&](int px) {
    double x = v.left;
    if (!s.legend_title.empty()) x += c.text_width(s.legend_title, px) + px * 0.6;
    for (int id = 1; id <= s.legend_robots; ++id)
      x += px * 0.8 + px * 0.3 + c.text_width(std::to_string(id), px) + px * 0.8;
    return x - px * 0.8;
  };
  TextStyle t;
  t.pixel_size = v.text_px;
  t.color = colors::kText;
  t.v = VAlign::Middle;
  while (t.pixel_size > 8 && row_width(t.pixel_size) > c.width() - 2) --t.pixel_size;
  const int px = t.pixel_size;
  double x = v.left;
  if (!s.legend_title.empty()) {
    c.text({x, y}, s.legend_title, t);
    x += c.text_width(s.legend_title, px) + px * 0.6;
  }
  const double box = px * 0.8;
  for (int id = 1; id <= s.legend_robots; ++id) {
    c.fill_rect({x, y - box / 2}, {x + box, y + box / 2}, coverage_color(id));
    c.polyline({{x, y - box / 2}, {x + box, y - box / 2}, {x + box, y + box / 2}, {x, y + box / 2}},
               robot_color(id), 1.5, true);
    x += box + px * 0.3;
    const std::string label = std::to_string(id);
    c.text({x, y}, label, t);
    x += c.text_width(label, px) + px * 0.8;
  }
}

// The compact legend of a large team: "<title>: N robots, coloured by index", and under it a
// strip across the image of every robot's colours in index order (covered colour above, robot
// colour below) with its indices at ticks spaced so that their labels do not collide.
void draw_compact_legend(const Scene& s, const Viewport& v, Canvas& c) {
  const int n = s.legend_robots;
  const double line = std::round(v.text_px * 1.35);
  const double x0 = std::min(v.left, std::max(8.0, c.width() * 0.02)), x1 = c.width() - x0;
  TextStyle t;
  t.pixel_size = v.text_px;
  t.color = colors::kText;
  t.v = VAlign::Middle;
  const std::string caption =
      (s.legend_title.empty() ? "" : s.legend_title + ": ") + compact_legend_caption(n);
  while (t.pixel_size > 8 && c.text_width(caption, t.pixel_size) > x1 - x0) --t.pixel_size;
  c.text({x0, v.legend_top + line / 2}, caption, t);

  const double top = std::round(v.legend_top + line * 1.1);
  const double bottom = std::round(top + line * 0.5), split = std::round(top + line * 0.3);
  const double seg = (x1 - x0) / n;
  for (int i = 0; i < n; ++i) {
    const double a = std::round(x0 + seg * i), b = std::round(x0 + seg * (i + 1));
    c.fill_rect({a, top}, {b, split}, coverage_color(i + 1));
    c.fill_rect({a, split}, {b, bottom}, robot_color(i + 1));
  }
  c.polyline({{x0, top}, {x1, top}, {x1, bottom}, {x0, bottom}}, colors::kOutline, 1.0, true);

  TextStyle tick = t;
  tick.pixel_size = std::max(8, static_cast<int>(std::lround(v.text_px * 0.7)));
  tick.h = HAlign::Center;
  tick.v = VAlign::Top;
  // Labels 1, k, 2k, ... (and n when there is room): k the first step whose labels keep apart.
  const double room = c.text_width(std::to_string(n), tick.pixel_size) + tick.pixel_size * 0.8;
  int k = 1;
  for (int step : {1, 2, 4, 5, 8, 10, 16, 20, 25, 32, 50, 64, 100, 128, 256}) {
    k = step;
    if (seg * std::max(1, step - 1) >= room) break;
  }
  std::vector<int> ids = {1};
  for (int id = k; id <= n; id += k)
    if (id > 1) ids.push_back(id);
  if (ids.back() != n && (n - ids.back()) * seg >= room) ids.push_back(n);
  for (int id : ids) {
    const double x = std::round(x0 + seg * (id - 0.5));
    c.fill_rect({x, bottom}, {x + 1, bottom + std::round(line * 0.12)}, colors::kText);
    c.text({x + 0.5, bottom + std::round(line * 0.12)}, std::to_string(id), tick);
  }
}

}  // namespace

std::uint8_t grid_line_alpha(double cell_px) {
  if (!(cell_px >= kGridHiddenPx)) return 0;
  if (cell_px >= kGridOpaquePx) return 255;
  return static_cast<std::uint8_t>(
      std::lround(255.0 * (cell_px - kGridHiddenPx) / (kGridOpaquePx - kGridHiddenPx)));
}

std::string compact_legend_caption(int robots) {
  return std::to_string(robots) + " robots, coloured by index";
}

namespace {

// Text size, margin and the text bands above and below the field in a `width` x `height` image.
struct Bands {
  int text_px = 14;
  double line = 0, margin = 0, top = 0, bottom = 0;
};

Bands bands_of(const Scene& scene, int width, int height) {
  Bands b;
  b.text_px = std::clamp(static_cast<int>(std::lround(std::min(width, height) * 0.032)), 10, 40);
  b.line = std::round(b.text_px * 1.35);
  b.margin = std::max(4.0, std::round(std::min(width, height) * 0.02));
  b.top = scene.overlay.empty()
              ? 0.0
              : b.line * static_cast<double>(scene.overlay.size()) + b.margin * 0.5;
  const double legend_lines = scene.legend_robots <= 0 ? 0.0
                              : compact_legend(scene)  ? kCompactLegendLines
                                                       : 1.0;
  b.bottom = legend_lines > 0 ? b.line * legend_lines + b.margin * 0.5 : 0.0;
  return b;
}

}  // namespace

Viewport layout_scene(const Scene& scene, int width, int height) {
  Viewport v;
  const Bands b = bands_of(scene, width, height);
  v.text_px = b.text_px;
  const double margin = b.margin;
  const double avail_w = width - 2 * margin;
  const double avail_h = height - 2 * margin - b.top - b.bottom;
  const double w = std::max(scene.width, 1e-9), h = std::max(scene.height, 1e-9);
  v.scale = std::max(1e-9, std::min(avail_w / w, avail_h / h));
  v.field_height = scene.height;
  v.left = std::round((width - w * v.scale) / 2);
  v.top = std::round(margin + b.top + (avail_h - h * v.scale) / 2);
  v.overlay_top = margin * 0.5;
  v.legend_top = v.top + h * v.scale + margin * 0.5;
  return v;
}

ImageSize fit_scene_size(const Scene& scene, int max_width, int max_height) {
  const double w = std::max(scene.width, 1e-9), h = std::max(scene.height, 1e-9);
  auto even_up = [](double px, int cap) {
    const int n = static_cast<int>(std::ceil(px - 1e-9));
    return std::max(16, std::min(cap, n + n % 2) & ~1);
  };
  ImageSize size{max_width & ~1, max_height & ~1};
  auto scales = [&](const ImageSize& at, double* frame_h) {
    const Bands b = bands_of(scene, at.width, at.height);
    *frame_h = 2 * b.margin + b.top + b.bottom;
    return std::pair{(at.width - 2 * b.margin) / w, (at.height - *frame_h) / h};
  };
  double frame_h = 0;
  const auto [sw, sh] = scales(size, &frame_h);
  const bool height_binds = sh <= sw;  // that side stays at the box; the other one shrinks
  // Text size and margins follow the image's smaller side, so shrinking a side can move them:
  // a few rounds settle (and stop once the size repeats).
  for (int round = 0; round < 6; ++round) {
    const auto [by_w, by_h] = scales(size, &frame_h);
    const Bands b = bands_of(scene, size.width, size.height);
    ImageSize next = size;
    if (height_binds) {
      next.width = even_up(w * by_h + 2 * b.margin, max_width);
    } else {
      next.height = even_up(h * by_w + frame_h, max_height);
    }
    if (next.width == size.width && next.height == size.height) break;
    size = next;
  }
  return size;
}

void draw_scene(const Scene& s, Canvas& c) {
  const Viewport v = layout_scene(s, c.width(), c.height());
  const SceneGrid& g = s.grid;
  // Cell corners in pixels.
  auto cell_px = [&](int col, int row) {
    return v.to_pixel(col * g.cell_size, (g.rows - row) * g.cell_size);
  };
  const Px field_a = v.to_pixel(0, s.height), field_b = v.to_pixel(s.width, 0);
  if (colors::kFree != colors::kBackground) c.fill_rect(field_a, field_b, colors::kFree);
  // Obstacles given as polygons are drawn from those; their raster cells are not drawn twice.
  const bool obstacle_cells = s.obstacles.empty();
  for (int row = 0; row < g.rows; ++row) {
    for (int col = 0; col < g.cols; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * g.cols + col;
      Rgba color = colors::kFree;
      switch (g.cells[i]) {
        case SceneCell::Obstacle:
          color = obstacle_cells ? colors::kObstacle : colors::kFree;
          break;
        case SceneCell::OutOfBounds:
          color = colors::kOutOfBounds;
          break;
        case SceneCell::Free:
          if (i < g.first_robot.size() && g.first_robot[i] > 0)
            color = coverage_color(g.first_robot[i]);
          break;
      }
      if (color == colors::kFree) continue;
      c.fill_rect(cell_px(col, row), cell_px(col + 1, row + 1), color);
    }
  }
  auto to_px = [&](const std::vector<core::Point>& poly) {
    std::vector<Px> out;
    out.reserve(poly.size());
    for (const core::Point& p : poly) out.push_back(v.to_pixel(p.x(), p.y()));
    return out;
  };
  // Robots and windows keep a visible size when cells are tiny: a disc of at least
  // kMinRobotRadiusPx, a window at least 2 pixels beyond it.
  auto radius_px = [&](const SceneRobot& r) {
    return std::max(r.radius * v.scale, kMinRobotRadiusPx);
  };
  const double e0 = s.sensing.half_extent;
  auto extent = [&](const SceneRobot& r) { return std::max(e0, (radius_px(r) + 2.0) / v.scale); };
  auto window = [&](const SceneRobot& r) {
    const double e = extent(r);
    // Clipped to the field: beyond it there is nothing to sense.
    const double x0 = std::max(0.0, r.x - e), x1 = std::min(s.width, r.x + e);
    const double y0 = std::max(0.0, r.y - e), y1 = std::min(s.height, r.y + e);
    return std::vector<Px>{v.to_pixel(x0, y1), v.to_pixel(x1, y1), v.to_pixel(x1, y0),
                           v.to_pixel(x0, y0)};
  };
  if (e0 > 0 && s.sensing.fill) {
    for (const SceneRobot& r : s.robots) {
      Rgba fill = robot_color(r.id);
      fill.a = 30;
      if (s.sensing.disc) {
        c.disc(v.to_pixel(r.x, r.y), extent(r) * v.scale, fill);
      } else {
        const std::vector<Px> box = window(r);
        c.fill_rect(box[0], box[2], fill);
      }
    }
  }
  for (const core::Polygon& o : s.obstacles) c.fill_polygon(to_px(o), colors::kObstacle);
  const std::uint8_t line_alpha =
      g.draw_lines && g.cols > 0 ? grid_line_alpha(g.cell_size * v.scale) : 0;
  if (line_alpha > 0) {
    // Axis-aligned: one-pixel bars snapped to the pixel grid are crisp without anti-aliasing
    // and far cheaper to rasterize than feathered strokes; opaque ones need no blending.
    Rgba line = colors::kGridLine;
    line.a = line_alpha;
    const Px a = cell_px(0, 0), b = cell_px(g.cols, g.rows);
    std::vector<double> xs;  // left pixel column of each vertical bar
    for (int col = 0; col <= g.cols; ++col) {
      xs.push_back(std::floor(cell_px(col, 0).x - 0.5));
      c.fill_rect({xs.back(), a.y}, {xs.back() + 1, b.y}, line);
    }
    for (int row = 0; row <= g.rows; ++row) {
      const double y = std::floor(cell_px(0, row).y - 0.5);
      if (line.a == 255) {
        c.fill_rect({a.x, y}, {b.x, y + 1}, line);
        continue;
      }
      // Translucent: between the vertical bars only, so crossings are not blended twice.
      double x = a.x;
      for (const double bar : xs) {
        if (bar > x) c.fill_rect({x, y}, {bar, y + 1}, line);
        x = std::max(x, bar + 1);
      }
      if (b.x > x) c.fill_rect({x, y}, {b.x, y + 1}, line);
    }
  }
  const double rim = std::max(1.0, std::round(v.scale * std::min(s.width, s.height) / 400.0));
  for (const core::Polygon& o : s.outlines) c.polyline(to_px(o), colors::kOutline, rim + 1, true);
  c.polyline({field_a, {field_b.x, field_a.y}, field_b, {field_a.x, field_b.y}}, colors::kOutline,
             rim, true);

  for (std::size_t r = 0; r < s.trails.size(); ++r) {
    if (s.trails[r].size() < 2) continue;
    Rgba col = robot_color(static_cast<int>(r) + 1);
    col.a = 200;
    c.polyline(to_px(s.trails[r]), col, std::max(1.5, v.scale * 0.06), false);
  }
  if (e0 > 0) {
    for (const SceneRobot& r : s.robots) {
      Rgba col = robot_color(r.id);
      col.a = 170;
      const double e = extent(r);
      const double w = std::max(1.0, v.scale * 0.03), dash = std::max(3.0, v.scale * 0.15);
      if (s.sensing.disc) {
        std::vector<Px> ring;
        const Px o = v.to_pixel(r.x, r.y);
        for (int i = 0; i < 72; ++i)
          ring.push_back({o.x + e * v.scale * std::cos(i * M_PI / 36),
                          o.y + e * v.scale * std::sin(i * M_PI / 36)});
        c.polyline(ring, col, w, true, dash);
      } else {
        c.polyline(window(r), col, w, true, dash);
      }
    }
  }
  for (const SceneRobot& r : s.robots) {
    const Px p = v.to_pixel(r.x, r.y);
    const double rad = radius_px(r);
    const double border = std::max(1.0, rad * 0.12);
    c.disc(p, rad, colors::kOutline);
    c.disc(p, rad - border, robot_color(r.id));
    if (r.has_heading) {  // a radius towards the front: a differential robot's heading
      const Px tip =
          v.to_pixel(r.x + r.radius * std::cos(r.heading), r.y + r.radius * std::sin(r.heading));
      c.polyline({p, tip}, colors::kOutline, std::max(1.0, border), false);
    }
  }
  for (const SceneRobot& r : s.robots) {  // labels after all discs: one text run
    const Px p = v.to_pixel(r.x, r.y);
    const double rad = r.radius * v.scale;
    const int px = static_cast<int>(std::lround(rad * 1.1));
    if (s.show_ids && px >= 7) {
      TextStyle t;
      t.pixel_size = px;
      t.color = {255, 255, 255, 255};
      t.h = HAlign::Center;
      t.v = VAlign::Middle;
      c.text(p, std::to_string(r.id), t);
    }
  }
  const double line = std::round(v.text_px * 1.35);
  for (std::size_t i = 0; i < s.overlay.size(); ++i) {
    TextStyle t;
    t.pixel_size = v.text_px;
    t.color = colors::kText;
    t.v = VAlign::Top;
    // Lines wider than the field shrink to fit.
    const double x0 = std::min(v.left, std::max(8.0, c.width() * 0.02));
    while (t.pixel_size > 8 && c.text_width(s.overlay[i], t.pixel_size) > c.width() - 2 * x0)
      --t.pixel_size;
    c.text({x0, v.overlay_top + line * static_cast<double>(i)}, s.overlay[i], t);
  }
  if (s.legend_robots > 0) {
    if (compact_legend(s)) {
      draw_compact_legend(s, v, c);
    } else {
      draw_list_legend(s, v, c);
    }
  }
}

}  // namespace fieldcov::render
