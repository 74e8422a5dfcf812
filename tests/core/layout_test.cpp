// [field.random]: generated obstacle layouts and core::with_layout_seed.
#include "core/layout.h"

#include <algorithm>
#include <deque>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/scenario.h"
#include "support/paper_field.h"

namespace fieldcov::core {
namespace {

using ::testing::HasSubstr;

using testing::load_error;

int count(const FieldSpec& f, MapCell what) {
  return static_cast<int>(std::count(f.cells.begin(), f.cells.end(), what));
}

// Free cells 4-connected to the first free cell.
int connected_free(const FieldSpec& f) {
  std::vector<std::uint8_t> seen(f.cells.size(), 0);
  std::deque<int> queue;
  for (std::size_t i = 0; i < f.cells.size(); ++i) {
    if (f.cells[i] == MapCell::Free) {
      queue.push_back(static_cast<int>(i));
      seen[i] = 1;
      break;
    }
  }
  int n = 0;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    ++n;
    const int c = i % f.cols;
    const int r = i / f.cols;
    const int dc[4] = {-1, 0, 1, 0};
    const int dr[4] = {0, -1, 0, 1};
    for (int k = 0; k < 4; ++k) {
      const int nc = c + dc[k];
      const int nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= f.cols || nr >= f.rows) continue;
      const int j = nr * f.cols + nc;
      if (f.cells[j] != MapCell::Free || seen[j]) continue;
      seen[j] = 1;
      queue.push_back(j);
    }
  }
  return n;
}

// The paper's generator: a 12 x 12 field with its wall ring and 15 single-cell obstacles.
constexpr const char* kPaperLike = R"(seed = 1111
[field.random]
cols = 12
rows = 12
obstacles = 15
)";

TEST(RandomLayout, PaperGeneratorOnAWalledField) {
  const Scenario s = load_scenario_string(kPaperLike, "t.toml");
  const FieldSpec& f = s.field;
  EXPECT_TRUE(f.has_map());
  EXPECT_TRUE(f.has_random_layout());
  EXPECT_EQ(f.cols, 12);
  EXPECT_EQ(f.rows, 12);
  EXPECT_EQ(count(f, MapCell::Free), 85);  // 100 interior cells, 15 obstacles
  EXPECT_EQ(count(f, MapCell::Blocked), 44 + 15);
  for (int i = 0; i < 12; ++i) {  // the wall ring stays a wall; no obstacle on it is extra
    EXPECT_EQ(f.at(i, 0), MapCell::Blocked);
    EXPECT_EQ(f.at(0, i), MapCell::Blocked);
    EXPECT_EQ(f.at(i, 11), MapCell::Blocked);
    EXPECT_EQ(f.at(11, i), MapCell::Blocked);
  }
  EXPECT_EQ(connected_free(f), 85);  // connected by default
  EXPECT_EQ(s.robots.placement, Placement::Random);
  // The base is the empty walled field.
  EXPECT_EQ(std::count(f.random->base.begin(), f.random->base.end(), MapCell::Free), 100);
}

TEST(RandomLayout, SameSeedSameLayoutOtherSeedOtherLayout) {
  const Scenario a = load_scenario_string(kPaperLike, "t.toml");
  const Scenario b = load_scenario_string(kPaperLike, "t.toml");
  EXPECT_EQ(a.field.cells, b.field.cells);
  const Scenario c = with_layout_seed(a, 7);
  EXPECT_NE(c.field.cells, a.field.cells);
  EXPECT_EQ(c.layout_seed, 7u);
  EXPECT_EQ(c.seed, a.seed);  // the run's seed is unchanged
  EXPECT_EQ(count(c.field, MapCell::Free), 85);
  EXPECT_EQ(connected_free(c.field), 85);
  // Regenerating is a function of the seed alone: back to the scenario seed gives the original.
  EXPECT_EQ(with_layout_seed(c, a.seed).field.cells, a.field.cells);
  EXPECT_EQ(with_layout_seed(a, 7).field.cells, c.field.cells);
  // Loading with seed 7 is the same layout as regenerating with 7.
  std::string seven = kPaperLike;
  seven.replace(0, std::string("seed = 1111").size(), "seed = 7");
  EXPECT_EQ(load_scenario_string(seven, "t.toml").field.cells, c.field.cells);
  // 50 seeds give 50 different layouts.
  std::vector<std::vector<MapCell>> layouts;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    layouts.push_back(with_layout_seed(a, seed).field.cells);
  }
  std::sort(layouts.begin(), layouts.end());
  EXPECT_EQ(std::unique(layouts.begin(), layouts.end()), layouts.end());
}

TEST(RandomLayout, OnTopOfAMapKeepsStartsAndDrawnCells) {
  const std::string text = R"([field]
map = """
########
#1.....#
#......#
#..##..#
#......#
#.....2#
########
"""
[field.random]
obstacles = 10
[robots]
starts = [[3, 1], [6, 5]]
)";
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Scenario s = with_layout_seed(load_scenario_string(text, "t.toml"), seed);
    const FieldSpec& f = s.field;
    EXPECT_EQ(count(f, MapCell::Free), 28 - 10);
    EXPECT_EQ(f.at(1, 1), MapCell::Free);  // digits
    EXPECT_EQ(f.at(6, 5), MapCell::Free);
    EXPECT_EQ(f.at(3, 1), MapCell::Free);     // given starts
    EXPECT_EQ(f.at(3, 3), MapCell::Blocked);  // drawn obstacles stay
    EXPECT_EQ(f.at(4, 3), MapCell::Blocked);
    EXPECT_EQ(connected_free(f), 18);
    for (std::size_t i = 0; i < f.cells.size(); ++i) {
      if (f.random->base[i] != MapCell::Free) {
        EXPECT_EQ(f.cells[i], f.random->base[i]);
      }
    }
  }
}

TEST(RandomLayout, MarginKeepsTheEdgeClear) {
  const Scenario s = load_scenario_string(
      "[field]\nmap = \"\"\"\n........\n........\n........\n........\n........\n........\n"
      "\"\"\"\n[field.random]\nobstacles = 4\nmargin = 2\n",
      "t.toml");
  const FieldSpec& f = s.field;
  for (int r = 0; r < f.rows; ++r) {
    for (int c = 0; c < f.cols; ++c) {
      const bool inner = c >= 2 && r >= 2 && c < f.cols - 2 && r < f.rows - 2;
      if (!inner) {
        EXPECT_EQ(f.at(c, r), MapCell::Free) << c << "," << r;
      }
    }
  }
  EXPECT_EQ(count(f, MapCell::Blocked), 4);  // in the 4 x 2 inner block
}

TEST(RandomLayout, BlobsAreClustered) {
  const Scenario s = load_scenario_string(
      "seed = 3\n[field.random]\ncols = 20\nrows = 20\nblobs = 3\nblob_size = 6\n", "t.toml");
  const FieldSpec& f = s.field;
  EXPECT_EQ(count(f, MapCell::Free), 18 * 18 - 18);
  // Every blob cell touches another blob cell (blobs are 4-connected clusters of 6).
  for (int r = 1; r < f.rows - 1; ++r) {
    for (int c = 1; c < f.cols - 1; ++c) {
      if (f.at(c, r) != MapCell::Blocked) continue;
      const bool touches = (c > 1 && f.at(c - 1, r) == MapCell::Blocked) ||
                           (c < f.cols - 2 && f.at(c + 1, r) == MapCell::Blocked) ||
                           (r > 1 && f.at(c, r - 1) == MapCell::Blocked) ||
                           (r < f.rows - 2 && f.at(c, r + 1) == MapCell::Blocked);
      EXPECT_TRUE(touches) << c << "," << r;
    }
  }
  EXPECT_EQ(connected_free(f), 18 * 18 - 18);
}

TEST(RandomLayout, ConnectivityIsKeptInACorridor) {
  // A 1-cell corridor: with connectivity only an end can be taken (each cell is tried once, in
  // random order, so a middle cell drawn early is passed over).
  const std::string corridor = "[field]\nmap = \"\"\"\n#######\n#.....#\n#######\n\"\"\"\n";
  int left_ends = 0;
  for (int seed = 0; seed < 20; ++seed) {
    const Scenario one = load_scenario_string(
        "seed = " + std::to_string(seed) + "\n" + corridor + "[field.random]\nobstacles = 1\n",
        "t");
    // One obstacle, and taking a middle cell would split the corridor: exactly one end is
    // blocked, never both and never neither.
    const bool left = one.field.at(1, 1) == MapCell::Blocked;
    const bool right = one.field.at(5, 1) == MapCell::Blocked;
    EXPECT_NE(left, right) << "seed " << seed;
    EXPECT_EQ(count(one.field, MapCell::Free), 4) << "seed " << seed;
    EXPECT_EQ(connected_free(one.field), 4);
    left_ends += left;
  }
  // Which end is taken is the seed's draw, not a fixed choice: seeds 0..19 take the left end 12
  // times and the right end 8 times (the layout stream of each seed is fixed).
  EXPECT_EQ(left_ends, 12);
  EXPECT_THAT(load_error(corridor + "[field.random]\nobstacles = 10\n"),
              HasSubstr("test.toml:7:1: field.random.obstacles: expected at most"));
  EXPECT_THAT(load_error(corridor + "[field.random]\nobstacles = 10\n"),
              HasSubstr("(free interior cells that can take an obstacle without splitting the "
                        "field), got 10"));
  // Without the guarantee any free interior cell may be taken.
  const Scenario split =
      load_scenario_string(corridor + "[field.random]\nobstacles = 4\nconnected = false\n", "t");
  EXPECT_EQ(count(split.field, MapCell::Free), 1);
}

TEST(RandomLayoutError, BadSettings) {
  EXPECT_THAT(load_error("[field.random]\ncols = 12\n"),
              HasSubstr("test.toml:1:1: field.random.rows: expected the size of the walled field"));
  EXPECT_THAT(
      load_error("[field.random]\ncols = 2\nrows = 12\n"),
      HasSubstr("test.toml:2:8: field.random.cols: expected an integer in [3, 4096], got 2"));
  EXPECT_THAT(load_error("[field.random]\ncols = 10000\nrows = 10000\n"),
              HasSubstr("field.random.cols: expected an integer in [3, 4096], got 10000"));
  EXPECT_THAT(load_error("[field.random]\ncols = 5\nrows = 5\nobstacles = -1\n"),
              HasSubstr("test.toml:4:13: field.random.obstacles: expected an integer in [0, "));
  EXPECT_THAT(load_error("[field.random]\ncols = 5\nrows = 5\nobstacles = 1.5\n"),
              HasSubstr("test.toml:4:13: field.random.obstacles: expected an integer, got float"));
  EXPECT_THAT(load_error("[field.random]\ncols = 5\nrows = 5\nobstacle = 1\n"),
              HasSubstr("test.toml:4:1: field.random.obstacle: unknown key; did you mean "
                        "'field.random.obstacles'?"));
  EXPECT_THAT(load_error("[field.random]\ncols = 5\nrows = 5\nobstacles = 10\n"),
              HasSubstr("field.random.obstacles: expected at most"));
  EXPECT_THAT(load_error("[field.random]\ncols = 4\nrows = 4\nblobs = 5\nconnected = false\n"),
              HasSubstr("field.random.blobs: expected at most 1 (blobs that found room), got 5"));
  EXPECT_THAT(load_error("[field]\nmap = \"...\"\n[field.random]\ncols = 5\n"),
              HasSubstr("test.toml:4:8: field.random.cols: only for a field without a map"));
  EXPECT_THAT(
      load_error("[field]\nboundary = [[0,0],[4,0],[0,4]]\n[field.random]\nobstacles = 1\n"),
      HasSubstr("test.toml:3:1: field.random: random layouts need a grid field"));
  EXPECT_THAT(load_error("[field]\nrandom = 3\n"),
              HasSubstr("test.toml:2:10: field.random: expected a table ([field.random]), got "
                        "integer 3"));
}

// Found by scenario_fuzz (it took over 60 s under the fuzzer's instrumentation): a crowded
// 278 x 93 field whose blobs run out of room. The connectivity searches' budget grows with the
// field (core/layout.cpp search_budget: 2^20 + 64 per cell here, not 2^26), so the refusal comes
// in a tenth of a second, and it is the same every time: 4 100 blobs found room (4 659 with the
// old budget, after 1.3 s).
TEST(RandomLayoutError, CrowdedMidSizeFieldIsRefusedWithinTheBudget) {
  const std::string text =
      "seed = 1110\n[field.random]\ncols = 278\nrows = 93\nobstacles = 16\nblobs = 21024\n"
      "blob_size = 6\n[robots]\ncount = 3\nmin_separation = 2\nplacement = \"random\"\n";
  EXPECT_THAT(load_error(text), HasSubstr("test.toml:2:1: field.random.blobs: expected at most "
                                          "4100 (blobs that found room), got 21024"));
}

TEST(RandomLayout, FixedFieldsHaveNoRandomLayout) {
  const Scenario s = load_scenario_string("[field]\nmap = \"\"\"\n.1.\n\"\"\"\n", "t.toml");
  EXPECT_FALSE(s.field.has_random_layout());
  EXPECT_EQ(s.layout_seed, s.seed);
  const Scenario t = with_layout_seed(s, 99);
  EXPECT_EQ(t.field.cells, s.field.cells);
  EXPECT_EQ(t.layout_seed, 99u);
}

TEST(RandomLayout, OverridesCanAddALayout) {
  const Scenario s =
      load_scenario_string("[field]\nmap = \"\"\"\n#####\n#...#\n#...#\n#...#\n#####\n\"\"\"\n",
                           "t.toml", {parse_override("field.random.obstacles=2")});
  EXPECT_TRUE(s.field.has_random_layout());
  EXPECT_EQ(count(s.field, MapCell::Free), 7);
}

}  // namespace
}  // namespace fieldcov::core
