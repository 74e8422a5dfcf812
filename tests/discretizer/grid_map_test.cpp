#include "discretizer/grid_map.h"

#include <gtest/gtest.h>

#include "support/paper_field.h"

namespace fieldcov::discretizer {
namespace {

TEST(GridMap, PaperFieldIsTheAuthorsLayout) {
  const core::Scenario s = testing::paper_scenario();
  const GridMap map = rasterize(s);
  ASSERT_EQ(map.cols, 12);
  ASSERT_EQ(map.rows, 12);
  // The paper field's 15 obstacle cells (docs/rules.md), (x right, y down), plus the wall ring.
  const int obstacles[15][2] = {{1, 1}, {1, 10}, {2, 1}, {2, 3}, {2, 7}, {3, 7}, {5, 4}, {6, 1},
                                {6, 7}, {6, 10}, {7, 1}, {7, 4}, {8, 4}, {8, 9}, {10, 1}};
  int interior_obstacles = 0;
  for (int r = 1; r < 11; ++r) {
    for (int c = 1; c < 11; ++c) interior_obstacles += map.at(c, r) == CellClass::Obstacle;
  }
  EXPECT_EQ(interior_obstacles, 15);
  for (const auto& o : obstacles)
    EXPECT_EQ(map.at(o[0], o[1]), CellClass::Obstacle) << o[0] << "," << o[1];
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(map.at(i, 0), CellClass::Obstacle);
    EXPECT_EQ(map.at(i, 11), CellClass::Obstacle);
    EXPECT_EQ(map.at(0, i), CellClass::Obstacle);
    EXPECT_EQ(map.at(11, i), CellClass::Obstacle);
  }
  EXPECT_EQ(map.free_count(), 85);
  EXPECT_EQ(map.at(-1, 3), CellClass::OutOfBounds);
  EXPECT_EQ(map.at(12, 3), CellClass::OutOfBounds);
}

TEST(GridMap, PaperStartsAndConnectivity) {
  const core::Scenario s = testing::paper_scenario();
  const GridMap map = rasterize(s);
  const auto starts = start_cells(s, 5);
  const core::Cell expect[5] = {{5, 6}, {8, 8}, {3, 5}, {9, 5}, {1, 2}};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(starts[i], expect[i]) << "robot " << i + 1;
  const auto mask = reachable_mask(map, starts);
  int reachable = 0;
  for (auto m : mask) reachable += m;
  EXPECT_EQ(reachable, 85);  // all free cells connected
}

TEST(GridMap, PaperCheckerboardColours) {
  const GridMap map = rasterize(testing::paper_scenario());
  int colour[2] = {0, 0};
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.cols; ++c) colour[(c + r) & 1] += map.at(c, r) == CellClass::Free;
  EXPECT_EQ(std::max(colour[0], colour[1]), 45);
  EXPECT_EQ(std::min(colour[0], colour[1]), 40);
}

TEST(LowerBounds, PaperFieldCountingAndParity) {
  const core::Scenario s = testing::paper_scenario();
  const GridMap map = rasterize(s);
  const std::int64_t counting[5] = {84, 42, 28, 21, 16};
  const std::int64_t parity[5] = {89, 44, 29, 22, 17};
  for (int n = 1; n <= 5; ++n) {
    const auto starts = start_cells(s, n);
    const LowerBounds b = lower_bounds(map, reachable_mask(map, starts), starts, 4);
    EXPECT_EQ(b.counting, counting[n - 1]) << "N=" << n;
    EXPECT_EQ(b.parity, parity[n - 1]) << "N=" << n;
  }
}

TEST(LowerBounds, DiagonalsFallBackToCounting) {
  const core::Scenario s = testing::paper_scenario();
  const GridMap map = rasterize(s);
  const auto starts = start_cells(s, 1);
  const LowerBounds b = lower_bounds(map, reachable_mask(map, starts), starts, 8);
  EXPECT_EQ(b.parity, b.counting);
  EXPECT_EQ(b.counting, 84);
}

TEST(LowerBounds, CorridorByHand) {
  // A 1 x 5 corridor, robot at one end: 4 steps, both bounds exact.
  const core::Scenario s = testing::map_scenario("#######\n#1....#\n#######\n");
  const GridMap map = rasterize(s);
  const auto starts = start_cells(s, 1);
  const LowerBounds b = lower_bounds(map, reachable_mask(map, starts), starts, 4);
  EXPECT_EQ(b.counting, 4);
  EXPECT_EQ(b.parity, 4);
  // A 2 x 2 block with one robot on a corner: 3 free cells to go, counting 3, parity 3.
  const core::Scenario q = testing::map_scenario("####\n#1.#\n#..#\n####\n");
  const auto qs = start_cells(q, 1);
  const GridMap qm = rasterize(q);
  EXPECT_EQ(lower_bounds(qm, reachable_mask(qm, qs), qs, 4).parity, 3);
}

TEST(LowerBounds, ParityBindsWhenOneColourDominates) {
  // Plus shape, robot on the centre: the four arms are all of the other colour, so every arm
  // costs a return trip (out, back, out, back, out, back, out = 7 steps); counting says 4.
  const core::Scenario s = testing::map_scenario("#####\n##.##\n#.1.#\n##.##\n#####\n");
  const GridMap map = rasterize(s);
  const auto starts = start_cells(s, 1);
  const LowerBounds b = lower_bounds(map, reachable_mask(map, starts), starts, 4);
  EXPECT_EQ(b.counting, 4);
  // 4 cells of the other colour need ceil(T/2) >= 4, so T >= 7.
  EXPECT_EQ(b.parity, 7);
}

TEST(Reachability, SplitFieldCountsOnlyTheStartsPart) {
  const core::Scenario s = testing::map_scenario("#######\n#1.#..#\n#######\n");
  const GridMap map = rasterize(s);
  const auto mask = reachable_mask(map, start_cells(s, 1));
  int reachable = 0;
  for (auto m : mask) reachable += m;
  EXPECT_EQ(map.free_count(), 4);
  EXPECT_EQ(reachable, 2);
}

TEST(StartCells, MoreRobotsThanDigitsIsAnInputError) {
  const core::Scenario s = testing::paper_scenario();
  EXPECT_THROW(start_cells(s, 6), core::InputError);
}

}  // namespace
}  // namespace fieldcov::discretizer
