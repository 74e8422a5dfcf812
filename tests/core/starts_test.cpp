// robots.starts, robots.placement and robots.min_separation on grid fields (core::resolve_starts
// through the loader); metric fields are tested with discretizer::start_cells.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/layout.h"
#include "core/scenario.h"
#include "support/paper_field.h"

namespace fieldcov::core {
namespace {

using ::testing::HasSubstr;

using testing::load_error;

std::vector<Cell> starts_of(const Scenario& s, int count) {
  return resolve_starts(s, count, map_grid(s.field));
}

// Lines 1-8: a 6 x 5 map (4 x 3 interior), start digits 1 and 2. Tests append from line 9.
constexpr const char* kRoom = R"([field]
map = """
######
#1...#
#.#..#
#...2#
######
"""
)";

// The same room without digits.
constexpr const char* kBare = R"([field]
map = """
######
#....#
#.#..#
#....#
######
"""
)";

TEST(Starts, DefaultPlacementFollowsWhatTheScenarioGives) {
  const Scenario digits = load_scenario_string(kRoom, "t.toml");
  EXPECT_EQ(digits.robots.placement, Placement::Map);
  EXPECT_EQ(digits.robots.count, 2);
  EXPECT_EQ(starts_of(digits, 2), (std::vector<Cell>{{1, 1}, {4, 3}}));

  const Scenario given = load_scenario_string(
      std::string(kRoom) + "[robots]\nstarts = [[3, 1], [1, 3], [4, 1]]\n", "t.toml");
  EXPECT_EQ(given.robots.placement, Placement::Given);  // robots.starts wins over digits
  EXPECT_EQ(given.robots.count, 3);                     // one robot per start by default
  EXPECT_EQ(starts_of(given, 3), (std::vector<Cell>{{3, 1}, {1, 3}, {4, 1}}));
  EXPECT_EQ(starts_of(given, 2), (std::vector<Cell>{{3, 1}, {1, 3}}));

  const Scenario random = load_scenario_string(kBare, "t.toml");
  EXPECT_EQ(random.robots.placement, Placement::Random);
  EXPECT_EQ(random.robots.count, 1);
}

TEST(Starts, ExplicitPlacement) {
  const Scenario r = load_scenario_string(
      std::string(kRoom) + "[robots]\nplacement = \"random\"\ncount = 4\n", "t.toml");
  EXPECT_EQ(r.robots.placement, Placement::Random);
  EXPECT_EQ(starts_of(r, 4).size(), 4u);
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nplacement = \"map\"\n"),
              HasSubstr("test.toml:10:13: robots.placement: expected start digits in field.map "
                        "for \"map\""));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nplacement = \"given\"\n"),
              HasSubstr("test.toml:10:13: robots.placement: expected robots.starts for "
                        "\"given\", got none"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nplacement = \"everywhere\"\n"),
              HasSubstr("test.toml:10:13: robots.placement: expected \"map\", \"given\" or "
                        "\"random\", got \"everywhere\""));
}

TEST(Starts, MetreStartsOnAMapTakeTheCellHoldingThePoint) {
  // The map's lower-left corner is (0, 0), y up: (1.5, 3.5) is column 1, row 5 - 1 - 3 = 1.
  const Scenario s = load_scenario_string(
      std::string(kBare) +
          "[robots]\nstarts_unit = \"metre\"\nstarts = [[1.5, 3.5], [4.99, 1.0], [3, 2]]\n",
      "t.toml");
  EXPECT_EQ(starts_of(s, 3), (std::vector<Cell>{{1, 1}, {4, 3}, {3, 2}}));
  EXPECT_THAT(load_error(std::string(kBare) +
                         "[robots]\nstarts_unit = \"metre\"\nstarts = [[1.5, 3.5], [2.5, 2.5]]\n"),
              HasSubstr("test.toml:11:23: robots.starts[1]: expected a free cell for robot 2, got "
                        "(2.5, 2.5) m in cell [2, 2], an obstacle"));
  EXPECT_THAT(load_error(std::string(kBare) +
                         "[robots]\nstarts_unit = \"metre\"\nstarts = [[-0.5, 3.5]]\n"),
              HasSubstr("test.toml:11:11: robots.starts[0]: expected a point inside the field's "
                        "6 x 5 cells, got (-0.5, 3.5) m, outside the grid"));
  EXPECT_THAT(load_error(std::string(kBare) +
                         "[robots]\nstarts_unit = \"metre\"\nstarts = [[1e300, 3.5]]\n"),
              HasSubstr("robots.starts[0]: expected a point inside the field's"));
  // Two points in one cell overlap.
  EXPECT_THAT(load_error(std::string(kBare) +
                         "[robots]\nstarts_unit = \"metre\"\nstarts = [[1.2, 3.5], [1.8, 3.9]]\n"),
              HasSubstr("test.toml:11:23: robots.starts[1]: expected a cell no other robot starts "
                        "on, got (1.8, 3.9) m in cell [1, 1], the start of robot 1"));
}

TEST(StartsError, OverlappingStarts) {
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[1, 1], [3, 1], [1, 1]]\n"),
              HasSubstr("test.toml:10:27: robots.starts[2]: expected a cell no other robot starts "
                        "on, got cell [1, 1], the start of robot 1 (robots.starts[0])"));
}

TEST(StartsError, StartInAnObstacleOrOutsideTheField) {
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[1, 1], [2, 2]]\n"),
              HasSubstr("test.toml:10:19: robots.starts[1]: expected a free cell for robot 2, got "
                        "cell [2, 2], an obstacle"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[0, 0]]\n"),
              HasSubstr("test.toml:10:11: robots.starts[0]: expected a free cell for robot 1, got "
                        "cell [0, 0], an obstacle"));
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"\n@..\n\"\"\"\n[robots]\nstarts = [[0, 0]]\n"),
              HasSubstr("test.toml:6:11: robots.starts[0]: expected a free cell for robot 1, got "
                        "cell [0, 0], outside the field"));
}

TEST(StartsError, StartCellOutOfRange) {
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[6, 1]]\n"),
              HasSubstr("test.toml:10:11: robots.starts[0]: expected a cell [col, row] with col in "
                        "0..5 and row in 0..4, got cell [6, 1]"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[1, -1]]\n"),
              HasSubstr("test.toml:10:15: robots.starts[0]: expected a row in 0..4095, got -1"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[99999999999, 1]]\n"),
              HasSubstr("robots.starts[0]: expected a column in 0..4095, got 99999999999"));
}

TEST(StartsError, WrongTypes) {
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[1.5, 1]]\n"),
              HasSubstr("test.toml:10:12: robots.starts[0]: expected an integer cell column (for "
                        "metres set robots.starts_unit = \"metre\"), got float 1.5"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [1, 1]\n"),
              HasSubstr("test.toml:10:11: robots.starts[0]: expected a cell [col, row], got "
                        "integer 1"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = \"1,1\"\n"),
              HasSubstr("test.toml:10:10: robots.starts: expected an array of [col, row] cells, "
                        "got string"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = []\n"),
              HasSubstr("test.toml:10:10: robots.starts: expected at least one start"));
  EXPECT_THAT(
      load_error(std::string(kBare) + "[robots]\nstarts_unit = \"inch\"\nstarts = [[1, 1]]\n"),
      HasSubstr("test.toml:10:15: robots.starts_unit: expected \"cell\", \"metre\" or "
                "\"meter\", got \"inch\""));
  EXPECT_THAT(
      load_error(std::string(kBare) + "[robots]\nstarts_unit = \"metre\"\nstarts = [[1, \"a\"]]\n"),
      HasSubstr("test.toml:11:15: robots.starts[0]: expected a number, got string \"a\""));
  EXPECT_THAT(
      load_error(std::string(kBare) + "[robots]\nstarts_unit = \"metre\"\nstarts = [[1, nan]]\n"),
      HasSubstr("robots.starts[0]: expected a finite number, got nan"));
}

TEST(StartsError, MoreRobotsThanStartsOrFreeCells) {
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nstarts = [[1, 1]]\ncount = 2\n"),
              HasSubstr("test.toml:11:9: robots.count: expected at most 1 (entries in "
                        "robots.starts), got 2"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\ncount = 12\n"),
              HasSubstr("test.toml:10:9: robots.count: expected at most 11 (free cells in "
                        "field.map), got 12"));
  // Zero free cells.
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"\n###\n#@#\n\"\"\"\n"),
              HasSubstr("test.toml:2:7: robots.count: expected at most 0 (free cells in "
                        "field.map), got 1"));
}

TEST(RandomPlacement, DeterministicDistinctFreeAndSeeded) {
  const std::string text = std::string(kBare) + "[robots]\ncount = 5\n";
  const Scenario a = load_scenario_string(text, "t.toml");
  const Scenario b = load_scenario_string(text, "t.toml");
  const std::vector<Cell> sa = starts_of(a, 5);
  EXPECT_EQ(sa, starts_of(b, 5));
  std::set<std::pair<int, int>> distinct;
  for (const Cell& c : sa) {
    EXPECT_EQ(a.field.at(c.col, c.row), MapCell::Free);
    distinct.insert({c.col, c.row});
  }
  EXPECT_EQ(distinct.size(), 5u);
  // Robot k's start does not depend on how many robots are asked for.
  const std::vector<Cell> three = starts_of(a, 3);
  EXPECT_EQ(three, std::vector<Cell>(sa.begin(), sa.begin() + 3));
  // Another seed, another placement (for at least one of a few seeds).
  bool differs = false;
  for (int seed = 1; seed <= 5 && !differs; ++seed) {
    const Scenario c = load_scenario_string("seed = " + std::to_string(seed) + "\n" + text, "t");
    differs = starts_of(c, 5) != sa;
  }
  EXPECT_TRUE(differs);
  // with_layout_seed moves random starts too.
  bool moved = false;
  for (std::uint64_t seed = 1; seed <= 5 && !moved; ++seed) {
    moved = starts_of(with_layout_seed(a, seed), 5) != sa;
  }
  EXPECT_TRUE(moved);
}

TEST(RandomPlacement, MinimumSeparationIsChebyshev) {
  // A 9 x 9 open interior: robots 3 cells apart fit 9 at most (a 3 x 3 lattice).
  const std::string open = "[field.random]\ncols = 11\nrows = 11\n[robots]\nmin_separation = 3\n";
  for (int seed = 0; seed < 20; ++seed) {
    const Scenario s = load_scenario_string(
        "seed = " + std::to_string(seed) + "\n" + open + "count = 3\n", "t.toml");
    const std::vector<Cell> starts = starts_of(s, 3);
    for (std::size_t i = 0; i < starts.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const int d = std::max(std::abs(starts[i].col - starts[j].col),
                               std::abs(starts[i].row - starts[j].row));
        EXPECT_GE(d, 3) << "seed " << seed;
      }
    }
  }
}

TEST(RandomPlacement, ImpossibleSeparationIsAnErrorNotAHang) {
  // Ten robots 3 apart do not fit in 9 x 9; the search gives up after a bounded number of tries.
  const std::string msg = load_error(
      "[field.random]\ncols = 11\nrows = 11\n[robots]\nmin_separation = 3\ncount = 10\n");
  EXPECT_THAT(msg, HasSubstr("test.toml:5:18: robots.min_separation: expected a separation 10 "
                             "robots can keep on 81 free cells, got 3 (no placement found in 16 "
                             "random tries)"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nmin_separation = 0\n"),
              HasSubstr("test.toml:10:18: robots.min_separation: expected an integer in [1, 64], "
                        "got 0"));
  EXPECT_THAT(load_error(std::string(kBare) + "[robots]\nmin_separation = 1000\n"),
              HasSubstr("robots.min_separation: expected an integer in [1, 64], got 1000"));
}

TEST(Starts, PaperDigitsUnchanged) {
  // Existing map scenarios keep their digits and their count rule.
  const Scenario s = load_scenario_string(std::string(kRoom) + "[robots]\ncount = 1\n", "t.toml");
  EXPECT_EQ(s.robots.placement, Placement::Map);
  EXPECT_EQ(starts_of(s, 1), (std::vector<Cell>{{1, 1}}));
  EXPECT_THAT(load_error(std::string(kRoom) + "[robots]\ncount = 3\n"),
              HasSubstr("test.toml:10:9: robots.count: expected at most 2 (start digits in "
                        "field.map), got 3"));
}

}  // namespace
}  // namespace fieldcov::core
