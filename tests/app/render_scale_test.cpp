// Pictures of large fields through the app: `fieldcov render` of a 256 x 256 field with 64 robots
// at its default size (1080 high, the field's aspect), every robot visible; train's coverage.png
// of a large team with the compact legend; the default frame size of recordings.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "app/grid_scene.h"
#include "app/recording.h"
#include "env/grid_world.h"
#include "render/renderer.h"
#include "support/cli.h"
#include "support/paper_field.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;

using testing::quote;
using testing::Result;
using testing::run;
using testing::TestDir;

// A walled open field of `cols` x `rows` cells with scattered obstacles and `robots` robots at
// random starts.
std::string open_field(int cols, int rows, int robots) {
  return "name = \"open\"\nseed = 1111\n[field.random]\ncols = " + std::to_string(cols) +
         "\nrows = " + std::to_string(rows) +
         "\nblobs = 40\nblob_size = 12\nobstacles = 200\n[robots]\ncount = " +
         std::to_string(robots) + "\nplacement = \"random\"\n[sensing]\nradius = 2\n";
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  render::Rgba at(int x, int y) const {
    const unsigned char* p = rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    return {p[0], p[1], p[2], p[3]};
  }
};

Png load_png(const fs::path& p) {
  Png png;
  int n = 0;
  unsigned char* data = stbi_load(p.c_str(), &png.width, &png.height, &n, 4);
  if (data) {
    png.rgba.assign(data, data + static_cast<std::size_t>(png.width) * png.height * 4);
    stbi_image_free(data);
  }
  return png;
}

bool near(render::Rgba a, render::Rgba b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

TEST(RenderScale, DefaultFrameSizeIsSmallForSmallFieldsAnd1080pForLargeOnes) {
  const core::Scenario paper = testing::paper_scenario();
  const env::GridWorld small(paper);
  EXPECT_EQ(default_frame_size(small.map()).width, 640);
  EXPECT_EQ(default_frame_size(small.map()).height, 640);
  EXPECT_FALSE(large_field(small.map()));
  const core::Scenario big = core::load_scenario_string(open_field(256, 256, 64), "big.toml");
  const env::GridWorld large(big);
  EXPECT_TRUE(large_field(large.map()));
  const PixelSize frame = default_frame_size(large.map());
  EXPECT_EQ(frame.height, 1080);
  EXPECT_LE(frame.width, 1920);
  EXPECT_GE(frame.width, 900);
  EXPECT_EQ(frame.width % 2, 0);  // H.264
  RecordOptions r;
  EXPECT_EQ(check_record_options(r).width, 640);  // without a field: the small default
  EXPECT_EQ(check_record_options(r, &large.map()).height, 1080);
  r.size = "320x240";
  EXPECT_EQ(check_record_options(r, &large.map()).height, 240);  // --size wins
}

TEST(RenderScale, RenderOfA256FieldWith64RobotsIs1080pWithEveryRobotVisible) {
  const TestDir dir;
  const fs::path scenario = write(dir / "big.toml", open_field(256, 256, 64));
  const Result r = run(dir, "render " + quote(scenario) + " --out " + quote(dir / "big.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Png png = load_png(dir / "big.png");
  ASSERT_FALSE(png.rgba.empty());
  EXPECT_EQ(png.height, 1080);
  EXPECT_LE(png.width, 1920);
  EXPECT_GE(png.width, 900);
  // Where the robots are: the same scene laid out at the image's size.
  const core::Scenario s = core::load_scenario(scenario.string());
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  GridSceneOptions so;
  so.overlay = {"line 1", "line 2"};
  const render::Scene scene = grid_scene(world, state, s.field.cell_size, so);
  const render::Viewport v = render::layout_scene(scene, png.width, png.height);
  ASSERT_LT(scene.robots[0].radius * v.scale, 2.0);  // drawn to scale, a disc would vanish
  ASSERT_EQ(scene.robots.size(), 64u);
  for (const render::SceneRobot& robot : scene.robots) {
    const render::Px p = v.to_pixel(robot.x, robot.y);
    int colour = 0;
    for (int y = static_cast<int>(p.y) - 4; y <= static_cast<int>(p.y) + 4; ++y)
      for (int x = static_cast<int>(p.x) - 4; x <= static_cast<int>(p.x) + 4; ++x)
        colour += near(png.at(x, y), render::robot_color(robot.id), 16);
    EXPECT_GE(colour, 9) << "robot " << robot.id;
  }
}

TEST(RenderScale, SmallFieldsKeepTheirDefaultSize) {
  const TestDir dir;
  const Result r = run(dir, "render " + quote(testing::kPaper) + " --out " + quote(dir / "p.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Png png = load_png(dir / "p.png");
  EXPECT_EQ(png.width, 800);
  EXPECT_EQ(png.height, 900);
}

TEST(RenderScale, CoverageMapOfALargeTeamHasTheCompactLegend) {
  const TestDir dir;
  const fs::path scenario = write(dir / "team.toml", open_field(96, 96, 24));
  const Result r =
      run(dir, "train " + quote(scenario) +
                   " --episodes 2 --set learner.max_steps=60 --quiet --out " + quote(dir / "run"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Png png = load_png(dir / "run/coverage.png");
  ASSERT_FALSE(png.rgba.empty());
  EXPECT_EQ(png.height, 1080);
  // The strip of all 24 robots' colours, in index order, in the bottom eighth of the image.
  int last_x = -1;
  for (int id = 1; id <= 24; ++id) {
    int first_x = -1;
    for (int y = png.height * 7 / 8; y < png.height && first_x < 0; ++y)
      for (int x = 0; x < png.width; ++x)
        if (png.at(x, y) == render::robot_color(id)) {
          first_x = x;
          break;
        }
    ASSERT_GE(first_x, 0) << "robot " << id;
    EXPECT_GT(first_x, last_x) << "robot " << id;
    last_x = first_x;
  }
}

}  // namespace
}  // namespace fieldcov::app
