#include "physics/static_geometry.h"

#include <gtest/gtest.h>

#include "core/geometry.h"
#include "core/rng.h"
#include "physics/fields.h"
#include "support/paper_field.h"

namespace fieldcov::physics {
namespace {

// How many rectangles cover each cell (so 1 = covered once, 2 = overlap).
std::vector<int> coverage(const std::vector<CellRect>& rects, int cols, int rows) {
  std::vector<int> count(static_cast<std::size_t>(cols) * rows, 0);
  for (const CellRect& r : rects) {
    EXPECT_GT(r.cols, 0);
    EXPECT_GT(r.rows, 0);
    EXPECT_LE(r.col + r.cols, cols);
    EXPECT_LE(r.row + r.rows, rows);
    for (int y = r.row; y < r.row + r.rows; ++y) {
      for (int x = r.col; x < r.col + r.cols; ++x) ++count[static_cast<std::size_t>(y) * cols + x];
    }
  }
  return count;
}

TEST(MergeCells, PaperFieldFewRectanglesExactUnion) {
  const core::FieldSpec& field = testing::paper_scenario().field;
  std::vector<std::uint8_t> mask(field.cells.size());
  int blocked = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    mask[i] = field.cells[i] != core::MapCell::Free;
    blocked += mask[i];
  }
  const std::vector<CellRect> rects = merge_cells(mask, field.cols, field.rows);
  EXPECT_EQ(blocked, 59);
  EXPECT_LE(rects.size(), 24u) << "far fewer rectangles than the " << blocked << " cells";
  const std::vector<int> count = coverage(rects, field.cols, field.rows);
  for (std::size_t i = 0; i < mask.size(); ++i) EXPECT_EQ(count[i], mask[i]) << "cell " << i;

  // The top wall row is one rectangle across the whole width.
  EXPECT_EQ(rects.front(), (CellRect{0, 0, 12, 1}));
}

TEST(MergeCells, RandomMasksAreCoveredExactlyOnce) {
  core::Rng rng(5, "merge");
  for (int trial = 0; trial < 50; ++trial) {
    const int cols = 1 + static_cast<int>(rng.below(20));
    const int rows = 1 + static_cast<int>(rng.below(20));
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(cols) * rows);
    for (auto& m : mask) m = rng.below(3) != 0;
    const std::vector<int> count = coverage(merge_cells(mask, cols, rows), cols, rows);
    for (std::size_t i = 0; i < mask.size(); ++i) ASSERT_EQ(count[i], mask[i]);
  }
  // A full mask is one rectangle.
  EXPECT_EQ(merge_cells(std::vector<std::uint8_t>(12, 1), 4, 3).size(), 1u);
}

TEST(StaticGeometry, MapBoxesMatchCellsInMetres) {
  const core::Scenario s = testing::map_scenario(
      "#...\n"
      "##.@\n");
  const StaticGeometry g = build_static_geometry(s.field);
  // The run at (0, 0) is one cell wide and grows down over (0, 1); (1, 1) is left for its own.
  ASSERT_EQ(g.rects.size(), 3u);
  EXPECT_EQ(g.rects[0], (CellRect{0, 0, 1, 2}));
  EXPECT_EQ(g.rects[1], (CellRect{1, 1, 1, 1}));
  EXPECT_EQ(g.rects[2], (CellRect{3, 1, 1, 1}));
  ASSERT_EQ(g.boxes.size(), 3u + 4u);  // plus the frame around the array
  // Cell (1, 1) is the bottom row: x in [1, 2], y in [0, 1].
  EXPECT_EQ(g.boxes[1].lo, core::Point(1.0, 0.0));
  EXPECT_EQ(g.boxes[1].hi, core::Point(2.0, 1.0));
  EXPECT_EQ(g.boxes[0].lo, core::Point(0.0, 0.0));
  EXPECT_EQ(g.boxes[0].hi, core::Point(1.0, 2.0));
  EXPECT_TRUE(g.loops.empty());
}

TEST(StaticGeometry, MetricLoopsAreWoundForOneSidedChains) {
  const core::Scenario s =
      test::metric_scenario(std::string(test::kConcaveField) +
                            "\n"
                            "[[field.obstacle]]\npolygon = [[8,6],[7,6],[7.5,5.5]]");
  const StaticGeometry g = build_static_geometry(s.field);
  ASSERT_EQ(g.loops.size(), 3u);
  EXPECT_LT(core::signed_area(g.loops[0].vertices), 0.0);  // boundary clockwise
  EXPECT_GT(core::signed_area(g.loops[1].vertices), 0.0);  // obstacles counter-clockwise
  EXPECT_GT(core::signed_area(g.loops[2].vertices), 0.0);
  EXPECT_TRUE(g.boxes.empty());

  GeometryOptions wrong;
  wrong.counter_clockwise_boundary = true;
  EXPECT_GT(core::signed_area(build_static_geometry(s.field, wrong).loops[0].vertices), 0.0);
}

}  // namespace
}  // namespace fieldcov::physics
