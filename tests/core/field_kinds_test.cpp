// field.random.kind: the rooms, maze, warehouse and cave floor plans (core/field_kinds.h), their
// keys and errors, and the limits of core/scenario.h (robots, sizes) that large fields meet.
#include "core/field_kinds.h"

#include <algorithm>
#include <cstdint>
#include <string>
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

int count(const std::vector<MapCell>& cells, MapCell what) {
  return static_cast<int>(std::count(cells.begin(), cells.end(), what));
}

// Free cells 4-connected to the first free cell.
int connected_free(const std::vector<MapCell>& cells, int cols, int rows) {
  std::vector<std::uint8_t> seen(cells.size(), 0);
  std::vector<int> queue;
  const auto first = std::find(cells.begin(), cells.end(), MapCell::Free);
  if (first == cells.end()) return 0;
  queue.push_back(static_cast<int>(first - cells.begin()));
  seen[queue.front()] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q];
    const int c = i % cols;
    const int r = i / cols;
    const int dc[4] = {-1, 0, 1, 0};
    const int dr[4] = {0, -1, 0, 1};
    for (int k = 0; k < 4; ++k) {
      const int nc = c + dc[k];
      const int nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= cols || nr >= rows) continue;
      const int j = nr * cols + nc;
      if (cells[j] != MapCell::Free || seen[j]) continue;
      seen[j] = 1;
      queue.push_back(j);
    }
  }
  return static_cast<int>(queue.size());
}

int connected_free(const FieldSpec& f) { return connected_free(f.cells, f.cols, f.rows); }

// A walled field of cols x rows with a kind (and `extra` lines of TOML after [field.random]).
std::string kind_scenario(const std::string& kind, int cols, int rows,
                          const std::string& extra = "", std::uint64_t seed = 1111) {
  return "seed = " + std::to_string(seed) + "\n[field.random]\ncols = " + std::to_string(cols) +
         "\nrows = " + std::to_string(rows) + "\nkind = \"" + kind + "\"\n" + extra;
}

const std::vector<std::string> kKinds{"rooms", "maze", "warehouse", "cave"};

bool ring_blocked(const FieldSpec& f) {
  for (int c = 0; c < f.cols; ++c) {
    if (f.at(c, 0) == MapCell::Free || f.at(c, f.rows - 1) == MapCell::Free) return false;
  }
  for (int r = 0; r < f.rows; ++r) {
    if (f.at(0, r) == MapCell::Free || f.at(f.cols - 1, r) == MapCell::Free) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Every kind: connected, walled, deterministic by seed, at any size up to 512 x 512.

class EveryKind : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryKind, IsOneConnectedRegionAtEverySize) {
  for (const auto& [cols, rows] :
       std::vector<std::pair<int, int>>{{24, 24}, {64, 64}, {128, 128}, {97, 41}, {512, 512}}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(GetParam() + " " + std::to_string(cols) + "x" + std::to_string(rows) + " seed " +
                   std::to_string(seed));
      const Scenario s = load_scenario_string(kind_scenario(GetParam(), cols, rows, "", seed), "t");
      const FieldSpec& f = s.field;
      ASSERT_EQ(f.cols, cols);
      ASSERT_EQ(f.rows, rows);
      const int free = count(f.cells, MapCell::Free);
      EXPECT_EQ(connected_free(f), free);
      // A floor, not a few cells: at least a fifth of the inside is free, and some is wall.
      EXPECT_GT(free, (cols - 2) * (rows - 2) / 5);
      EXPECT_LT(free, (cols - 2) * (rows - 2));
      EXPECT_TRUE(ring_blocked(f));
      EXPECT_EQ(count(f.cells, MapCell::Outside), 0);
    }
  }
}

TEST_P(EveryKind, SameSeedSameCellsOtherSeedsOtherCells) {
  const std::string text = kind_scenario(GetParam(), 64, 48);
  const Scenario a = load_scenario_string(text, "t");
  const Scenario b = load_scenario_string(text, "t");
  EXPECT_EQ(a.field.cells, b.field.cells);
  EXPECT_EQ(with_layout_seed(a, a.seed).field.cells, a.field.cells);
  std::vector<std::vector<MapCell>> layouts;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Scenario s = with_layout_seed(a, seed);
    EXPECT_EQ(with_layout_seed(a, seed).field.cells, s.field.cells);
    EXPECT_EQ(connected_free(s.field), count(s.field.cells, MapCell::Free));
    layouts.push_back(s.field.cells);
  }
  std::sort(layouts.begin(), layouts.end());
  EXPECT_EQ(std::unique(layouts.begin(), layouts.end()), layouts.end());
}

TEST_P(EveryKind, ExplicitDefaultsAreTheDefaults) {
  const Scenario plain = load_scenario_string(kind_scenario(GetParam(), 40, 40), "t");
  std::string table;
  if (GetParam() == "rooms") table = "min_size = 5\nmax_size = 12\ndoor_width = 1\n";
  if (GetParam() == "maze") table = "corridor_width = 1\nwall_thickness = 1\nloops = 0.0\n";
  if (GetParam() == "warehouse") {
    table =
        "min_shelf_length = 6\nmax_shelf_length = 12\nshelf_depth = 2\naisle_width = 2\n"
        "cross_aisle_width = 2\n";
  }
  if (GetParam() == "cave") table = "fill = 0.45\niterations = 5\nbirth = 5\nsurvival = 4\n";
  const Scenario given = load_scenario_string(
      kind_scenario(GetParam(), 40, 40, "[field.random." + GetParam() + "]\n" + table), "t");
  EXPECT_EQ(plain.field.cells, given.field.cells);
}

TEST_P(EveryKind, StartsOnAPlanWallStayFreeAndJoined) {
  // Starts in every corner of the inside and the middle: whatever the plan draws there, the
  // start cells are free and reachable from each other.
  const std::string text = kind_scenario(
      GetParam(), 45, 33, "[robots]\nstarts = [[1, 1], [43, 1], [1, 31], [43, 31], [22, 16]]\n");
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Scenario s = with_layout_seed(load_scenario_string(text, "t"), seed);
    const FieldSpec& f = s.field;
    for (const StartSpec& start : s.robots.starts) {
      EXPECT_EQ(f.at(start.cell.col, start.cell.row), MapCell::Free);
    }
    EXPECT_EQ(connected_free(f), count(f.cells, MapCell::Free)) << "seed " << seed;
  }
}

TEST_P(EveryKind, OnAMapKeepsTheMapsWallsAndJoinsItsStartDigits) {
  // A map whose own wall splits it into two halves joined by a gap in row 6: the plan may close
  // the gap, and then opens a way again, only through its own walls.
  std::string map = "[field]\nmap = \"\"\"\n";
  for (int r = 0; r < 30; ++r) {
    std::string row(40, '.');
    if (r != 6) row[20] = '#';
    if (r == 3) row[5] = '1';
    if (r == 25) row[33] = '2';
    map += row + "\n";
  }
  map += "\"\"\"\n[field.random]\nkind = \"" + GetParam() + "\"\n";
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Scenario s = with_layout_seed(load_scenario_string(map, "t"), seed);
    const FieldSpec& f = s.field;
    EXPECT_EQ(f.at(5, 3), MapCell::Free);
    EXPECT_EQ(f.at(33, 25), MapCell::Free);
    for (int r = 0; r < 30; ++r) {
      if (r != 6) {
        EXPECT_EQ(f.at(20, r), MapCell::Blocked);
      }
    }
    EXPECT_EQ(connected_free(f), count(f.cells, MapCell::Free)) << "seed " << seed;
  }
}

TEST_P(EveryKind, ScatteredObstaclesGoOnTopAndKeepItConnected) {
  const Scenario bare = load_scenario_string(kind_scenario(GetParam(), 50, 50), "t");
  const int bare_free = count(bare.field.cells, MapCell::Free);
  for (const std::string scatter : {"obstacles = 40\n", "obstacles = 40\nblobs = 3\n"}) {
    const Scenario more = load_scenario_string(kind_scenario(GetParam(), 50, 50, scatter), "t");
    const FieldSpec& f = more.field;
    const int free = count(f.cells, MapCell::Free);
    if (scatter.find("blobs") == std::string::npos) {
      EXPECT_EQ(free, bare_free - 40);
    } else {  // a blob is smaller where the floor is narrow
      EXPECT_LT(free, bare_free - 40 - 3);
      EXPECT_GE(free, bare_free - 40 - 3 * 4);
    }
    EXPECT_EQ(connected_free(f), free);
    for (std::size_t i = 0; i < f.cells.size(); ++i) {
      if (bare.field.cells[i] == MapCell::Blocked) {
        EXPECT_EQ(f.cells[i], MapCell::Blocked);
      }
    }
  }
}

TEST_P(EveryKind, RandomStartsOfManyRobotsOnALargeFloor) {
  const Scenario s = load_scenario_string(
      kind_scenario(GetParam(), 128, 128, "[robots]\ncount = 64\nmin_separation = 2\n"), "t");
  const std::vector<Cell> starts = resolve_starts(s, 64, map_grid(s.field));
  ASSERT_EQ(starts.size(), 64u);
  for (const Cell& c : starts) EXPECT_EQ(s.field.at(c.col, c.row), MapCell::Free);
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryKind, ::testing::ValuesIn(kKinds),
                         [](const auto& info) { return info.param; });

// ---------------------------------------------------------------------------------------------
// What each kind draws.

RandomLayoutSpec spec_of(LayoutKind kind) {
  RandomLayoutSpec spec;
  spec.kind = kind;
  return spec;
}

TEST(RoomsKind, RoomsAreRectanglesWithinTheirSizesJoinedByOneDoorPerWall) {
  RandomLayoutSpec spec = spec_of(LayoutKind::Rooms);
  spec.rooms = {4, 9, 1};
  const int cols = 61;
  const int rows = 47;
  for (std::uint64_t seed : {5u, 6u, 7u}) {
    std::vector<MapCell> cells = draw_floor_plan(spec, cols, rows, seed);
    EXPECT_EQ(connected_free(cells, cols, rows), count(cells, MapCell::Free));
    // A door (one cell wide) is a free cell between two wall cells; a room cell never is (rooms
    // are at least 4 cells a side). Closing the doors leaves the rooms.
    auto blocked = [&](int c, int r) { return cells[r * cols + c] == MapCell::Blocked; };
    std::vector<int> doors;
    for (int r = 1; r < rows - 1; ++r) {
      for (int c = 1; c < cols - 1; ++c) {
        if (!blocked(c, r) && ((blocked(c - 1, r) && blocked(c + 1, r)) ||
                               (blocked(c, r - 1) && blocked(c, r + 1)))) {
          doors.push_back(r * cols + c);
        }
      }
    }
    for (const int d : doors) cells[d] = MapCell::Blocked;
    // Each region left is a full rectangle with sides in [4, 9].
    std::vector<std::uint8_t> seen(cells.size(), 0);
    int rooms = 0;
    for (int i = 0; i < cols * rows; ++i) {
      if (cells[i] != MapCell::Free || seen[i]) continue;
      ++rooms;
      std::vector<int> queue{i};
      seen[i] = 1;
      int c0 = cols, c1 = -1, r0 = rows, r1 = -1;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const int j = queue[q];
        c0 = std::min(c0, j % cols);
        c1 = std::max(c1, j % cols);
        r0 = std::min(r0, j / cols);
        r1 = std::max(r1, j / cols);
        for (const int n : {j - 1, j + 1, j - cols, j + cols}) {
          if (cells[n] == MapCell::Free && !seen[n]) {
            seen[n] = 1;
            queue.push_back(n);
          }
        }
      }
      const int w = c1 - c0 + 1;
      const int h = r1 - r0 + 1;
      EXPECT_EQ(static_cast<int>(queue.size()), w * h) << "a room that is not a rectangle";
      EXPECT_GE(w, 4);
      EXPECT_LE(w, 9);
      EXPECT_GE(h, 4);
      EXPECT_LE(h, 9);
    }
    // One door per split wall: the rooms and doors form a tree.
    EXPECT_EQ(static_cast<int>(doors.size()), rooms - 1);
    EXPECT_GT(rooms, 20);
  }
}

TEST(RoomsKind, WideDoors) {
  RandomLayoutSpec spec = spec_of(LayoutKind::Rooms);
  spec.rooms = {6, 14, 3};
  const int cols = 80;
  const int rows = 60;
  const std::vector<MapCell> cells = draw_floor_plan(spec, cols, rows, 3);
  EXPECT_EQ(connected_free(cells, cols, rows), count(cells, MapCell::Free));
  // A door's middle cell has door cells above and below (or left and right), and walls beyond
  // them; with one-cell doors there would be none.
  int middles = 0;
  for (int r = 2; r < rows - 2; ++r) {
    for (int c = 2; c < cols - 2; ++c) {
      auto at = [&](int cc, int rr) { return cells[rr * cols + cc]; };
      if (at(c, r) != MapCell::Free) continue;
      const bool vertical = at(c, r - 2) == MapCell::Blocked && at(c, r + 2) == MapCell::Blocked &&
                            at(c, r - 1) == MapCell::Free && at(c, r + 1) == MapCell::Free;
      const bool horizontal = at(c - 2, r) == MapCell::Blocked &&
                              at(c + 2, r) == MapCell::Blocked && at(c - 1, r) == MapCell::Free &&
                              at(c + 1, r) == MapCell::Free;
      if (vertical || horizontal) ++middles;
    }
  }
  EXPECT_GT(middles, 0);
}

TEST(MazeKind, CorridorsAndWallsHaveTheirWidths) {
  RandomLayoutSpec spec = spec_of(LayoutKind::Maze);
  spec.maze = {3, 2, 0.0};
  const int cols = 2 + 10 * 5;  // ten squares of 3 on a pitch of 5, walls of 2 around
  const int rows = 2 + 6 * 5;
  const std::vector<MapCell> cells = draw_floor_plan(spec, cols, rows, 9);
  const int free = count(cells, MapCell::Free);
  EXPECT_EQ(connected_free(cells, cols, rows), free);
  // A perfect maze: 60 squares of 9 cells and 59 openings of 3 x 2.
  EXPECT_EQ(free, 60 * 9 + 59 * 6);
  // Outer walls two thick.
  for (int c = 0; c < cols; ++c) {
    EXPECT_EQ(cells[c], MapCell::Blocked);
    EXPECT_EQ(cells[cols + c], MapCell::Blocked);
  }
  // Loops open more walls: every inner wall with loops = 1.
  spec.maze.loops = 1.0;
  const std::vector<MapCell> open = draw_floor_plan(spec, cols, rows, 9);
  EXPECT_EQ(count(open, MapCell::Free), 60 * 9 + (9 * 6 + 10 * 5) * 6);
}

TEST(WarehouseKind, ShelvesAreRowsOfRectanglesWithAislesAround) {
  RandomLayoutSpec spec = spec_of(LayoutKind::Warehouse);
  spec.warehouse = {5, 8, 3, 2, 1};
  const int cols = 70;
  const int rows = 40;
  const std::vector<MapCell> cells = draw_floor_plan(spec, cols, rows, 4);
  EXPECT_EQ(connected_free(cells, cols, rows), count(cells, MapCell::Free));
  // Inside the ring, the cells within aisle_width of it are free.
  for (int r = 1; r < rows - 1; ++r) {
    for (int c = 1; c < cols - 1; ++c) {
      if (r <= 2 || c <= 2 || r >= rows - 3 || c >= cols - 3) {
        EXPECT_EQ(cells[r * cols + c], MapCell::Free) << c << "," << r;
      }
    }
  }
  // Shelf rows: (38 - 2) / (3 + 2) = 7 rows of 3 cells; the blocked inside cells are a multiple
  // of 7 * 3.
  const int inside_blocked = count(cells, MapCell::Blocked) - (2 * cols + 2 * rows - 4);
  EXPECT_GT(inside_blocked, 0);
  EXPECT_EQ(inside_blocked % 21, 0);
}

TEST(CaveKind, SmoothingAndFillShapeTheCave) {
  RandomLayoutSpec spec = spec_of(LayoutKind::Cave);
  const int cols = 100;
  const int rows = 80;
  spec.cave.iterations = 0;
  spec.cave.fill = 0.0;
  EXPECT_EQ(count(draw_floor_plan(spec, cols, rows, 1), MapCell::Free), 98 * 78);
  spec.cave.fill = 1.0;
  EXPECT_EQ(count(draw_floor_plan(spec, cols, rows, 1), MapCell::Free), 0);
  // Raw noise has many regions; smoothing leaves few.
  spec.cave.fill = 0.45;
  std::vector<MapCell> raw = draw_floor_plan(spec, cols, rows, 1);
  spec.cave.iterations = 5;
  std::vector<MapCell> smooth = draw_floor_plan(spec, cols, rows, 1);
  const std::vector<std::uint8_t> none(raw.size(), 0);
  const int raw_free = count(raw, MapCell::Free);
  const int smooth_free = count(smooth, MapCell::Free);
  EXPECT_LT(settle_floor_plan(raw, cols, rows, none, {}), raw_free / 2);
  EXPECT_GT(settle_floor_plan(smooth, cols, rows, none, {}), smooth_free / 2);
}

TEST(SettleFloorPlan, KeepsTheLargestRegionAndJoinsStartsThroughPlanWalls) {
  // Three regions: A (6 cells), B (2), C (1), split by plan walls (openable) and a map wall.
  const int cols = 7;
  const int rows = 3;
  auto B = MapCell::Blocked;
  auto F = MapCell::Free;
  std::vector<MapCell> cells{F, F, F, B, F, F, B,  //
                             F, F, F, B, B, B, F,  //
                             B, B, B, B, B, B, B};
  std::vector<std::uint8_t> openable{0, 0, 0, 1, 0, 0, 0,  //
                                     0, 0, 0, 0, 0, 0, 0,  //
                                     0, 0, 0, 0, 0, 0, 0};
  std::vector<MapCell> dropped = cells;
  EXPECT_EQ(settle_floor_plan(dropped, cols, rows, openable, {}), 6);
  EXPECT_EQ(dropped[4], B);
  EXPECT_EQ(dropped[13], B);
  // A start in B: the plan wall at (3, 0) opens; C, walled off by the map, is kept for its start.
  std::vector<MapCell> joined = cells;
  EXPECT_EQ(settle_floor_plan(joined, cols, rows, openable, {{5, 0}, {6, 1}}), 10);
  EXPECT_EQ(joined[3], F);
  EXPECT_EQ(joined[13], F);
}

// ---------------------------------------------------------------------------------------------
// Errors, one per class of bad input.

TEST(KindErrors, UnknownKindSuggestsTheNearest) {
  const std::string e = load_error(kind_scenario("mazes", 20, 20));
  EXPECT_THAT(e, HasSubstr("test.toml:5:8: field.random.kind"));
  EXPECT_THAT(e, HasSubstr("maze"));
}

TEST(KindErrors, ATableOfAnotherKind) {
  EXPECT_THAT(load_error(kind_scenario("rooms", 20, 20, "[field.random.maze]\nloops = 0.5\n")),
              HasSubstr("test.toml:6:1: field.random.maze: only with field.random.kind = "
                        "\"maze\" (the kind is \"rooms\")"));
  EXPECT_THAT(load_error("[field.random]\ncols = 9\nrows = 9\n[field.random.cave]\nfill = 0.4\n"),
              HasSubstr("field.random.cave: only with field.random.kind = \"cave\" (the kind "
                        "is \"scatter\")"));
  EXPECT_THAT(load_error(kind_scenario("rooms", 20, 20, "rooms = 3\n")),
              HasSubstr("field.random.rooms: expected a table"));
}

struct BadValue {
  std::string kind;
  std::string line;  // in the kind's table
  std::string message;
};

TEST(KindErrors, ValuesOutOfRangeOrOfTheWrongType) {
  for (const BadValue& bad : std::vector<BadValue>{
           {"rooms", "min_size = 0",
            "field.random.rooms.min_size: expected an integer in [1, 4096], got 0"},
           {"rooms", "max_size = 2",
            "field.random.rooms.max_size: expected an integer in [3, 4096], got 2"},
           {"rooms", "door_width = 0",
            "field.random.rooms.door_width: expected an integer in [1, 4096]"},
           {"rooms", "door_width = 1.5", "field.random.rooms.door_width: expected an integer"},
           {"maze", "corridor_width = 0",
            "field.random.maze.corridor_width: expected an integer in [1, 4096]"},
           {"maze", "wall_thickness = 5000",
            "field.random.maze.wall_thickness: expected an integer in [1, 4096]"},
           {"maze", "loops = 1.5", "field.random.maze.loops: expected in [0, 1], got 1.5"},
           {"maze", "loops = \"some\"", "field.random.maze.loops: expected a number"},
           {"warehouse", "min_shelf_length = 0",
            "field.random.warehouse.min_shelf_length: expected an integer in [1, 4096]"},
           {"warehouse", "max_shelf_length = -3",
            "field.random.warehouse.max_shelf_length: expected an integer in [1, 4096]"},
           {"warehouse", "shelf_depth = 0",
            "field.random.warehouse.shelf_depth: expected an integer in [1, 4096]"},
           {"warehouse", "aisle_width = 0",
            "field.random.warehouse.aisle_width: expected an integer in [1, 4096]"},
           {"warehouse", "cross_aisle_width = 0",
            "field.random.warehouse.cross_aisle_width: expected an integer in [1, 4096]"},
           {"cave", "fill = -0.1", "field.random.cave.fill: expected in [0, 1], got -0.1"},
           {"cave", "iterations = 65",
            "field.random.cave.iterations: expected an integer in [0, 64], got 65"},
           {"cave", "birth = 9", "field.random.cave.birth: expected an integer in [0, 8], got 9"},
           {"cave", "survival = -1",
            "field.random.cave.survival: expected an integer in [0, 8], got -1"},
       }) {
    SCOPED_TRACE(bad.line);
    const std::string e = load_error(
        kind_scenario(bad.kind, 60, 60, "[field.random." + bad.kind + "]\n" + bad.line + "\n"));
    EXPECT_THAT(e, HasSubstr("test.toml:7:"));
    EXPECT_THAT(e, HasSubstr(bad.message));
  }
}

TEST(KindErrors, KeysThatDisagreeWithEachOther) {
  EXPECT_THAT(load_error(kind_scenario("rooms", 60, 60,
                                       "[field.random.rooms]\nmin_size = 6\nmax_size = 12\n")),
              HasSubstr("test.toml:8:12: field.random.rooms.max_size: expected at least 2 * "
                        "min_size + 1 = 13"));
  EXPECT_THAT(
      load_error(kind_scenario("rooms", 60, 60, "[field.random.rooms]\ndoor_width = 6\n")),
      HasSubstr(
          "test.toml:7:14: field.random.rooms.door_width: expected at most min_size = 5, got 6"));
  EXPECT_THAT(load_error(kind_scenario(
                  "warehouse", 60, 60,
                  "[field.random.warehouse]\nmin_shelf_length = 9\nmax_shelf_length = 8\n")),
              HasSubstr("test.toml:8:20: field.random.warehouse.max_shelf_length: expected at "
                        "least min_shelf_length = 9, got 8"));
}

TEST(KindErrors, AFieldTooSmallForTheKind) {
  EXPECT_THAT(load_error(kind_scenario("rooms", 6, 40)),
              HasSubstr("field.random.rooms.min_size: expected at most the field's inside, 4 x 38 "
                        "cells (the field less its wall ring), got 5"));
  EXPECT_THAT(
      load_error(kind_scenario("maze", 30, 30,
                               "[field.random.maze]\ncorridor_width = 20\nwall_thickness = 6\n")),
      HasSubstr("test.toml:7:18: field.random.maze.corridor_width: expected "
                "corridor_width + 2 * wall_thickness at most the field's 30 x 30 cells, got "
                "20 + 2 * 6 = 32"));
  EXPECT_THAT(
      load_error(kind_scenario("warehouse", 60, 7)),
      HasSubstr("field.random.warehouse.shelf_depth: expected shelf_depth + 2 * aisle_width "
                "at most the field's inside height, 5 cells"));
  EXPECT_THAT(load_error(kind_scenario("warehouse", 9, 60)),
              HasSubstr("field.random.warehouse.min_shelf_length: expected min_shelf_length + 2 * "
                        "aisle_width at most the field's inside width, 7 cells"));
  // Of a map's size too.
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"\n1....\n.....\n.....\n\"\"\"\n[field.random]\n"
                         "kind = \"rooms\"\n"),
              HasSubstr("field.random.rooms.min_size: expected at most the field's inside, 3 x 1"));
}

TEST(KindErrors, APlanThatKeepsTooFewFreeCells) {
  // A cave of solid rock.
  EXPECT_THAT(load_error(kind_scenario("cave", 40, 40, "[field.random.cave]\nfill = 1.0\n")),
              HasSubstr("test.toml:7:8: field.random.cave.fill: expected a cave floor plan keeping "
                        "at least 1 free cells (robots.count) in one region, got fill 1, which "
                        "keeps 0 on layout seed 1111"));
  // More robots than a small maze has cells: the kind is named, with the robots it needs.
  EXPECT_THAT(load_error(kind_scenario("maze", 7, 7, "[robots]\ncount = 20\n")),
              HasSubstr("test.toml:5:8: field.random.kind: expected a maze floor plan keeping at "
                        "least 20 free cells (robots.count) in one region, got \"maze\" on 7 x 7 "
                        "cells, which keeps 17 on layout seed 1111"));
  // Regenerating with another seed names the seed.
  const Scenario s =
      load_scenario_string(kind_scenario("cave", 12, 12, "[robots]\ncount = 1\n"), "t");
  bool failed = false;
  for (std::uint64_t seed = 0; seed < 200 && !failed; ++seed) {
    Scenario more = s;
    more.field.random->min_free = 40;
    try {
      with_layout_seed(more, seed);
    } catch (const InputError& e) {
      failed = true;
      EXPECT_THAT(e.what(), HasSubstr("on layout seed " + std::to_string(seed)));
    }
  }
  EXPECT_TRUE(failed);
}

TEST(KindErrors, OverridesAreCheckedAsTheFile) {
  const std::vector<Override> o{parse_override("field.random.maze.wall_thickness=0")};
  try {
    load_scenario_string(kind_scenario("maze", 20, 20), "test.toml", o);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set field.random.maze.wall_thickness=0: "
                                    "field.random.maze.wall_thickness: expected an integer in [1, "
                                    "4096], got 0"));
  }
  // A kind set by --set on a file without one.
  const Scenario s = load_scenario_string("[field.random]\ncols = 30\nrows = 30\n", "t",
                                          {parse_override("field.random.kind=cave")});
  EXPECT_EQ(s.field.random->kind, LayoutKind::Cave);
  EXPECT_EQ(connected_free(s.field), count(s.field.cells, MapCell::Free));
}

// ---------------------------------------------------------------------------------------------
// The scatter kind is the paper's generator, unchanged.

TEST(ScatterKind, NamingItChangesNothing) {
  const std::string base =
      "seed = 4\n[field.random]\ncols = 30\nrows = 20\nobstacles = 30\nblobs = 4\n";
  const Scenario plain = load_scenario_string(base, "t");
  const Scenario named = load_scenario_string(base + "kind = \"scatter\"\n", "t");
  EXPECT_EQ(plain.field.random->kind, LayoutKind::Scatter);
  EXPECT_EQ(plain.field.cells, named.field.cells);
  EXPECT_EQ(with_layout_seed(plain, 99).field.cells, with_layout_seed(named, 99).field.cells);
}

// ---------------------------------------------------------------------------------------------
// Limits.

std::string walled(int cols, int rows, const std::string& robots) {
  return "[field.random]\ncols = " + std::to_string(cols) + "\nrows = " + std::to_string(rows) +
         "\n[robots]\n" + robots;
}

TEST(Limits, TwoHundredFiftyFiveRobotsAndMoreAreAccepted) {
  for (const int n : {255, 256, 300, limits::kMaxRobots}) {
    SCOPED_TRACE(n);
    const Scenario s =
        load_scenario_string(walled(40, 40, "count = " + std::to_string(n) + "\n"), "t");
    EXPECT_EQ(s.robots.count, n);
    const std::vector<Cell> starts = resolve_starts(s, n, map_grid(s.field));
    EXPECT_EQ(starts.size(), static_cast<std::size_t>(n));
  }
  // Given starts: 255 distinct cells.
  std::string starts = "starts = [";
  for (int k = 0; k < 255; ++k) {
    starts +=
        (k ? ", [" : "[") + std::to_string(1 + k % 30) + ", " + std::to_string(1 + k / 30) + "]";
  }
  const Scenario given = load_scenario_string(walled(32, 32, starts + "]\n"), "t");
  EXPECT_EQ(given.robots.count, 255);
  EXPECT_EQ(resolve_starts(given, 255, map_grid(given.field)).size(), 255u);
}

TEST(Limits, OneRobotBeyondTheLimitIsRefused) {
  EXPECT_THAT(
      load_error(walled(60, 60, "count = " + std::to_string(limits::kMaxRobots + 1) + "\n")),
      HasSubstr("test.toml:5:9: robots.count: expected an integer in [1, 1024], got 1025"));
  // More robots than free cells (a 5 x 5 field has 9).
  EXPECT_THAT(load_error(walled(5, 5, "count = 10\n")),
              HasSubstr("robots.count: expected at most 9 (free cells"));
}

TEST(Limits, FieldSidesAndSensingRadius) {
  EXPECT_THAT(load_error("[field.random]\ncols = 4097\nrows = 10\n"),
              HasSubstr("field.random.cols: expected an integer in [3, 4096], got 4097"));
  EXPECT_THAT(load_error("[field.random]\ncols = 10\nrows = 10\n[sensing]\nradius = 7\n"),
              HasSubstr("sensing.radius: expected an integer in [1, 6], got 7"));
  const Scenario big = load_scenario_string(
      "[field.random]\ncols = 4096\nrows = 3\nkind = \"cave\"\n"
      "[field.random.cave]\nfill = 0\niterations = 0\n",
      "t");
  EXPECT_EQ(count(big.field.cells, MapCell::Free), 4094);
}

// A 512 x 512 field as a MovingAI map and as a TOML picture: loads, with the cells as drawn.
std::string big_picture(char free, char wall) {
  std::string rows;
  for (int r = 0; r < 512; ++r) {
    std::string row(512, free);
    for (int c = 0; c < 512; ++c) {
      if (r == 0 || c == 0 || r == 511 || c == 511 || (c % 16 == 8 && r % 64 != 5)) row[c] = wall;
    }
    rows += row + "\n";
  }
  return rows;
}

int big_picture_free() {
  int blocked_inside = 0;
  for (int c = 1; c < 511; ++c) {
    if (c % 16 == 8) blocked_inside += 510 - 8;  // open in rows 5, 69, ..., 453
  }
  return 510 * 510 - blocked_inside;
}

TEST(LargeMaps, A512By512MovingAiMapLoads) {
  const std::string text = "type octile\nheight 512\nwidth 512\nmap\n" + big_picture('.', 'T');
  const Scenario s = load_scenario_string(text, "big.map", {parse_override("robots.count=255")});
  EXPECT_EQ(s.field.cols, 512);
  EXPECT_EQ(s.field.rows, 512);
  EXPECT_EQ(count(s.field.cells, MapCell::Free), big_picture_free());
  EXPECT_EQ(connected_free(s.field), big_picture_free());
  EXPECT_EQ(s.robots.count, 255);
}

TEST(LargeMaps, A512By512TomlMapLoadsWithAKindOnTop) {
  const std::string text = "[field]\nmap = \"\"\"\n" + big_picture('.', '#') +
                           "\"\"\"\n[field.random]\nkind = \"cave\"\n[robots]\ncount = 64\n";
  const Scenario plain =
      load_scenario_string("[field]\nmap = \"\"\"\n" + big_picture('.', '#') + "\"\"\"\n", "t");
  EXPECT_EQ(count(plain.field.cells, MapCell::Free), big_picture_free());
  const Scenario s = load_scenario_string(text, "t");
  EXPECT_EQ(s.field.cols, 512);
  EXPECT_EQ(connected_free(s.field), count(s.field.cells, MapCell::Free));
  for (std::size_t i = 0; i < s.field.cells.size(); ++i) {
    if (plain.field.cells[i] == MapCell::Blocked) {
      ASSERT_EQ(s.field.cells[i], MapCell::Blocked) << i;
    }
  }
}

}  // namespace
}  // namespace fieldcov::core
