// The rendering commands of the built `fieldcov` binary: `render`, `eval --video/--frames`, the
// figures `train` writes, and their one-line errors; plus the grid-world Scene adapter.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "app/grid_scene.h"
#include "env/grid_world.h"
#include "render/renderer.h"
#include "support/cli.h"
#include "support/ffprobe.h"
#include "support/paper_field.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;

using testing::expect_bad_input;
using testing::kPaper;
using testing::quote;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::TestDir;

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  bool ok() const { return !rgba.empty(); }
  const unsigned char* at(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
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

std::string probe(const fs::path& file) { return testing::ffprobe_summary(file); }

TEST(RenderCli, RenderDrawsTheScenarioAsLoaded) {
  const TestDir dir;
  const Result r = run(
      dir, "render " + quote(kPaper) + " --out " + quote(dir / "f/field.png") + " --size 600x640");
  ASSERT_EQ(r.status, 0) << r.err;
  const Png png = load_png(dir / "f/field.png");
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width, 600);
  EXPECT_EQ(png.height, 640);
  // The wall ring: the field's corner cells are dark.
  int dark = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) dark += png.at(x, y)[0] < 60;
  EXPECT_GT(dark, 600 * 640 / 10);
}

TEST(RenderCli, BadSizesAndPathsExitTwoWithOneLine) {
  const TestDir dir;
  expect_bad_input(
      run(dir, "render " + quote(kPaper) + " --out " + quote(dir / "a.png") + " --size 0x5"),
      {"--size"});
  expect_bad_input(
      run(dir, "render " + quote(kPaper) + " --out " + quote(dir / "a.png") + " --size 640"),
      {"--size"});
  expect_bad_input(run(dir, "render " + quote(kPaper) + " --out /proc/fieldcov/a.png"), {"--out"});
  expect_bad_input(run(dir, "render " + quote(kPaper) + " --out " + quote(dir.path())), {"--out"});
  expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy random --episodes 1 --video " +
                                quote(dir / "v.mp4") + " --size 161x120"),
                   {"even"});
  expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy random --episodes 1 --video " +
                                quote(dir / "v.mp4") + " --fps 0"),
                   {"--fps"});
  expect_bad_input(run(dir, "eval " + quote(kPaper) +
                                " --policy random --episodes 1 --video /proc/fieldcov/v.mp4"),
                   {"--video"});
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
}

TEST(RenderCli, EvalWritesVideoAndFramesOfTheFirstEpisode) {
  const TestDir dir;
  const Result r =
      run(dir, "eval " + quote(kPaper) +
                   " --policy random --episodes 2 --max-steps 20 --fps 8 --size 160x120 --video " +
                   quote(dir / "v.mp4") + " --frames " + quote(dir / "frames"));
  ASSERT_EQ(r.status, 0) << r.err;
  // The reset state and 20 joint steps: 21 frames.
  EXPECT_EQ(probe(dir / "v.mp4"), "h264,160,120,yuv420p,21");
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir / "frames"))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 21);
  const Png first = load_png(dir / "frames/frame_00000.png");
  EXPECT_EQ(first.width, 160);
  EXPECT_EQ(first.height, 120);
  EXPECT_NE(r.out.find("21 frames"), std::string::npos) << r.out;
}

TEST(RenderCli, RecordingDoesNotChangeTheEpisodes) {
  const TestDir dir;
  const std::string args =
      "eval " + quote(kPaper) + " --policy random --episodes 3 --max-steps 60 --seed 5 --out ";
  ASSERT_EQ(run(dir, args + quote(dir / "plain")).status, 0);
  ASSERT_EQ(
      run(dir, args + quote(dir / "rec") + " --size 64x64 --frames " + quote(dir / "f")).status, 0);
  EXPECT_EQ(slurp(dir / "plain/episodes.csv"), slurp(dir / "rec/episodes.csv"));
  // And the frames are those of the first of these episodes: its reset state and every joint step.
  const std::vector<std::string> rows = testing::lines(slurp(dir / "rec/episodes.csv"));
  ASSERT_EQ(rows.size(), 4u);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir / "f")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, std::stoi(testing::fields(rows[1])[1]) + 1);
}

TEST(RenderCli, TrainWritesFiguresAndSummary) {
  const TestDir dir;
  const Result r =
      run(dir, "train " + quote(kPaper) + " --episodes 40 --quiet --out " + quote(dir / "run"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Png curve = load_png(dir / "run/learning-curve.png");
  ASSERT_TRUE(curve.ok());
  int ink = 0, line = 0, bound = 0;
  for (int y = 0; y < curve.height; ++y)
    for (int x = 0; x < curve.width; ++x) {
      const unsigned char* p = curve.at(x, y);
      ink += p[0] < 60 && p[1] < 60 && p[2] < 60;
      line += p[0] == 16 && p[1] == 64 && p[2] == 140;  // moving average
      bound += p[0] > 180 && p[1] < 110 && p[2] < 110;  // parity bound (red, dashed)
    }
  EXPECT_GT(ink, 1000) << "axes, ticks and labels";
  EXPECT_GT(line, 200) << "curve";
  EXPECT_GT(bound, 100) << "parity bound";
  const std::string svg = slurp(dir / "run/learning-curve.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  const Png cov = load_png(dir / "run/coverage.png");
  EXPECT_TRUE(cov.ok());
  const std::string md = slurp(dir / "run/summary.md");
  EXPECT_NE(md.find("| this run | 3 | 2 | 40 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| paper (Table I) | 3 | 2 | 1000 | 1172 | 37 | 46.2 |"), std::string::npos)
      << md;
}

TEST(GridScene, CoverageByFirstRobotReachesThePixels) {
  const core::Scenario s = testing::map_scenario("######\n#1..2#\n#....#\n######\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  GridSceneOptions options;
  options.sensing = false;
  const render::Scene scene = grid_scene(world, state, s.field.cell_size, options);
  ASSERT_EQ(scene.robots.size(), 2u);
  EXPECT_EQ(scene.grid.first_robot[static_cast<std::size_t>(world.map().index({4, 1}))], 2);
  EXPECT_DOUBLE_EQ(scene.robots[1].x, 4.5);
  EXPECT_DOUBLE_EQ(scene.robots[1].y, 2.5);  // row 1 of 4, y up
  EXPECT_EQ(scene.obstacles.size(), 6u);     // one rectangle per horizontal run of wall cells
  // Move robot 2 down (action 3 = down) so its start cell shows its coverage colour.
  std::vector<env::Action> act = {env::Action::Left, env::Action::Down};
  std::vector<double> reward(2);
  world.step(state, act, reward);
  const render::Scene after = grid_scene(world, state, s.field.cell_size, options);
  render::Renderer renderer;
  const render::Image img = renderer.render(after, 300, 200);
  const render::Viewport v = render::layout_scene(after, 300, 200);
  auto pixel = [&](double x, double y) {
    const render::Px p = v.to_pixel(x, y);
    return img.at(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  EXPECT_EQ(pixel(4.5, 2.5), render::coverage_color(2));  // robot 2's start, now left behind
  // Robot 1 stayed (wall on its left); below its id label the disc shows its colour.
  EXPECT_EQ(pixel(1.5, 2.25), render::robot_color(1));
  EXPECT_EQ(pixel(0.5, 0.5), render::colors::kObstacle);
}

}  // namespace
}  // namespace fieldcov::app
