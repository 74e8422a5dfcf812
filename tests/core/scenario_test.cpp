#include "core/scenario.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "support/tmpdir.h"

namespace fieldcov::core {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// The message of the InputError that loading `text` raises (a test failure when none is raised).
std::string load_error(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    load_scenario_string(text, "test.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return "";
}

std::vector<Override> sets(const std::vector<std::string>& texts) {
  std::vector<Override> out;
  for (const std::string& t : texts) out.push_back(parse_override(t));
  return out;
}

// Lines 1-6: a 4 x 3 map with one start. Tests append sections from line 7 on.
constexpr const char* kMiniMap = R"([field]
map = """
####
#1.#
####
"""
)";

// The paper's field (docs/rules.md), with every other key at a value different from its default.
constexpr const char* kFull = R"(name = "full"
description = "every key set"
seed = 42

[field]
cell_size = 0.5
map = """
############
###...##..##
#5.........#
#.#........#
#....#.##..#
#..3.....4.#
#....1.....#
#.##..#....#
#.......2..#
#.......#..#
##....#....#
############
"""

[robots]
count = 3
actions = 8
radius = 0.25
max_speed = 1.5
max_accel = 3

[sensing]
radius = 3
shape = "disc"
occlusion = true
memory = "none"

[reward]
new_cell = 5.0
revisit = 0.5

[learner]
alpha = 0.1
gamma = 0.9
epsilon = 0.5
decay = 0.95
episodes = 200
max_steps = 5000
max_states = 123

[physics]
dt = 0.01
velocity_iterations = 6
position_iterations = 2
)";

TEST(Scenario, FullScenarioRoundTripsEveryField) {
  const Scenario s = load_scenario_string(kFull, "full.toml");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.description, "every key set");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.source, "full.toml");
  EXPECT_DOUBLE_EQ(s.field.cell_size, 0.5);
  EXPECT_TRUE(s.field.has_map());
  EXPECT_EQ(s.field.cols, 12);
  EXPECT_EQ(s.field.rows, 12);
  EXPECT_TRUE(s.field.boundary.empty());
  EXPECT_EQ(s.robots.count, 3);
  EXPECT_EQ(s.robots.actions, 8);
  EXPECT_DOUBLE_EQ(s.robots.radius, 0.25);
  EXPECT_DOUBLE_EQ(s.robots.max_speed, 1.5);
  EXPECT_DOUBLE_EQ(s.robots.max_accel, 3.0);
  EXPECT_EQ(s.sensing.radius, 3);
  EXPECT_EQ(s.sensing.shape, SensingShape::Disc);
  EXPECT_TRUE(s.sensing.occlusion);
  EXPECT_EQ(s.sensing.memory, SensingMemory::None);
  EXPECT_DOUBLE_EQ(s.reward.new_cell, 5.0);
  EXPECT_DOUBLE_EQ(s.reward.revisit, 0.5);
  EXPECT_DOUBLE_EQ(s.learner.alpha, 0.1);
  EXPECT_DOUBLE_EQ(s.learner.gamma, 0.9);
  EXPECT_DOUBLE_EQ(s.learner.epsilon, 0.5);
  EXPECT_DOUBLE_EQ(s.learner.decay, 0.95);
  EXPECT_EQ(s.learner.episodes, 200);
  EXPECT_EQ(s.learner.max_steps, 5000);
  EXPECT_EQ(s.learner.max_states, 123);
  EXPECT_DOUBLE_EQ(s.physics.dt, 0.01);
  EXPECT_EQ(s.physics.velocity_iterations, 6);
  EXPECT_EQ(s.physics.position_iterations, 2);
}

TEST(Scenario, InterfaceExampleMapHasStartsAtTheirDigits) {
  const Scenario s = load_scenario_string(kFull, "full.toml");
  const FieldSpec& f = s.field;
  ASSERT_EQ(f.cells.size(), 144u);
  // Five digits are drawn; robots.count = 3 uses the first three.
  ASSERT_EQ(f.map_starts.size(), 5u);
  EXPECT_EQ(f.map_starts[0], (Cell{5, 6}));
  EXPECT_EQ(f.map_starts[1], (Cell{8, 8}));
  EXPECT_EQ(f.map_starts[2], (Cell{3, 5}));
  EXPECT_EQ(f.map_starts[3], (Cell{9, 5}));
  EXPECT_EQ(f.map_starts[4], (Cell{1, 2}));
  EXPECT_EQ(s.robots.count, 3);
  // Start cells are free; the wall ring and the drawn obstacles are blocked.
  EXPECT_EQ(f.at(5, 6), MapCell::Free);
  EXPECT_EQ(f.at(0, 0), MapCell::Blocked);
  EXPECT_EQ(f.at(11, 11), MapCell::Blocked);
  EXPECT_EQ(f.at(2, 3), MapCell::Blocked);
  EXPECT_EQ(f.at(3, 1), MapCell::Free);
  // The paper's field: 144 cells, 44 wall cells, 15 obstacles, 85 free.
  EXPECT_EQ(std::count(f.cells.begin(), f.cells.end(), MapCell::Free), 85);
}

TEST(Scenario, DefaultsWhenKeysAreLeftOut) {
  const Scenario s = load_scenario_string(kMiniMap, "some/dir/mini.toml");
  const Scenario def;
  EXPECT_EQ(s.name, "mini");  // the file name without extension
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.seed, def.seed);
  EXPECT_DOUBLE_EQ(s.field.cell_size, 1.0);
  EXPECT_EQ(s.field.cols, 4);
  EXPECT_EQ(s.field.rows, 3);
  EXPECT_EQ(s.robots.count, 1);  // one start digit
  EXPECT_EQ(s.robots.actions, 4);
  EXPECT_DOUBLE_EQ(s.robots.radius, def.robots.radius);
  EXPECT_DOUBLE_EQ(s.robots.max_speed, def.robots.max_speed);
  EXPECT_DOUBLE_EQ(s.robots.max_accel, def.robots.max_accel);
  EXPECT_EQ(s.sensing.radius, 2);
  EXPECT_EQ(s.sensing.shape, SensingShape::Square);
  EXPECT_FALSE(s.sensing.occlusion);
  EXPECT_EQ(s.sensing.memory, SensingMemory::Shared);
  EXPECT_DOUBLE_EQ(s.reward.new_cell, 10.0);
  EXPECT_DOUBLE_EQ(s.reward.revisit, 1.0);
  EXPECT_DOUBLE_EQ(s.learner.alpha, 0.01);
  EXPECT_DOUBLE_EQ(s.learner.gamma, 0.6);
  EXPECT_DOUBLE_EQ(s.learner.epsilon, 0.8);
  EXPECT_DOUBLE_EQ(s.learner.decay, 0.99);
  EXPECT_EQ(s.learner.episodes, 1000);
  EXPECT_EQ(s.learner.state, LearnerState::Observation);
  EXPECT_EQ(s.learner.max_steps, 100000);
  EXPECT_EQ(s.learner.max_states, 0);  // no cap
  EXPECT_DOUBLE_EQ(s.physics.dt, 1.0 / 60.0);
  EXPECT_EQ(s.physics.velocity_iterations, 8);
  EXPECT_EQ(s.physics.position_iterations, 3);
}

TEST(Scenario, RobotCountDefaultsToStartDigitsOrOne) {
  const Scenario three = load_scenario_string(R"([field]
map = """
#####
#3.1#
#.2.#
#####
"""
)",
                                              "t.toml");
  EXPECT_EQ(three.robots.count, 3);
  ASSERT_EQ(three.field.map_starts.size(), 3u);
  EXPECT_EQ(three.field.map_starts[0], (Cell{3, 1}));
  EXPECT_EQ(three.field.map_starts[1], (Cell{2, 2}));
  EXPECT_EQ(three.field.map_starts[2], (Cell{1, 1}));

  const Scenario none = load_scenario_string("[field]\nmap = \"\"\"\n...\n...\n\"\"\"\n", "t.toml");
  EXPECT_EQ(none.robots.count, 1);
  EXPECT_TRUE(none.field.map_starts.empty());
}

TEST(Scenario, IntegersAreAcceptedForFloats) {
  const Scenario s = load_scenario_string(std::string(kMiniMap) + "[learner]\nalpha = 1\n", "t");
  EXPECT_DOUBLE_EQ(s.learner.alpha, 1.0);
}

TEST(Scenario, MapToleratesCrlfTrailingSpaceAndTrailingEmptyLines) {
  const std::string text = "[field]\r\nmap = \"\"\"\r\n#..#  \r\n.1..\t\r\n\r\n   \r\n\"\"\"\r\n";
  const Scenario s = load_scenario_string(text, "t.toml");
  EXPECT_EQ(s.field.cols, 4);
  EXPECT_EQ(s.field.rows, 2);
  EXPECT_EQ(s.field.map_starts[0], (Cell{1, 1}));
  EXPECT_EQ(s.field.at(3, 0), MapCell::Blocked);

  // A basic string with escapes works too; one leading newline is dropped.
  const Scenario b = load_scenario_string("[field]\nmap = \"\\n@.\\n.#\\n\"\n", "t.toml");
  EXPECT_EQ(b.field.cols, 2);
  EXPECT_EQ(b.field.rows, 2);
  EXPECT_EQ(b.field.at(0, 0), MapCell::Outside);
}

TEST(Scenario, MetricFieldIsStoredCounterClockwise) {
  const Scenario s = load_scenario_string(R"([field]
cell_size = 0.5
# clockwise on purpose
boundary = [[0,0],[0,15],[6,15],[6,6],[20,6],[20,0]]
holes = [[[8,2],[10,2],[10,4],[8,4]]]

[[field.obstacle]]
polygon = [[2,2],[3,5],[4,2]]

[[field.obstacle]]
polygon = [[1,7],[5,7],[5,12],[3,9],[1,12]]  # concave

[robots]
radius = 0.25  # a robot fits in a 0.5 m cell
)",
                                          "metric.toml");
  const FieldSpec& f = s.field;
  EXPECT_FALSE(f.has_map());
  EXPECT_TRUE(f.cells.empty());
  ASSERT_EQ(f.boundary.size(), 6u);
  ASSERT_EQ(f.holes.size(), 1u);
  ASSERT_EQ(f.obstacles.size(), 2u);
  auto area = [](const Polygon& p) {
    double twice = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point& a = p[i];
      const Point& b = p[(i + 1) % p.size()];
      twice += a.x() * b.y() - b.x() * a.y();
    }
    return twice / 2;
  };
  EXPECT_DOUBLE_EQ(area(f.boundary), 20 * 6 + 6 * 9);
  EXPECT_DOUBLE_EQ(area(f.holes[0]), 4);
  EXPECT_DOUBLE_EQ(area(f.obstacles[0]), 3);
  EXPECT_GT(area(f.obstacles[1]), 0);
  // Same vertices as given, reversed.
  EXPECT_EQ(f.boundary.front(), Point(20, 0));
}

TEST(Scenario, LoadsFromAFile) {
  const testing::TestDir dir;
  const std::string path = testing::spit(dir / "scenario.toml", kFull);
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.field.map_starts.size(), 5u);
}

TEST(Scenario, LoadsTheBundledDefaultScenario) {
  const Scenario s =
      load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml");
  EXPECT_EQ(s.name, "paper-12x12");
  EXPECT_EQ(s.field.cols, 12);
  EXPECT_EQ(s.field.rows, 12);
  EXPECT_EQ(std::count(s.field.cells.begin(), s.field.cells.end(), MapCell::Free), 85);
  EXPECT_EQ(s.field.map_starts.size(), 5u);
  EXPECT_EQ(s.robots.count, 3);
}

TEST(Scenario, KnownKeysAreDottedAndComplete) {
  const std::vector<std::string>& keys = known_keys();
  const std::set<std::string> unique(keys.begin(), keys.end());
  EXPECT_EQ(unique.size(), keys.size());
  for (const char* k : {"name",
                        "description",
                        "seed",
                        "field.cell_size",
                        "field.map",
                        "field.map_file",
                        "field.boundary",
                        "field.holes",
                        "field.obstacle.polygon",
                        "field.obstacle.circle.center",
                        "field.obstacle.circle.radius",
                        "field.obstacle.circle.sides",
                        "field.random.obstacles",
                        "field.random.blobs",
                        "field.random.blob_size",
                        "field.random.margin",
                        "field.random.connected",
                        "field.random.cols",
                        "field.random.rows",
                        "field.random.kind",
                        "field.random.rooms.min_size",
                        "field.random.maze.corridor_width",
                        "field.random.warehouse.cross_aisle_width",
                        "field.random.cave.survival",
                        "robots.count",
                        "robots.placement",
                        "robots.starts",
                        "robots.starts_unit",
                        "robots.min_separation",
                        "robots.actions",
                        "robots.radius",
                        "robots.max_speed",
                        "robots.max_accel",
                        "sensing.radius",
                        "sensing.shape",
                        "sensing.occlusion",
                        "sensing.memory",
                        "reward.new_cell",
                        "reward.revisit",
                        "learner.alpha",
                        "learner.gamma",
                        "learner.epsilon",
                        "learner.decay",
                        "learner.episodes",
                        "learner.max_steps",
                        "learner.state",
                        "learner.max_states",
                        "physics.dt",
                        "physics.velocity_iterations",
                        "physics.position_iterations"}) {
    EXPECT_EQ(unique.count(k), 1u) << k;
  }
  // 60 before issue 15; its drive & noise keys (robots.drive, 3 wheel keys, 8 robots.group keys,
  // 7 noise keys) and its failures, communication and metrics keys (7); learner.max_states.
  EXPECT_EQ(keys.size(), 60u + 19u + 7u + 1u);
  // Every key outside an array of tables can be set; none is reported unknown.
  for (const std::string& key : keys) {
    if (key.starts_with("field.")) continue;  // a field override would change the field's form
    try {
      load_scenario_string(kMiniMap, "t.toml", sets({key + "=1"}));
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), Not(HasSubstr("unknown key"))) << key;
    }
  }
}

// ---- errors: unknown keys ----

TEST(ScenarioError, UnknownKeyWithDidYouMean) {
  const std::string msg = load_error(std::string(kMiniMap) + "[learner]\nalpah = 0.1\n");
  EXPECT_THAT(msg, HasSubstr("test.toml:8:1: learner.alpah: unknown key; did you mean "
                             "'learner.alpha'?"));
}

TEST(ScenarioError, UnknownKeyCaseInsensitiveSuggestion) {
  const std::string msg =
      load_error(std::string(kMiniMap) + "[robots]\nmax_speed = 1\nCOUNT = 1\n");
  EXPECT_THAT(msg, HasSubstr("test.toml:9:1: robots.COUNT: unknown key; did you mean "
                             "'robots.count'?"));
}

TEST(ScenarioError, UnknownTableAndMisplacedKey) {
  EXPECT_THAT(load_error(std::string(kMiniMap) + "[robot]\ncount = 1\n"),
              HasSubstr("test.toml:7:2: robot: unknown key; did you mean 'robots'?"));
  EXPECT_THAT(load_error("alpha = 0.5\n" + std::string(kMiniMap)),
              HasSubstr("test.toml:1:1: alpha: unknown key; did you mean 'learner.alpha'?"));
  EXPECT_THAT(
      load_error(std::string(kMiniMap) + "[sensing]\nzoom = 3\n"),
      AllOf(HasSubstr("test.toml:8:1: sensing.zoom: unknown key"), Not(HasSubstr("did you mean"))));
}

TEST(ScenarioError, UnknownKeyInObstacleTable) {
  const std::string msg = load_error(R"([field]
boundary = [[0,0],[10,0],[10,10],[0,10]]
[[field.obstacle]]
polygon = [[1,1],[2,1],[2,2]]
[[field.obstacle]]
polgon = [[1,1],[2,1],[2,2]]
)");
  EXPECT_THAT(msg, HasSubstr("test.toml:6:1: field.obstacle[1].polgon: unknown key; did you mean "
                             "'field.obstacle[1].polygon'?"));
}

TEST(ScenarioError, FirstUnknownKeyInFileOrder) {
  // toml++ iterates by name; the report follows the file.
  const std::string msg = load_error(std::string(kMiniMap) + "[learner]\nzzz = 1\naaa = 2\n");
  EXPECT_THAT(msg, HasSubstr("test.toml:8:1: learner.zzz: unknown key"));
}

// ---- errors: types and ranges ----

TEST(ScenarioError, WrongType) {
  EXPECT_THAT(load_error(std::string(kMiniMap) + "[robots]\nradius = \"big\"\n"),
              HasSubstr("test.toml:8:10: robots.radius: expected a number, got string \"big\""));
  EXPECT_THAT(load_error(std::string(kMiniMap) + "[sensing]\nradius = 2.5\n"),
              HasSubstr("test.toml:8:10: sensing.radius: expected an integer, got float 2.5"));
  EXPECT_THAT(
      load_error(std::string(kMiniMap) + "[sensing]\nocclusion = 1\n"),
      HasSubstr("test.toml:8:13: sensing.occlusion: expected true or false, got integer 1"));
  EXPECT_THAT(load_error("robots = 3\n" + std::string(kMiniMap)),
              HasSubstr("test.toml:1:10: robots: expected a table, got integer 3"));
  EXPECT_THAT(load_error("name = 5\n" + std::string(kMiniMap)),
              HasSubstr("test.toml:1:8: name: expected a string, got integer 5"));
  EXPECT_THAT(load_error("[field]\nmap = 5\n"),
              HasSubstr("test.toml:2:7: field.map: expected a string, got integer 5"));
}

TEST(ScenarioError, OutOfRangeMessageNamesKeyLineAndColumn) {
  EXPECT_THAT(load_error(std::string(kMiniMap) + "[robots]\nradius = -0.3\n"),
              HasSubstr("test.toml:8:10: robots.radius: expected > 0, got -0.3"));
}

struct RangeCase {
  const char* section;
  const char* line;  // "key = value", written at line 8, the value at column 1 + strlen("key = ")
  const char* expected;
};

class ScenarioRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(ScenarioRange, IsRejected) {
  const RangeCase& c = GetParam();
  const std::string line = c.line;
  const int column = static_cast<int>(line.find('=')) + 3;
  std::string text = std::string(kMiniMap) + "[" + c.section + "]\n" + line + "\n";
  if (std::string(c.section).empty()) text = line + "\n" + std::string(kMiniMap);
  const int line_no = std::string(c.section).empty() ? 1 : 8;
  const std::string key = (std::string(c.section).empty() ? "" : std::string(c.section) + ".") +
                          line.substr(0, line.find(' '));
  EXPECT_THAT(load_error(text),
              HasSubstr("test.toml:" + std::to_string(line_no) + ":" + std::to_string(column) +
                        ": " + key + ": expected " + c.expected));
}

INSTANTIATE_TEST_SUITE_P(
    EveryCheckedKey, ScenarioRange,
    ::testing::Values(
        RangeCase{"sensing", "radius = 0", "an integer in [1, 6], got 0"},
        RangeCase{"sensing", "radius = 7", "an integer in [1, 6], got 7"},
        RangeCase{"sensing", "shape = \"circle\"", "\"square\" or \"disc\", got \"circle\""},
        RangeCase{"sensing", "shape = 1", "\"square\" or \"disc\", got integer 1"},
        RangeCase{"sensing", "memory = \"all\"", "\"shared\" or \"none\", got \"all\""},
        RangeCase{"robots", "actions = 6", "4 or 8, got 6"},
        RangeCase{"robots", "count = 0", "an integer in [1, 1024], got 0"},
        RangeCase{"robots", "max_speed = 0", "> 0, got 0"},
        RangeCase{"robots", "max_accel = -1", "> 0, got -1"},
        RangeCase{"learner", "alpha = 0", "in (0, 1], got 0"},
        RangeCase{"learner", "alpha = 1.5", "in (0, 1], got 1.5"},
        RangeCase{"learner", "gamma = 1.0", "in [0, 1), got 1"},
        RangeCase{"learner", "gamma = -0.1", "in [0, 1), got -0.1"},
        RangeCase{"learner", "epsilon = 1.01", "in [0, 1], got 1.01"},
        RangeCase{"learner", "decay = 0", "in (0, 1], got 0"},
        RangeCase{"learner", "episodes = 0", ">= 1, got 0"},
        RangeCase{"learner", "episodes = 3000000000", "at most 2147483647"},
        RangeCase{"learner", "max_steps = 0", ">= 1, got 0"},
        RangeCase{"learner", "max_states = -1", "an integer in [0, 1099511627776], got -1"},
        RangeCase{"learner", "max_states = 1099511627777",
                  "an integer in [0, 1099511627776], got 1099511627777"},
        RangeCase{"learner", "max_states = 3.5e6", "an integer, got float 3500000"},
        RangeCase{"learner", "max_states = \"many\"", "an integer, got string \"many\""},
        RangeCase{
            "learner", "state = \"cell\"",
            "\"observation\", \"location\", \"observation+direction\", \"observation+claimed\" or "
            "\"observation+claimed-incremental\", "
            "got \"cell\""},
        RangeCase{"reward", "new_cell = -1", ">= 0, got -1"},
        RangeCase{"reward", "revisit = -0.5", ">= 0, got -0.5"},
        RangeCase{"physics", "dt = 0", "> 0, got 0"},
        RangeCase{"physics", "velocity_iterations = 0", ">= 1, got 0"},
        RangeCase{"physics", "position_iterations = -2", ">= 1, got -2"},
        RangeCase{"", "seed = -1", ">= 0, got -1"}));

TEST(ScenarioError, CellSizeMustBePositive) {
  EXPECT_THAT(load_error("[field]\ncell_size = 0\nmap = \"\"\"\n.1\n\"\"\"\n"),
              HasSubstr("test.toml:2:13: field.cell_size: expected > 0, got 0"));
}

TEST(ScenarioError, NanAndInfAreRejected) {
  EXPECT_THAT(load_error(std::string(kMiniMap) + "[learner]\nalpha = nan\n"),
              HasSubstr("test.toml:8:9: learner.alpha: expected a finite number, got nan"));
  EXPECT_THAT(load_error(std::string(kMiniMap) + "[physics]\ndt = +inf\n"),
              HasSubstr("test.toml:8:6: physics.dt: expected a finite number, got inf"));
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[1,0],[0,-nan]]\n"),
              HasSubstr("test.toml:2:28: field.boundary[2]: expected a finite number, got nan"));
}

// ---- errors: the map ----

TEST(ScenarioError, RaggedMapNamesTheRowAndItsLine) {
  const std::string msg = load_error(R"(name = "ragged"
[field]
map = """
#####
#1..#
#..#
#####
"""
)");
  EXPECT_THAT(msg, HasSubstr("test.toml:6: field.map: expected every row 5 cells wide (as row 1), "
                             "got row 3 with 4"));
}

TEST(ScenarioError, BadMapCharacterNamesRowColumnAndChar) {
  const std::string msg = load_error(R"([field]
map = """
#####
#1.x#
#####
"""
)");
  EXPECT_THAT(msg, AllOf(HasSubstr("test.toml:4:4: field.map: expected '#' (blocked), '.' (free), "
                                   "'@' (outside) or a start digit 1-9 at row 2, column 4"),
                         HasSubstr("got 'x'")));
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"\n.0.\n\"\"\"\n"),
              AllOf(HasSubstr("test.toml:3:2: field.map:"), HasSubstr("got '0'")));
  // A map that starts on the delimiter line: columns count from after the """.
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"..\n.?\n\"\"\"\n"),
              AllOf(HasSubstr("test.toml:3:2: field.map:"), HasSubstr("got '?'")));
  EXPECT_THAT(load_error("[field]\nmap = \"\"\".!\n..\n\"\"\"\n"),
              AllOf(HasSubstr("test.toml:2:11: field.map:"), HasSubstr("got '!'")));
}

TEST(ScenarioError, DuplicateStartDigit) {
  const std::string msg = load_error(R"([field]
map = """
#####
#1.2#
#.2.#
#####
"""
)");
  EXPECT_THAT(msg, HasSubstr("test.toml:5:3: field.map: row 3, column 3: start digit '2' appears "
                             "twice (first at row 2, column 4)"));
}

TEST(ScenarioError, StartDigitsMustBeContiguous) {
  const std::string msg = load_error(R"([field]
map = """
#####
#1..#
#..3#
#####
"""
)");
  EXPECT_THAT(msg, HasSubstr("test.toml:5:4: field.map: expected start digits numbered 1, 2, 3, "
                             "... without gaps, got '3' without '2'"));
}

TEST(ScenarioError, EmptyMap) {
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"\n\n\"\"\"\n"),
              HasSubstr("test.toml:2:7: field.map: expected a picture of the field"));
}

TEST(ScenarioError, MapAndBoundaryBothOrNeither) {
  EXPECT_THAT(load_error(R"([field]
map = """
.1
"""
boundary = [[0,0],[1,0],[0,1]]
)"),
              HasSubstr("test.toml:5:12: field.boundary: give only one of field.map, "
                        "field.map_file and field.boundary (field.map is at test.toml:2:7)"));
  EXPECT_THAT(load_error("[field]\nmap_file = \"a.map\"\nmap = \".\"\n"),
              HasSubstr("test.toml:3:7: field.map: give only one of field.map, field.map_file "
                        "and field.boundary (field.map_file is at test.toml:2:12)"));
  EXPECT_THAT(load_error("seed = 1\n\n[field]\ncell_size = 1.0\n"),
              HasSubstr("test.toml:3:1: field: expected field.map (an ASCII picture) or "
                        "field.boundary (metres), or field.map_file"));
  EXPECT_THAT(load_error("seed = 1\n"), HasSubstr("test.toml: field: expected field.map"));
}

TEST(ScenarioError, HolesNeedAMetricField) {
  EXPECT_THAT(load_error(std::string(kMiniMap) + "holes = [[[0,0],[1,0],[0,1]]]\n"),
              HasSubstr("test.toml:7:9: field.holes: only allowed with field.boundary"));
}

TEST(ScenarioError, MapFileThatCannotBeRead) {
  const std::string msg = load_error("[field]\nmap_file = \"maps/no-such-room.map\"\n");
  EXPECT_THAT(msg, AllOf(HasSubstr("test.toml:2:12: field.map_file: cannot read the MovingAI map "
                                   "\"maps/no-such-room.map\" (looked for maps/no-such-room.map): "
                                   "no such file"),
                         Not(HasSubstr("unknown key"))));
}

// ---- errors: polygons ----

TEST(ScenarioError, SelfIntersectingPolygon) {
  const std::string msg = load_error(R"([field]
boundary = [[0,0],[10,0],[10,10],[0,10]]

[[field.obstacle]]
polygon = [[1,1],[2,1],[2,2]]

[[field.obstacle]]
polygon = [[3,3],[5,5],[5,3],[3,5]]
)");
  EXPECT_THAT(msg, AllOf(HasSubstr("test.toml:8:11: field.obstacle[1].polygon: expected a simple "
                                   "polygon"),
                         HasSubstr("got edge 0-1 meeting edge 2-3")));
  // A boundary folding back on itself.
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[4,0],[2,0],[2,3]]\n"),
              HasSubstr("test.toml:2:12: field.boundary: expected a simple polygon"));
}

TEST(ScenarioError, DegeneratePolygon) {
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[1,1],[2,2]]\n"),
              HasSubstr("test.toml:2:12: field.boundary: expected a polygon with non-zero area, "
                        "got all vertices on one line"));
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[1,1]]\n"),
              HasSubstr("test.toml:2:12: field.boundary: expected at least 3 vertices, got 2"));
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[1,0],[1,1],[1,0]]\n"),
              HasSubstr("test.toml:2:31: field.boundary[3]: vertex 3 repeats vertex 1"));
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[1,0,2],[1,1]]\n"),
              HasSubstr("test.toml:2:19: field.boundary[1]: expected a pair [x, y] of numbers, "
                        "got array"));
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[1,\"a\"],[1,1]]\n"),
              HasSubstr("test.toml:2:22: field.boundary[1]: expected a number, got string \"a\""));
}

TEST(ScenarioError, HoleOrObstacleOutsideBoundary) {
  EXPECT_THAT(
      load_error(R"([field]
boundary = [[0,0],[10,0],[10,10],[0,10]]
holes = [[[1,1],[2,1],[2,2]], [[8,8],[12,8],[12,9]]]
)"),
      HasSubstr("test.toml:3:31: field.holes[1]: expected a polygon inside field.boundary"));
  // Concave boundary: every vertex of the obstacle is inside, an edge is not.
  EXPECT_THAT(load_error(R"([field]
boundary = [[0,0],[10,0],[10,10],[6,10],[6,4],[4,4],[4,10],[0,10]]
[[field.obstacle]]
polygon = [[2,8],[8,8],[8,9],[2,9]]
)"),
              HasSubstr("test.toml:4:11: field.obstacle[0].polygon: expected a polygon inside "
                        "field.boundary"));
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[10,0],[0,10]]\n[[field.obstacle]]\nx = 1\n"),
              HasSubstr("test.toml:4:1: field.obstacle[0].x: unknown key"));
  EXPECT_THAT(load_error("[field]\nboundary = [[0,0],[10,0],[0,10]]\n[field.obstacle]\n"
                         "polygon = [[1,1],[2,1],[1,2]]\n"),
              HasSubstr("test.toml:3:1: field.obstacle: expected an array of tables "
                        "([[field.obstacle]]), got table"));
}

// ---- errors: robots ----

TEST(ScenarioError, TooManyRobots) {
  const std::string msg = load_error(R"([field]
map = """
#1.2.3#
"""
[robots]
count = 5
)");
  EXPECT_THAT(msg, HasSubstr("test.toml:6:9: robots.count: expected at most 3 (start digits in "
                             "field.map), got 5"));
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"\n#..#\n\"\"\"\n[robots]\ncount = 3\n"),
              HasSubstr("test.toml:6:9: robots.count: expected at most 2 (free cells in "
                        "field.map), got 3"));
  EXPECT_THAT(load_error("[field]\nmap = \"\"\"\n###\n\"\"\"\n"),
              HasSubstr("test.toml:2:7: robots.count: expected at most 0 (free cells"));
}

// ---- circles, robot size ----

TEST(Scenario, CircleObstacleIsARegularPolygon) {
  const Scenario s = load_scenario_string(R"([field]
boundary = [[0,0],[10,0],[10,10],[0,10]]
[[field.obstacle]]
circle = {center = [5, 5], radius = 2}
[[field.obstacle]]
circle = {center = [2, 2], radius = 1, sides = 6}
)",
                                          "c.toml");
  ASSERT_EQ(s.field.obstacles.size(), 2u);
  const Polygon& c = s.field.obstacles[0];
  ASSERT_EQ(c.size(), static_cast<std::size_t>(limits::kCircleSides));
  for (const Point& p : c) EXPECT_NEAR((p - Point(5, 5)).norm(), 2.0, 1e-12);
  EXPECT_NEAR(c[0].x(), 7.0, 1e-12);  // first vertex at angle 0
  EXPECT_EQ(s.field.obstacles[1].size(), 6u);
}

TEST(ScenarioError, CircleObstacles) {
  const std::string field =
      "[field]\nboundary = [[0,0],[10,0],[10,10],[0,10]]\n[[field.obstacle]]\n";
  EXPECT_THAT(load_error(field + "circle = {center = [9, 5], radius = 2}\n"),
              HasSubstr("test.toml:4:10: field.obstacle[0].circle: expected a polygon inside "
                        "field.boundary"));
  EXPECT_THAT(load_error(field + "circle = {center = [5, 5], radius = 0}\n"),
              HasSubstr("test.toml:4:37: field.obstacle[0].circle.radius: expected > 0, got 0"));
  EXPECT_THAT(load_error(field + "circle = {center = [5, 5]}\n"),
              HasSubstr("test.toml:4:10: field.obstacle[0].circle.radius: expected a radius"));
  EXPECT_THAT(load_error(field + "circle = {center = 5, radius = 1}\n"),
              HasSubstr("test.toml:4:20: field.obstacle[0].circle.center: expected a pair [x, y] "
                        "of numbers, got integer 5"));
  EXPECT_THAT(load_error(field + "circle = {center = [5, 5], radius = 1, sides = 2}\n"),
              HasSubstr("field.obstacle[0].circle.sides: expected an integer in [3, 1024], got 2"));
  EXPECT_THAT(load_error(field + "circle = {center = [5, 5], radius = 1, side = 8}\n"),
              HasSubstr("test.toml:4:40: field.obstacle[0].circle.side: unknown key; did you mean "
                        "'field.obstacle[0].circle.sides'?"));
  EXPECT_THAT(
      load_error(field + "circle = {center = [5, 5], radius = 1}\npolygon = [[1,1],[2,1],[1,2]]\n"),
      HasSubstr("test.toml:4:10: field.obstacle[0].circle: give either a polygon or a "
                "circle, not both"));
  EXPECT_THAT(load_error(field + "circle = 3\n"),
              HasSubstr("test.toml:4:10: field.obstacle[0].circle: expected a table {center = [x, "
                        "y], radius = r}, got integer 3"));
  // A tiny radius gives repeated vertices: a degenerate polygon.
  EXPECT_THAT(load_error(field + "circle = {center = [5, 5], radius = 1e-300}\n"),
              HasSubstr("field.obstacle[0].circle"));
}

TEST(ScenarioError, RobotLargerThanACell) {
  EXPECT_THAT(load_error(std::string(kMiniMap) + "[robots]\nradius = 0.6\n"),
              HasSubstr("test.toml:8:10: robots.radius: expected a robot no larger than a cell: "
                        "robots.radius at most field.cell_size / 2 (0.5 m), got radius 0.6 m"));
  EXPECT_THAT(load_error("[field]\ncell_size = 0.5\nboundary = [[0,0],[4,0],[0,4]]\n"),
              HasSubstr("test.toml:2:13: field.cell_size: expected a robot no larger than a cell: "
                        "robots.radius at most field.cell_size / 2 (0.25 m), got radius 0.3 m"));
  // Exactly half a cell fits.
  EXPECT_NO_THROW(load_scenario_string(std::string(kMiniMap) + "[robots]\nradius = 0.5\n", "t"));
}

TEST(ScenarioError, ZeroFreeCellsInAMetricFieldIsFoundByStartCells) {
  // (Map fields: ScenarioError.TooManyRobots.) A metric field too narrow for any robot loads; the
  // grid of robots' starts (discretizer::start_cells) reports it; see tests/discretizer.
  EXPECT_NO_THROW(load_scenario_string("[field]\nboundary = [[0,0],[3,0],[3,0.4],[0,0.4]]\n", "t"));
}

// ---- errors: files and syntax ----

TEST(ScenarioError, TomlSyntaxError) {
  const std::string msg = load_error("name = \"x\"\nseed = = 3\n");
  EXPECT_THAT(msg, HasSubstr("test.toml:2:8: invalid TOML:"));
}

TEST(ScenarioError, MissingFile) {
  try {
    load_scenario("/nonexistent/dir/missing.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/missing.toml: cannot read the scenario: no "
                                    "such file"));
  }
}

// ---- overrides ----

TEST(Override, ParseSplitsAtTheFirstEquals) {
  const Override o = parse_override("name=a=b");
  EXPECT_EQ(o.key, "name");
  EXPECT_EQ(o.value, "a=b");
  const Override p = parse_override(" learner.alpha = 0.1 ");
  EXPECT_EQ(p.key, "learner.alpha");
  EXPECT_EQ(p.value, "0.1");
  EXPECT_THROW(parse_override("learner.alpha"), InputError);
  EXPECT_THROW(parse_override("=3"), InputError);
  try {
    parse_override("learner.alpha");
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set learner.alpha: expected KEY=VALUE"));
  }
}

TEST(Override, AppliedBeforeValidation) {
  const Scenario s = load_scenario_string(
      std::string(kMiniMap) + "[learner]\nalpha = 0.5\n", "t.toml",
      sets({"learner.alpha=0.1", "sensing.shape=disc", "physics.dt=0.005", "name=renamed",
            "sensing.occlusion=true", "learner.episodes=7", "description=two words"}));
  EXPECT_DOUBLE_EQ(s.learner.alpha, 0.1);
  EXPECT_EQ(s.sensing.shape, SensingShape::Disc);  // a bare word is a string
  EXPECT_DOUBLE_EQ(s.physics.dt, 0.005);           // the [physics] table is created
  EXPECT_EQ(s.name, "renamed");
  EXPECT_TRUE(s.sensing.occlusion);
  EXPECT_EQ(s.learner.episodes, 7);
  EXPECT_EQ(s.description, "two words");
}

TEST(Override, CanReplaceTheField) {
  const Scenario s = load_scenario_string("[field]\nboundary = [[0,0],[1,0],[0,1]]\n", "t.toml",
                                          sets({"field.boundary=[[0,0],[0,4],[4,4],[4,0]]",
                                                "field.obstacle=[{polygon=[[1,1],[2,1],[2,2]]}]"}));
  EXPECT_EQ(s.field.boundary.size(), 4u);
  EXPECT_EQ(s.field.obstacles.size(), 1u);
}

TEST(Override, UnknownKey) {
  EXPECT_THAT(load_error(kMiniMap, sets({"learner.alpah=0.1"})),
              HasSubstr("--set learner.alpah=0.1: learner.alpah: unknown key; did you mean "
                        "'learner.alpha'?"));
  EXPECT_THAT(load_error(kMiniMap, sets({"lerner.alpha=0.1"})),
              HasSubstr("--set lerner.alpha=0.1: lerner: unknown key; did you mean 'learner'?"));
  EXPECT_THAT(load_error(kMiniMap, sets({"learner.alpha.x=0.1"})),
              HasSubstr("--set learner.alpha.x=0.1: learner.alpha: is a value, not a table"));
  EXPECT_THAT(load_error(kMiniMap, sets({"field.obstacle.polygon=[]"})),
              HasSubstr("field.obstacle: cannot set a key inside an array of tables"));
}

TEST(Override, BadValueNamesTheOverride) {
  EXPECT_THAT(load_error(kMiniMap, sets({"learner.alpha=abc"})),
              HasSubstr("--set learner.alpha=abc: learner.alpha: expected a number, got string "
                        "\"abc\""));
  EXPECT_THAT(load_error(kMiniMap, sets({"learner.alpha=2"})),
              HasSubstr("--set learner.alpha=2: learner.alpha: expected in (0, 1], got 2"));
  EXPECT_THAT(load_error(kMiniMap, sets({"robots.count=9"})),
              HasSubstr("--set robots.count=9: robots.count: expected at most 1"));
  EXPECT_THAT(load_error(kMiniMap, sets({"robots={cont=1}"})),
              HasSubstr("robots.cont: unknown key; did you mean 'robots.count'?"));
  // An override's map is checked too; its rows have no file line.
  EXPECT_THAT(load_error(kMiniMap, sets({"field.map=\"..\\n.\""})),
              HasSubstr("--set field.map=\"..\\n.\": field.map: expected every row 2 cells wide"));
}

TEST(Override, IntoAValueThatIsNotATable) {
  EXPECT_THAT(load_error("robots = 2\n" + std::string(kMiniMap), sets({"robots.count=1"})),
              HasSubstr("test.toml:1:10: robots: expected a table, got integer 2"));
}

}  // namespace
}  // namespace fieldcov::core
