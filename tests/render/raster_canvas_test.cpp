// The CPU canvas at pixel level: exact rectangles, concave fills, stroke widths, dashes, discs,
// text inside its measured box, vertical text, blending; and that it draws a figure and a scene
// like the GL canvas does.
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "render/font.h"
#include "render/raster_canvas.h"
#include "render/renderer.h"

namespace fieldcov::render {
namespace {

Font& font() {
  static Font f;
  return f;
}

constexpr Rgba kWhite{255, 255, 255, 255};
constexpr Rgba kBlack{0, 0, 0, 255};

// Pixels of `image` in [x0, x1) x [y0, y1) that are not white.
int inked(const Image& image, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += image.at(x, y) != kWhite;
  return n;
}

// Sum of darkness (0 white .. 1 black) of the red channel over the whole image.
double ink(const Image& image) {
  double sum = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) sum += (255 - image.at(x, y).r) / 255.0;
  return sum;
}

TEST(RasterCanvas, StartsAsTheBackground) {
  RasterCanvas c(7, 5, font(), {10, 20, 30, 255});
  EXPECT_EQ(c.image().width, 7);
  EXPECT_EQ(c.image().height, 5);
  EXPECT_EQ(c.image().at(6, 4), (Rgba{10, 20, 30, 255}));
}

TEST(RasterCanvas, FilledRectCoversExactlyItsPixels) {
  RasterCanvas c(20, 20, font());
  const Rgba red{200, 30, 40, 255};
  c.fill_rect({3, 4}, {9, 15}, red);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      const bool in = x >= 3 && x < 9 && y >= 4 && y < 15;
      ASSERT_EQ(c.image().at(x, y), in ? red : kWhite) << x << "," << y;
    }
}

TEST(RasterCanvas, ConcavePolygonLeavesItsNotchEmpty) {
  // A U: 30 x 30 with a 10 x 20 notch cut from the top middle.
  RasterCanvas c(40, 40, font());
  c.fill_polygon({{5, 5}, {15, 5}, {15, 25}, {25, 25}, {25, 5}, {35, 5}, {35, 35}, {5, 35}},
                 kBlack);
  EXPECT_EQ(inked(c.image(), 16, 5, 25, 24), 0);          // the notch
  EXPECT_EQ(c.image().at(10, 10), kBlack);                // left arm
  EXPECT_EQ(c.image().at(30, 10), kBlack);                // right arm
  EXPECT_EQ(c.image().at(20, 30), kBlack);                // the base under the notch
  EXPECT_EQ(inked(c.image(), 0, 0, 40, 5), 0);            // nothing above
  EXPECT_NEAR(ink(c.image()), 30.0 * 30 - 10 * 20, 1.0);  // exact area coverage
}

TEST(RasterCanvas, PolygonWindingDoesNotMatter) {
  RasterCanvas cw(20, 20, font()), ccw(20, 20, font());
  cw.fill_polygon({{2, 2}, {17.5, 3}, {10, 16}}, kBlack);
  ccw.fill_polygon({{10, 16}, {17.5, 3}, {2, 2}}, kBlack);
  EXPECT_EQ(cw.image().rgba, ccw.image().rgba);
}

TEST(RasterCanvas, PolylineIsAsWideAsAsked) {
  for (double w : {1.0, 3.0, 6.0}) {
    RasterCanvas c(60, 40, font());
    c.polyline({{5, 20}, {55, 20}}, kBlack, w, false);
    double column = 0;  // ink across the line at x = 30
    for (int y = 0; y < 40; ++y) column += (255 - c.image().at(30, y).r) / 255.0;
    EXPECT_NEAR(column, w, 0.05) << "width " << w;
    EXPECT_EQ(inked(c.image(), 0, 0, 4, 40), 0) << "butt end, nothing before the start";
  }
}

TEST(RasterCanvas, ThickCornersHaveNoGap) {
  // An L of width 8: the outer corner pixel just inside the joint is covered.
  RasterCanvas c(60, 60, font());
  c.polyline({{10, 10}, {40, 10}, {40, 50}}, kBlack, 8.0, false);
  EXPECT_EQ(c.image().at(42, 10), kBlack);
  EXPECT_EQ(c.image().at(40, 8), kBlack);
  EXPECT_EQ(c.image().at(25, 10), kBlack);
  EXPECT_EQ(c.image().at(40, 30), kBlack);
  EXPECT_EQ(c.image().at(25, 30), kWhite);
}

TEST(RasterCanvas, OverlappingPartsOfOneStrokeBlendOnce) {
  // A half-transparent closed square: its corners (joins and two quads) are no darker than
  // its sides.
  RasterCanvas c(40, 40, font());
  c.polyline({{10, 10}, {30, 10}, {30, 30}, {10, 30}}, {0, 0, 0, 128}, 4.0, true);
  EXPECT_EQ(c.image().at(10, 10), c.image().at(20, 10));
  EXPECT_EQ(c.image().at(20, 10), (Rgba{127, 127, 127, 255}));
}

TEST(RasterCanvas, DashesHaveGaps) {
  RasterCanvas c(120, 20, font());
  c.polyline({{0, 10}, {120, 10}}, kBlack, 2.0, false, 10.0);
  // 10 px on, 7 px off: [0, 10) inked, [10, 17) empty, [17, 27) inked, ...
  EXPECT_EQ(c.image().at(5, 10), kBlack);
  EXPECT_EQ(c.image().at(13, 10), kWhite);
  EXPECT_EQ(c.image().at(22, 10), kBlack);
  EXPECT_EQ(c.image().at(30, 10), kWhite);
  int on = 0;
  for (int x = 0; x < 120; ++x) on += c.image().at(x, 10) != kWhite;
  EXPECT_NEAR(on, 120 * 10 / 17.0, 4);
}

TEST(RasterCanvas, DashPatternContinuesAcrossVertices) {
  // The same dashes as one straight line, drawn as two collinear segments.
  RasterCanvas one(120, 20, font()), two(120, 20, font());
  one.polyline({{0, 10}, {120, 10}}, kBlack, 2.0, false, 10.0);
  two.polyline({{0, 10}, {43, 10}, {120, 10}}, kBlack, 2.0, false, 10.0);
  for (int x = 0; x < 120; ++x) EXPECT_EQ(one.image().at(x, 10), two.image().at(x, 10)) << x;
}

TEST(RasterCanvas, DiscAreaIsPiRSquared) {
  for (double r : {3.0, 7.5, 20.0}) {
    RasterCanvas c(64, 64, font());
    c.disc({32.3, 31.6}, r, kBlack);
    EXPECT_NEAR(ink(c.image()), std::numbers::pi * r * r, 0.02 * std::numbers::pi * r * r + 1)
        << "r " << r;
    EXPECT_EQ(c.image().at(32, 31), kBlack);
    EXPECT_EQ(inked(c.image(), 0, 0, 64, static_cast<int>(31.6 - r - 1)), 0);
  }
}

TEST(RasterCanvas, HalfAlphaOverWhiteGivesTheMidColour) {
  RasterCanvas c(10, 10, font());
  c.fill_rect({0, 0}, {10, 10}, {0, 0, 255, 128});
  const Rgba p = c.image().at(5, 5);
  EXPECT_EQ(p.r, 127);
  EXPECT_EQ(p.g, 127);
  EXPECT_EQ(p.b, 255);
  EXPECT_EQ(p.a, 255);
}

TEST(RasterCanvas, TextStaysInsideItsMeasuredBox) {
  RasterCanvas c(200, 60, font());
  TextStyle st;
  st.pixel_size = 20;
  st.color = kBlack;
  const std::string s = "Episode 42 · δ";
  const double w = c.text_width(s, 20);
  EXPECT_DOUBLE_EQ(w, font().width(s, 20));  // the GL canvas's measure
  c.text({20, 40}, s, st);
  const FontAtlas& a = font().atlas(20);
  const int top = static_cast<int>(std::floor(40 - a.ascent)) - 1;
  const int bottom = static_cast<int>(std::ceil(40 - a.descent)) + 1;
  const int right = static_cast<int>(std::ceil(20 + w)) + 1;
  EXPECT_GT(inked(c.image(), 20, top, right, bottom), 150);
  EXPECT_EQ(inked(c.image(), 0, 0, 200, 60) - inked(c.image(), 19, top, right, bottom), 0);
}

TEST(RasterCanvas, TextWidthIsTheDrawnAdvance) {
  // Font::width measures from the face's metrics without baking an atlas: it must agree
  // exactly with the advance the glyph quads are laid out with, at every size.
  Font f;
  for (int px : {8, 15, 17, 20, 26, 40}) {
    for (const std::string s :
         {"", "Episode", "paper-12x12 · N = 3, δ = 2", "ΔΩ → ≤ ±", "tab\tand \xff bad", "中"}) {
      std::vector<GlyphQuad> quads;
      const float w = f.width(s, px);  // before the atlas of this size exists
      EXPECT_EQ(w, f.layout(s, px, &quads)) << px << " '" << s << "'";
      EXPECT_EQ(w, f.width(s, px)) << px << " '" << s << "'";
    }
  }
}

TEST(RasterCanvas, VerticalTextIsTallerThanWide) {
  RasterCanvas c(60, 200, font());
  TextStyle st;
  st.pixel_size = 16;
  st.color = kBlack;
  st.vertical = true;
  st.h = HAlign::Center;
  st.v = VAlign::Top;
  c.text({10, 100}, "Joint steps", st);
  int x0 = 60, x1 = -1, y0 = 200, y1 = -1;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 60; ++x)
      if (c.image().at(x, y) != kWhite)
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  ASSERT_GE(x1, 0) << "nothing drawn";
  EXPECT_GT(y1 - y0, 3 * (x1 - x0));
  EXPECT_NEAR(y1 - y0 + 1, font().width("Joint steps", 16), 3);
  EXPECT_NEAR((y0 + y1) / 2.0, 100, 2);  // centred on the anchor along the reading direction
  EXPECT_GE(x0, 10);                     // the top of the letters faces the anchor's left
}

// The CPU and GL pictures of the same drawing differ only in anti-aliasing details.
double mean_difference(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i)
    sum += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
  return sum / static_cast<double>(a.rgba.size());
}

TEST(RasterCanvas, DrawsAFigureLikeTheGlCanvas) {
  Figure f;
  f.title = "a title";
  f.x_label = "Episode";
  f.y_label = "Joint steps";
  f.log_y = true;
  Series s;
  s.label = "steps";
  for (int i = 1; i <= 200; ++i) {
    s.x.push_back(i);
    s.y.push_back(30 + 1000.0 / i + (i % 7) * 3);
  }
  Series bound;
  bound.label = "bound";
  bound.dash = 9;
  bound.color = {200, 40, 40, 255};
  bound.x = {1, 200};
  bound.y = {29, 29};
  f.series = {s, bound};
  Renderer gl;
  EXPECT_LT(mean_difference(raster_figure(f, font()), gl.render(f)), 0.5);
}

TEST(RasterCanvas, DrawsASceneLikeTheGlCanvas) {
  Scene s;
  s.width = 4;
  s.height = 3;
  s.grid = {
      4,   3, 1.0, std::vector<SceneCell>(12, SceneCell::Free), std::vector<std::uint16_t>(12, 0),
      true};
  s.grid.cells[0] = SceneCell::Obstacle;
  s.grid.first_robot[5] = 1;
  s.grid.first_robot[6] = 2;
  s.robots = {{1.5, 0.5, 0.3, 1}, {3.5, 1.5, 0.3, 2}};
  s.sensing.half_extent = 1.0;
  s.overlay = {"two robots", "step 3"};
  s.legend_robots = 2;
  Renderer gl;
  EXPECT_LT(mean_difference(raster_scene(s, 320, 300, font()), gl.render(s, 320, 300)), 0.5);
}

}  // namespace
}  // namespace fieldcov::render
