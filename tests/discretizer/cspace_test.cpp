#include "discretizer/cspace.h"

#include <gtest/gtest.h>

#include <string>

#include "core/scenario.h"
#include "support/paper_field.h"

namespace fieldcov::discretizer {
namespace {

core::Scenario metric(const std::string& field, double radius) {
  const std::string text = "name = \"cspace\"\n[field]\ncell_size = 1.0\n" + field +
                           "\n[robots]\nradius = " + std::to_string(radius) + "\n";
  return core::load_scenario_string(text, "cspace.toml");
}

// The raster as a picture: '.' Free, '#' Obstacle, '@' OutOfBounds, one string per row.
std::string picture(const GridMap& map) {
  std::string s;
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      const CellClass k = map.at(c, r);
      s += k == CellClass::Free ? '.' : k == CellClass::Obstacle ? '#' : '@';
    }
    s += '\n';
  }
  return s;
}

TEST(CSpace, FrameOfMapAndMetricFields) {
  const GridFrame map = grid_frame(testing::paper_scenario().field);
  EXPECT_EQ(map.cols, 12);
  EXPECT_EQ(map.rows, 12);
  // Row 0 is the top: cell (0, 0) spans y in [11, 12].
  EXPECT_EQ(map.centre({0, 0}), core::Point(0.5, 11.5));
  EXPECT_EQ(map.centre({3, 11}), core::Point(3.5, 0.5));
  EXPECT_EQ(map.cell_at({3.2, 0.9}), (core::Cell{3, 11}));
  EXPECT_EQ(map.cell_at({-0.1, 12.1}), (core::Cell{-1, -1}));

  const core::Scenario s = metric("boundary = [[1,2],[4.5,2],[4.5,5],[1,5]]", 0.3);
  const GridFrame f = grid_frame(s.field);
  EXPECT_EQ(f.origin, core::Point(1.0, 2.0));
  EXPECT_EQ(f.cols, 4);  // 3.5 m wide: the last column overhangs
  EXPECT_EQ(f.rows, 3);
  EXPECT_EQ(f.centre({0, 2}), core::Point(1.5, 2.5));
  EXPECT_EQ(f.cell_at(f.centre({2, 1})), (core::Cell{2, 1}));
}

TEST(CSpace, TriangleObstacle) {
  // Triangle (2,2) (4,2) (3,4) in a 6 x 6 square. Centres (2.5,3.5) and (3.5,3.5) lie outside the
  // triangle but 0.224 m from its slanted edges (< 0.3); (2.5,2.5) and (3.5,2.5) lie inside.
  // (1.5,2.5) is 0.671 m from the left edge, (2.5,1.5) 0.5 m from the base: Free.
  const core::Scenario s = metric(
      "boundary = [[0,0],[6,0],[6,6],[0,6]]\n[[field.obstacle]]\npolygon = [[2,2],[4,2],[3,4]]",
      0.3);
  EXPECT_EQ(picture(rasterize(s)),
            "......\n"
            "......\n"
            "..##..\n"
            "..##..\n"
            "......\n"
            "......\n");
  // A larger disc (0.75 m) no longer fits 0.5 m from the walls, 0.707 m from a vertex or 0.671 m
  // from the left edge; (1.5, 3.5) is 1.118 m from it and 1.5 m from the walls. (A scenario may
  // not ask for a robot larger than a cell, so the raster is asked directly.)
  EXPECT_EQ(picture(rasterize_metric(s.field, 0.75)),
            "######\n"
            "#.##.#\n"
            "#.##.#\n"
            "######\n"
            "######\n"
            "######\n");
}

TEST(CSpace, NarrowGapIsClosed) {
  // A wall at x in [2, 3] with a gap y in [1.25, 1.75]: 0.5 m wide, narrower than a 0.6 m disc.
  const std::string field =
      "boundary = [[0,0],[6,0],[6,3],[0,3]]\n"
      "[[field.obstacle]]\npolygon = [[2,0],[3,0],[3,1.25],[2,1.25]]\n"
      "[[field.obstacle]]\npolygon = [[2,1.75],[3,1.75],[3,3],[2,3]]";
  const GridMap narrow = rasterize(metric(field, 0.3));
  EXPECT_EQ(picture(narrow),
            "..#...\n"
            "..#...\n"
            "..#...\n");
  // The gap cell's centre (2.5, 1.5) is 0.25 m from both walls: a 0.2 m disc passes.
  const GridMap thin = rasterize(metric(field, 0.2));
  EXPECT_EQ(thin.at(2, 1), CellClass::Free);
  EXPECT_EQ(thin.at(2, 0), CellClass::Obstacle);
  EXPECT_EQ(thin.at(2, 2), CellClass::Obstacle);
}

TEST(CSpace, SlantedBoundary) {
  // Right triangle x + y <= 4. Centres with x + y = 3 are 0.707 m from the slant and 0.5 m from the
  // legs (Free); x + y = 4 lies on the slant: the cell is half outside, the centre still in the
  // field, so Obstacle; x + y = 5 and beyond are outside (OutOfBounds).
  const GridMap map = rasterize(metric("boundary = [[0,0],[4,0],[0,4]]", 0.3));
  EXPECT_EQ(picture(map),
            "#@@@\n"
            ".#@@\n"
            "..#@\n"
            "...#\n");
}

TEST(CSpace, HoleIsOutOfBoundsAndItsRimBlocked) {
  const GridMap map = rasterize(
      metric("boundary = [[0,0],[5,0],[5,5],[0,5]]\nholes = [[[1.5,1.5],[3.5,1.5],[3.5,3.5],"
             "[1.5,3.5]]]",
             0.3));
  // Centres (2.5, 2.5) inside the hole; (1.5, y) and (3.5, y) on its outline; 0.5 m away: Free.
  EXPECT_EQ(picture(map),
            ".....\n"
            ".###.\n"
            ".#@#.\n"
            ".###.\n"
            ".....\n");
}

TEST(CSpace, RasterizeUsesTheMetricRaster) {
  const core::Scenario s = metric("boundary = [[0,0],[3,0],[3,2],[0,2]]", 0.3);
  const GridMap map = rasterize(s);
  EXPECT_EQ(map.cols, 3);
  EXPECT_EQ(map.rows, 2);
  EXPECT_EQ(map.free_count(), 6);
}

}  // namespace
}  // namespace fieldcov::discretizer
