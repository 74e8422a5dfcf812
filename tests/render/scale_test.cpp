// Pictures of large fields: grid lines that fade with the cells' size on screen, robots drawn at
// a visible minimum size, the compact legend of a large team, the list legend that shrinks to
// fit, and image sizes fitted to a field's aspect.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "render/color.h"
#include "render/raster_canvas.h"
#include "render/renderer.h"

namespace fieldcov::render {
namespace {

Renderer& renderer() {
  static Renderer r;
  return r;
}

// An all-free field of cols x rows one-metre cells.
Scene free_field(int cols, int rows) {
  Scene s;
  s.width = cols;
  s.height = rows;
  s.grid.cols = cols;
  s.grid.rows = rows;
  s.grid.cells.assign(static_cast<std::size_t>(cols) * rows, SceneCell::Free);
  s.grid.first_robot.assign(s.grid.cells.size(), 0);
  s.show_ids = false;
  return s;
}

// A colour blended over white at `alpha`, as the canvases blend (straight alpha).
Rgba over_white(Rgba c, std::uint8_t alpha) {
  auto mix = [&](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround((v * alpha + 255.0 * (255 - alpha)) / 255.0));
  };
  return {mix(c.r), mix(c.g), mix(c.b), 255};
}

bool near(Rgba a, Rgba b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

TEST(GridLines, AlphaFadesWithTheCellSize) {
  EXPECT_EQ(grid_line_alpha(2.0), 0);
  EXPECT_EQ(grid_line_alpha(3.99), 0);
  EXPECT_EQ(grid_line_alpha(4.0), 0);
  EXPECT_EQ(grid_line_alpha(6.0), 128);
  EXPECT_EQ(grid_line_alpha(kGridOpaquePx), 255);
  EXPECT_EQ(grid_line_alpha(64.0), 255);
  int last = 0;
  for (double px = 4.0; px <= kGridOpaquePx; px += 0.25) {
    EXPECT_GE(grid_line_alpha(px), last) << px;
    last = grid_line_alpha(px);
  }
  EXPECT_EQ(grid_line_alpha(std::nan("")), 0);
}

// The pixel column of the vertical line at the left of cell `col`, and a row inside cell `row`.
struct LinePixel {
  int x, y;
};
LinePixel line_pixel(const Scene& s, const Viewport& v, int col, int row) {
  const Px left = v.to_pixel(col, s.height - row - 0.5);
  return {static_cast<int>(std::floor(left.x - 0.5)), static_cast<int>(left.y)};
}

TEST(GridLines, OpaqueOnSmallFieldsTranslucentOnLargeOnesGoneOnHugeOnes) {
  {  // 12 x 12 at 800: 60 px a cell, lines as they always were
    const Scene s = free_field(12, 12);
    const Image img = renderer().render(s, 800, 800);
    const Viewport v = layout_scene(s, 800, 800);
    const LinePixel p = line_pixel(s, v, 6, 6);
    EXPECT_EQ(img.at(p.x, p.y), colors::kGridLine);
  }
  {  // 150 x 150 at 1000: about 6.4 px a cell
    const Scene s = free_field(150, 150);
    const Image img = renderer().render(s, 1000, 1000);
    const Viewport v = layout_scene(s, 1000, 1000);
    const std::uint8_t alpha = grid_line_alpha(v.scale);
    ASSERT_GT(alpha, 0);
    ASSERT_LT(alpha, 255);
    const LinePixel p = line_pixel(s, v, 75, 75);
    EXPECT_TRUE(near(img.at(p.x, p.y), over_white(colors::kGridLine, alpha), 2));
    EXPECT_EQ(img.at(p.x + 3, p.y), colors::kFree);  // inside the cell
    // Where a horizontal line crosses it, blended once (no darker dot at the crossing).
    const int y_line = static_cast<int>(std::floor(v.to_pixel(0, s.height - 75).y - 0.5));
    EXPECT_EQ(img.at(p.x, y_line), img.at(p.x, p.y));
    EXPECT_EQ(img.at(p.x + 3, y_line), img.at(p.x, p.y));
  }
  {  // 300 x 300 at 1000: 3.3 px a cell, no lines: the field's inside is all white
    const Scene s = free_field(300, 300);
    const Image img = renderer().render(s, 1000, 1000);
    const Viewport v = layout_scene(s, 1000, 1000);
    const Px a = v.to_pixel(10, 290), b = v.to_pixel(290, 10);
    int ink = 0;
    for (int y = static_cast<int>(a.y); y < static_cast<int>(b.y); ++y)
      for (int x = static_cast<int>(a.x); x < static_cast<int>(b.x); ++x)
        ink += img.at(x, y) != colors::kFree;
    EXPECT_EQ(ink, 0);
  }
}

// Pixels within `tolerance` of `c` (per channel) in the square of `r` pixels around `p`.
int count_near(const Image& img, Px p, int r, Rgba c, int tolerance) {
  int n = 0;
  for (int y = static_cast<int>(p.y) - r; y <= static_cast<int>(p.y) + r; ++y)
    for (int x = static_cast<int>(p.x) - r; x <= static_cast<int>(p.x) + r; ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height)
        n += near(img.at(x, y), c, tolerance);
  return n;
}

TEST(Robots, KeepAVisibleSizeWhenCellsAreTiny) {
  Scene s = free_field(256, 256);
  for (int k = 0; k < 64; ++k)  // an 8 x 8 lattice of robots, 0.38 cells in radius
    s.robots.push_back({16.5 + 32 * (k % 8), 16.5 + 32 * (k / 8), 0.38, k + 1});
  s.sensing.half_extent = 2.5;  // delta 2
  s.sensing.fill = false;
  const Image img = renderer().render(s, 1000, 1000);
  const Viewport v = layout_scene(s, 1000, 1000);
  ASSERT_LT(0.38 * v.scale, 2.0);  // the true disc would be under 2 px in radius
  for (const SceneRobot& r : s.robots) {
    const Px p = v.to_pixel(r.x, r.y);
    EXPECT_GE(count_near(img, p, 4, robot_color(r.id), 16), 9) << "robot " << r.id;
    EXPECT_GE(count_near(img, p, 5, colors::kOutline, 60), 8) << "robot " << r.id << "'s rim";
  }
  // The same on the CPU canvas (train's coverage.png).
  Font font;
  const Image cpu = raster_scene(s, 1000, 1000, font);
  for (const SceneRobot& r : s.robots)
    EXPECT_GE(count_near(cpu, v.to_pixel(r.x, r.y), 4, robot_color(r.id), 16), 9) << r.id;
}

TEST(Legend, ManyRobotsGetTheCompactLegend) {
  EXPECT_EQ(compact_legend_caption(64), "64 robots, coloured by index");
  Scene s = free_field(256, 256);
  s.legend_title = "Covered first by robot";
  s.legend_robots = kLegendListMax;
  EXPECT_FALSE(compact_legend(s));
  s.legend_robots = 64;
  EXPECT_TRUE(compact_legend(s));
  const ImageSize size = fit_scene_size(s, 1920, 1080);
  const Image img = renderer().render(s, size.width, size.height);
  const Viewport v = layout_scene(s, size.width, size.height);
  // Every robot's two colours are in the strip, below the field, in index order.
  int last_x = -1;
  for (int id = 1; id <= 64; ++id) {
    int first_x = -1, covered = 0;
    for (int y = static_cast<int>(v.legend_top); y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        if (img.at(x, y) == robot_color(id) && first_x < 0) first_x = x;
        covered += img.at(x, y) == coverage_color(id);
      }
    ASSERT_GE(first_x, 0) << "robot " << id << " missing from the strip";
    EXPECT_GT(covered, 10) << "robot " << id;
    EXPECT_GT(first_x, last_x) << "robot " << id;
    last_x = first_x;
  }
  // The caption is written: dark text in the band's first line.
  int dark = 0;
  for (int y = static_cast<int>(v.legend_top); y < static_cast<int>(v.legend_top) + v.text_px; ++y)
    for (int x = 0; x < img.width / 2; ++x) dark += img.at(x, y).r < 100;
  EXPECT_GT(dark, 100);
}

TEST(Legend, AListTooWideForTheImageShrinksToFit) {
  Scene s = free_field(60, 60);
  s.legend_title = "Covered first by robot";
  s.legend_robots = 16;
  const Image img = renderer().render(s, 800, 880);
  const Viewport v = layout_scene(s, 800, 880);
  for (int id = 1; id <= 16; ++id) {  // each robot's box is in the band
    int covered = 0;
    for (int y = static_cast<int>(v.legend_top); y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) covered += img.at(x, y) == coverage_color(id);
    EXPECT_GT(covered, 20) << "robot " << id;
  }
  // Nothing runs into the right edge.
  for (int y = static_cast<int>(v.legend_top); y < img.height; ++y)
    EXPECT_EQ(img.at(img.width - 1, y), colors::kBackground) << y;
}

TEST(FitSceneSize, FollowsTheFieldsAspectInTheBox) {
  Scene square = free_field(256, 256);
  square.overlay = {"a", "b"};
  const ImageSize sq = fit_scene_size(square, 1920, 1080);
  EXPECT_EQ(sq.height, 1080);
  EXPECT_LT(sq.width, 1100);
  EXPECT_EQ(sq.width % 2, 0);
  // The field fills the width: its margins are no wider than at the top and bottom.
  const Viewport v = layout_scene(square, sq.width, sq.height);
  EXPECT_LE(v.left, std::max(4.0, std::round(sq.width * 0.02)) + 2);
  Scene wide = free_field(256, 64);
  wide.overlay = {"a", "b"};
  const ImageSize w = fit_scene_size(wide, 1920, 1080);
  EXPECT_EQ(w.width, 1920);
  EXPECT_LT(w.height, 700);
  EXPECT_EQ(w.height % 2, 0);
}

}  // namespace
}  // namespace fieldcov::render
