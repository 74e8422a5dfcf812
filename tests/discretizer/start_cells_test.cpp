// discretizer::start_cells on map and metric fields: every placement form, both worlds' way.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/layout.h"
#include "discretizer/cspace.h"
#include "discretizer/grid_map.h"
#include "support/paper_field.h"

namespace fieldcov::discretizer {
namespace {

using ::testing::HasSubstr;

// A 10 x 6 m room with a 2 x 2 m box obstacle at (4..6, 2..4); robots of radius 0.3 in 1 m cells.
// Its frame starts at the boundary's lower-left corner, here (2, 1).
constexpr const char* kRoom = R"(name = "room"
[field]
cell_size = 1.0
boundary = [[2,1],[12,1],[12,7],[2,7]]
[[field.obstacle]]
polygon = [[6,3],[8,3],[8,5],[6,5]]
)";

std::string start_error(const core::Scenario& s, int count) {
  try {
    start_cells(s, count);
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(StartCells, PaperDigitsAreUnchanged) {
  const core::Scenario s = testing::paper_scenario();
  EXPECT_EQ(start_cells(s, 5), (std::vector<core::Cell>{{5, 6}, {8, 8}, {3, 5}, {9, 5}, {1, 2}}));
  EXPECT_EQ(start_cells(s, 2), (std::vector<core::Cell>{{5, 6}, {8, 8}}));
}

TEST(StartCells, MetricCellStarts) {
  const core::Scenario s = core::load_scenario_string(
      std::string(kRoom) + "[robots]\nstarts = [[0, 0], [9, 5]]\n", "room.toml");
  EXPECT_EQ(start_cells(s, 2), (std::vector<core::Cell>{{0, 0}, {9, 5}}));
  const GridMap map = rasterize(s);
  EXPECT_EQ(map.at(0, 0), CellClass::Free);
}

TEST(StartCells, MetricMetreStartsUseTheCspaceFrame) {
  // (2.5, 6.5) is the centre of the top-left cell [0, 0]; (11.9, 1.1) lies in [9, 5].
  const core::Scenario s = core::load_scenario_string(
      std::string(kRoom) +
          "[robots]\nstarts_unit = \"metre\"\nstarts = [[2.5, 6.5], [11.9, 1.1]]\n",
      "room.toml");
  const std::vector<core::Cell> cells = start_cells(s, 2);
  EXPECT_EQ(cells, (std::vector<core::Cell>{{0, 0}, {9, 5}}));
  const GridFrame frame = grid_frame(s.field);
  EXPECT_EQ(frame.cell_at({2.5, 6.5}), cells[0]);
  EXPECT_EQ(frame.cell_at({11.9, 1.1}), cells[1]);
}

TEST(StartCells, MetricStartErrorsNameTheEntryAndLine) {
  const std::string base = std::string(kRoom) + "[robots]\n";
  // Line 8: the starts. Cell [4, 3] has its centre (6.5, 3.5) inside the box.
  EXPECT_THAT(
      start_error(core::load_scenario_string(base + "starts = [[0, 0], [4, 3]]\n", "r.toml"), 2),
      HasSubstr("r.toml:8:19: robots.starts[1]: expected a free cell for robot 2, got cell "
                "[4, 3], blocked (an obstacle, or nearer than robots.radius to a wall)"));
  EXPECT_THAT(start_error(core::load_scenario_string(base + "starts = [[10, 0]]\n", "r.toml"), 1),
              HasSubstr("r.toml:8:11: robots.starts[0]: expected a cell [col, row] with col in "
                        "0..9 and row in 0..5, got cell [10, 0]"));
  EXPECT_THAT(start_error(core::load_scenario_string(
                              base + "starts_unit = \"metre\"\nstarts = [[1.0, 3.0]]\n", "r.toml"),
                          1),
              HasSubstr("r.toml:9:11: robots.starts[0]: expected a point inside the field's 10 x "
                        "6 cells, got (1, 3) m, outside the grid"));
  EXPECT_THAT(
      start_error(core::load_scenario_string(
                      base + "starts_unit = \"metre\"\nstarts = [[3, 3], [3.4, 3.9]]\n", "r.toml"),
                  2),
      HasSubstr("r.toml:9:19: robots.starts[1]: expected a cell no other robot starts on, "
                "got (3.4, 3.9) m in cell [1, 3], the start of robot 1"));
  EXPECT_THAT(start_error(core::load_scenario_string(base + "starts = [[0, 0]]\n", "r.toml"), 2),
              HasSubstr("robots.count: expected at most 1 (entries in robots.starts), got 2"));
}

TEST(StartCells, MetricOutsideTheBoundaryIsOutOfBounds) {
  // An L-shaped hall: the cell [5, 0] lies in the bounding box but outside the L.
  const core::Scenario s = core::load_scenario_string(
      "[field]\nboundary = [[0,0],[8,0],[8,3],[3,3],[3,6],[0,6]]\n[robots]\nstarts = [[5, 0]]\n",
      "l.toml");
  EXPECT_THAT(start_error(s, 1), HasSubstr("l.toml:4:11: robots.starts[0]: expected a free cell "
                                           "for robot 1, got cell [5, 0], outside the field"));
}

TEST(StartCells, MetricRandomPlacementOnTheRaster) {
  const core::Scenario s = core::load_scenario_string(
      std::string(kRoom) + "[robots]\ncount = 6\nmin_separation = 2\n", "room.toml");
  EXPECT_EQ(s.robots.placement, core::Placement::Random);
  const GridMap map = rasterize(s);
  const std::vector<core::Cell> cells = start_cells(s, 6);
  ASSERT_EQ(cells.size(), 6u);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(map.at(cells[i].col, cells[i].row), CellClass::Free);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(
          std::max(std::abs(cells[i].col - cells[j].col), std::abs(cells[i].row - cells[j].row)),
          2);
    }
  }
  EXPECT_EQ(start_cells(s, 6), cells);  // deterministic
  EXPECT_NE(start_cells(core::with_layout_seed(s, 2), 6), cells);
  EXPECT_THAT(start_error(s, 1000),
              HasSubstr("robots.count: expected at most " + std::to_string(map.free_count()) +
                        " (free cells in the field's raster), got 1000"));
}

TEST(StartCells, MapFieldsGiveTheSameCellsAsTheLoaderChecked) {
  const core::Scenario s = core::load_scenario_string(
      "[field]\nmap = \"\"\"\n#####\n#...#\n#...#\n#####\n\"\"\"\n[robots]\nstarts_unit = "
      "\"metre\"\nstarts = [[1.5, 2.5], [3.5, 1.5]]\n",
      "m.toml");
  EXPECT_EQ(start_cells(s, 2), (std::vector<core::Cell>{{1, 1}, {3, 2}}));
}

TEST(StartCells, RandomLayoutWithRandomStartsAvoidsObstacles) {
  const core::Scenario base = core::load_scenario_string(
      "[field.random]\ncols = 12\nrows = 12\nobstacles = 15\n[robots]\ncount = 5\n", "r.toml");
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const core::Scenario s = core::with_layout_seed(base, seed);
    const GridMap map = rasterize(s);
    EXPECT_EQ(map.free_count(), 85);
    std::set<std::pair<int, int>> distinct;
    for (const core::Cell& c : start_cells(s, 5)) {
      EXPECT_EQ(map.at(c.col, c.row), CellClass::Free);
      distinct.insert({c.col, c.row});
    }
    EXPECT_EQ(distinct.size(), 5u);
  }
}

TEST(StartCells, MetricFieldWithoutFreeCells) {
  // 0.4 m wide: no 0.3 m disc fits anywhere, so no robot can start.
  const core::Scenario s = core::load_scenario_string(
      "[field]\nboundary = [[0,0],[3,0],[3,0.4],[0,0.4]]\n", "thin.toml");
  EXPECT_EQ(rasterize(s).free_count(), 0);
  EXPECT_THAT(start_error(s, 1),
              HasSubstr("thin.toml:2:12: robots.count: expected at most 0 (free cells in the "
                        "field's raster), got 1"));
}

}  // namespace
}  // namespace fieldcov::discretizer
