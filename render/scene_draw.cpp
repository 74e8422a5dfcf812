// The field drawing, written once against Canvas.
#include <algorithm>
#include <cmath>

#include "render/renderer.h"

namespace fieldcov::render {

Viewport layout_scene(const Scene& scene, int width, int height) {
  Viewport v;
  v.text_px = std::clamp(static_cast<int>(std::lround(std::min(width, height) * 0.032)), 10, 40);
  const double line = std::round(v.text_px * 1.35);
  const double margin = std::max(4.0, std::round(std::min(width, height) * 0.02));
  const double band_top =
      scene.overlay.empty() ? 0.0 : line * static_cast<double>(scene.overlay.size()) + margin * 0.5;
  const double band_bottom = scene.legend_robots > 0 ? line + margin * 0.5 : 0.0;
  const double avail_w = width - 2 * margin;
  const double avail_h = height - 2 * margin - band_top - band_bottom;
  const double w = std::max(scene.width, 1e-9), h = std::max(scene.height, 1e-9);
  v.scale = std::max(1e-9, std::min(avail_w / w, avail_h / h));
  v.field_height = scene.height;
  v.left = std::round((width - w * v.scale) / 2);
  v.top = std::round(margin + band_top + (avail_h - h * v.scale) / 2);
  v.overlay_top = margin * 0.5;
  v.legend_top = v.top + h * v.scale + margin * 0.5;
  return v;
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
  const double e = s.sensing.half_extent;
  auto window = [&](const SceneRobot& r) {
    // Clipped to the field: beyond it there is nothing to sense.
    const double x0 = std::max(0.0, r.x - e), x1 = std::min(s.width, r.x + e);
    const double y0 = std::max(0.0, r.y - e), y1 = std::min(s.height, r.y + e);
    return std::vector<Px>{v.to_pixel(x0, y1), v.to_pixel(x1, y1), v.to_pixel(x1, y0),
                           v.to_pixel(x0, y0)};
  };
  if (e > 0 && s.sensing.fill) {
    for (const SceneRobot& r : s.robots) {
      Rgba fill = robot_color(r.id);
      fill.a = 30;
      if (s.sensing.disc) {
        c.disc(v.to_pixel(r.x, r.y), e * v.scale, fill);
      } else {
        const std::vector<Px> box = window(r);
        c.fill_rect(box[0], box[2], fill);
      }
    }
  }
  for (const core::Polygon& o : s.obstacles) c.fill_polygon(to_px(o), colors::kObstacle);
  if (g.draw_lines && g.cols > 0 && g.cell_size * v.scale >= 4.0) {
    // Axis-aligned: one-pixel opaque bars snapped to the pixel grid are crisp without
    // anti-aliasing and far cheaper to rasterize than feathered strokes.
    const Px a = cell_px(0, 0), b = cell_px(g.cols, g.rows);
    for (int col = 0; col <= g.cols; ++col) {
      const double x = std::floor(cell_px(col, 0).x - 0.5);
      c.fill_rect({x, a.y}, {x + 1, b.y}, colors::kGridLine);
    }
    for (int row = 0; row <= g.rows; ++row) {
      const double y = std::floor(cell_px(0, row).y - 0.5);
      c.fill_rect({a.x, y}, {b.x, y + 1}, colors::kGridLine);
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
  if (e > 0) {
    for (const SceneRobot& r : s.robots) {
      Rgba col = robot_color(r.id);
      col.a = 170;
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
    const double rad = r.radius * v.scale;
    const double border = std::max(1.0, rad * 0.12);
    c.disc(p, rad, colors::kOutline);
    c.disc(p, rad - border, robot_color(r.id));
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
    TextStyle t;
    t.pixel_size = v.text_px;
    t.color = colors::kText;
    t.v = VAlign::Middle;
    const double y = v.legend_top + line / 2;
    double x = v.left;
    if (!s.legend_title.empty()) {
      c.text({x, y}, s.legend_title, t);
      x += c.text_width(s.legend_title, v.text_px) + v.text_px * 0.6;
    }
    const double box = v.text_px * 0.8;
    for (int id = 1; id <= s.legend_robots; ++id) {
      c.fill_rect({x, y - box / 2}, {x + box, y + box / 2}, coverage_color(id));
      c.polyline(
          {{x, y - box / 2}, {x + box, y - box / 2}, {x + box, y + box / 2}, {x, y + box / 2}},
          robot_color(id), 1.5, true);
      x += box + v.text_px * 0.3;
      const std::string label = std::to_string(id);
      c.text({x, y}, label, t);
      x += c.text_width(label, v.text_px) + v.text_px * 0.8;
    }
  }
}

}  // namespace fieldcov::render
