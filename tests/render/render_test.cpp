// The renderer against known scenes: colours at known pixels, orientation, sizes, PNG round trip,
// text, palette, figures (PNG and SVG), triangulation and the ffmpeg video writer.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "render/color.h"
#include "render/figure.h"
#include "render/geometry2d.h"
#include "render/renderer.h"
#include "render/svg.h"
#include "render/video.h"
#include "support/ffprobe.h"
#include "support/tmpdir.h"

namespace fieldcov::render {
namespace {

namespace fs = std::filesystem;

// One renderer for the whole binary (creating a context costs a few milliseconds).
Renderer& renderer() {
  static Renderer r;
  return r;
}

// A 4 x 3 field: row 0 (top) = obstacle, covered by robot 2, outside, free; rows 1-2 free;
// robot 1 in cell (1, 2), robot 3 in cell (3, 1).
Scene known_scene() {
  Scene s;
  s.width = 4;
  s.height = 3;
  s.grid.cols = 4;
  s.grid.rows = 3;
  s.grid.cells.assign(12, SceneCell::Free);
  s.grid.first_robot.assign(12, 0);
  s.grid.cells[0] = SceneCell::Obstacle;
  s.grid.first_robot[1] = 2;
  s.grid.cells[2] = SceneCell::OutOfBounds;
  s.robots = {{1.5, 0.5, 0.4, 1}, {3.5, 1.5, 0.4, 3}};
  s.show_ids = false;
  return s;
}

Px cell_centre_px(const Viewport& v, int col, int row, int rows) {
  return v.to_pixel(col + 0.5, rows - row - 0.5);
}

Rgba at(const Image& img, Px p) { return img.at(static_cast<int>(p.x), static_cast<int>(p.y)); }

std::string hex(Rgba c) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x%02x", c.r, c.g, c.b, c.a);
  return buf;
}

TEST(Render, ImageHasTheRequestedSize) {
  const Image img = renderer().render(known_scene(), 400, 300);
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
  EXPECT_EQ(img.rgba.size(), 400u * 300u * 4u);
  const Image other = renderer().render(known_scene(), 123, 77);
  EXPECT_EQ(other.width, 123);
  EXPECT_EQ(other.height, 77);
}

TEST(Render, KnownPixels) {
  const Scene s = known_scene();
  const Image img = renderer().render(s, 400, 300);
  const Viewport v = layout_scene(s, 400, 300);
  EXPECT_EQ(hex(at(img, cell_centre_px(v, 0, 0, 3))), hex(colors::kObstacle));
  EXPECT_EQ(hex(at(img, cell_centre_px(v, 1, 0, 3))), hex(coverage_color(2)));
  EXPECT_EQ(hex(at(img, cell_centre_px(v, 2, 0, 3))), hex(colors::kOutOfBounds));
  EXPECT_EQ(hex(at(img, cell_centre_px(v, 3, 0, 3))), hex(colors::kFree));
  // Robot centres (ids off: the label would sit there).
  EXPECT_EQ(hex(at(img, v.to_pixel(1.5, 0.5))), hex(robot_color(1)));
  EXPECT_EQ(hex(at(img, v.to_pixel(3.5, 1.5))), hex(robot_color(3)));
  // Outside the field: the page background.
  EXPECT_EQ(hex(img.at(1, 1)), hex(colors::kBackground));
}

TEST(Render, TopRowOfTheFieldIsAtTheTopOfTheImage) {
  Scene s = known_scene();
  s.robots.clear();
  const Image img = renderer().render(s, 400, 300);
  const Viewport v = layout_scene(s, 400, 300);
  const Px top = cell_centre_px(v, 0, 0, 3), bottom = cell_centre_px(v, 0, 2, 3);
  ASSERT_LT(top.y, bottom.y);
  EXPECT_EQ(hex(at(img, top)), hex(colors::kObstacle));
  EXPECT_EQ(hex(at(img, bottom)), hex(colors::kFree));
  // Scanning down the first column: obstacle first, free below.
  int first_dark = -1, first_white = -1;
  for (int y = 0; y < 300; ++y) {
    const Rgba c = img.at(static_cast<int>(top.x), y);
    if (first_dark < 0 && c == colors::kObstacle) first_dark = y;
    if (first_dark >= 0 && first_white < 0 && c == colors::kFree) first_white = y;
  }
  EXPECT_GE(first_dark, 0);
  EXPECT_GT(first_white, first_dark);
}

TEST(Render, ObstaclePolygonsAreFilled) {
  Scene s = known_scene();
  s.robots.clear();
  // An L-shaped (concave) obstacle over cells (0,1), (0,2), (1,2) in metres.
  s.obstacles = {{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  const Image img = renderer().render(s, 400, 300);
  const Viewport v = layout_scene(s, 400, 300);
  EXPECT_EQ(hex(at(img, v.to_pixel(0.5, 1.5))), hex(colors::kObstacle));
  EXPECT_EQ(hex(at(img, v.to_pixel(1.5, 0.5))), hex(colors::kObstacle));
  EXPECT_EQ(hex(at(img, v.to_pixel(1.5, 1.5))), hex(colors::kFree));  // the notch of the L
}

TEST(Render, RobotIdsAndOverlayTextAreDrawn) {
  Scene s = known_scene();
  s.show_ids = true;
  s.overlay = {"episode 1   step 12   coverage 41.7 %"};
  const Image img = renderer().render(s, 400, 320);
  const Viewport v = layout_scene(s, 400, 320);
  // White label pixels on robot 1's disc.
  int white = 0;
  const Px c = v.to_pixel(1.5, 0.5);
  for (int dy = -8; dy <= 8; ++dy)
    for (int dx = -8; dx <= 8; ++dx) {
      const Rgba p = img.at(static_cast<int>(c.x) + dx, static_cast<int>(c.y) + dy);
      white += p.r > 230 && p.g > 230 && p.b > 230;
    }
  EXPECT_GT(white, 5);
  // Dark text pixels in the band above the field.
  int dark = 0;
  for (int y = 0; y < static_cast<int>(v.top) - 2; ++y)
    for (int x = 0; x < 400; ++x) dark += img.at(x, y).r < 100;
  EXPECT_GT(dark, 50);
}

TEST(Render, PngDecodesWithTheRightSizeAndPixels) {
  const Image img = renderer().render(known_scene(), 200, 150);
  const testing::TestDir dir;
  const fs::path file = dir / "scene.png";
  write_png(file.string(), img);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(file.c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 200);
  EXPECT_EQ(h, 150);
  EXPECT_EQ(0, std::memcmp(data, img.rgba.data(), img.rgba.size()));  // top row first
  stbi_image_free(data);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(Render, PaletteStaysDistinguishableForTwentyRobots) {
  for (int a = 1; a <= 20; ++a) {
    for (int b = a + 1; b <= 20; ++b) {
      const Rgba ca = robot_color(a), cb = robot_color(b);
      const int d = std::abs(ca.r - cb.r) + std::abs(ca.g - cb.g) + std::abs(ca.b - cb.b);
      EXPECT_GT(d, 40) << a << " vs " << b;
    }
    EXPECT_NE(coverage_color(a), robot_color(a));
  }
  EXPECT_NE(robot_color(21), robot_color(22));
}

TEST(Render, MissingFontIsAClearError) {
  RendererConfig config;
  config.font_path = "/nonexistent/DejaVuSans.ttf";
  try {
    Renderer r(config);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/DejaVuSans.ttf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos);
  }
}

TEST(Render, TriangulationCoversAConcavePolygon) {
  const std::vector<Px> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  double area = 0;
  for (const auto& t : triangulate(l)) {
    const Px a = l[t[0]], b = l[t[1]], c = l[t[2]];
    area += std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
  }
  EXPECT_DOUBLE_EQ(area, 3.0);
}

Figure known_figure() {
  Figure f;
  f.title = "test";
  f.x_label = "Episode";
  f.y_label = "Steps";
  f.log_y = true;
  Series s;
  s.label = "steps";
  s.color = {16, 64, 140, 255};
  s.width = 2.5;
  for (int i = 1; i <= 100; ++i) {
    s.x.push_back(i);
    s.y.push_back(1000.0 / i + 20);
  }
  f.series = {s};
  return f;
}

TEST(Figure, PngHasAxesAndCurve) {
  const Image img = renderer().render(known_figure());
  EXPECT_EQ(img.width, 960);
  EXPECT_EQ(img.height, 560);
  int ink = 0, curve = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgba c = img.at(x, y);
      ink += c.r < 60 && c.g < 60 && c.b < 60;
      curve += c == Rgba{16, 64, 140, 255};
    }
  EXPECT_GT(ink, 1000);  // axes, ticks, labels
  EXPECT_GT(curve, 500);
}

TEST(Figure, SvgIsWellFormedEnough) {
  const std::string svg = figure_svg(known_figure(), &renderer().font());
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find(">Episode</text>"), std::string::npos);
  // Every opened element is closed (all are self-closing except <svg> and <text>).
  std::size_t open = 0, close = 0;
  for (std::size_t p = svg.find("<text"); p != std::string::npos; p = svg.find("<text", p + 1))
    ++open;
  for (std::size_t p = svg.find("</text>"); p != std::string::npos; p = svg.find("</text>", p + 1))
    ++close;
  EXPECT_EQ(open, close);
}

TEST(Figure, LogTicksLabelDecades) {
  const auto ticks = log_ticks(10, 10000);
  std::set<std::string> labels;
  for (const Tick& t : ticks)
    if (!t.label.empty()) labels.insert(t.label);
  EXPECT_EQ(labels, (std::set<std::string>{"10", "100", "1000", "10000"}));
  labels.clear();
  for (const Tick& t : log_ticks(20, 2000))  // two decades: 2 and 5 labelled too
    if (!t.label.empty()) labels.insert(t.label);
  EXPECT_EQ(labels, (std::set<std::string>{"20", "50", "100", "200", "500", "1000", "2000"}));
  const auto lin = linear_ticks(0, 1000, 6);
  EXPECT_EQ(lin.front().label, "0");
  EXPECT_EQ(lin.back().label, "1000");
}

std::string probe(const fs::path& file) { return testing::ffprobe_summary(file); }

TEST(Video, FfprobeSeesTheRequestedSizeAndFrameCount) {
  const testing::TestDir dir;
  const fs::path file = dir / "clip.mp4";
  VideoConfig config;
  config.width = 160;
  config.height = 120;
  config.fps = 12;
  VideoWriter video(file.string(), config);
  Scene s = known_scene();
  Image frame;
  for (int i = 0; i < 17; ++i) {
    s.robots[0].x = 0.5 + 0.1 * i;  // continuous motion: poses only
    renderer().render(s, 160, 120, frame);
    video.write(frame);
  }
  EXPECT_FALSE(fs::exists(file));  // appears on close
  video.close();
  EXPECT_EQ(probe(file), "h264,160,120,yuv420p,17");
}

TEST(Video, OddSizeAndMissingFfmpegAreClearErrors) {
  const testing::TestDir dir;
  VideoConfig odd;
  odd.width = 161;
  odd.height = 120;
  EXPECT_THROW(VideoWriter((dir / "a.mp4").string(), odd), RenderError);
  VideoConfig missing;
  missing.ffmpeg = "/nonexistent/ffmpeg";
  try {
    VideoWriter v((dir / "b.mp4").string(), missing);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
  }
  // ffmpeg that fails at once (`false`): the error names the file.
  VideoConfig failing;
  failing.ffmpeg = "false";
  failing.width = 64;
  failing.height = 64;
  try {
    VideoWriter v((dir / "c.mp4").string(), failing);
    Image frame = renderer().render(known_scene(), 64, 64);
    for (int i = 0; i < 200; ++i) v.write(frame);
    v.close();
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("c.mp4"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "c.mp4"));
}

}  // namespace
}  // namespace fieldcov::render
