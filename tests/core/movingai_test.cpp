#include "core/movingai.h"

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/scenario.h"
#include "support/tmpdir.h"

namespace fieldcov::core {
namespace {

using ::testing::HasSubstr;

std::string parse_error(const std::string& text) {
  try {
    parse_movingai(text, "room.map");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return "";
}

constexpr const char* kRoom =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    ".GS@\n"
    "TW.O\n"
    "....\n";

TEST(MovingAi, ParsesEverySymbol) {
  const MovingAiMap m = parse_movingai(kRoom, "room.map");
  EXPECT_EQ(m.cols, 4);
  EXPECT_EQ(m.rows, 3);
  auto at = [&](int c, int r) { return m.cells[static_cast<std::size_t>(r) * 4 + c]; };
  // '.', 'G' and 'S' (swamp) are passable.
  EXPECT_EQ(at(0, 0), MapCell::Free);
  EXPECT_EQ(at(1, 0), MapCell::Free);
  EXPECT_EQ(at(2, 0), MapCell::Free);
  // '@' and 'O' are out of bounds; trees 'T' and water 'W' are obstacles in the field.
  EXPECT_EQ(at(3, 0), MapCell::Outside);
  EXPECT_EQ(at(3, 1), MapCell::Outside);
  EXPECT_EQ(at(0, 1), MapCell::Blocked);
  EXPECT_EQ(at(1, 1), MapCell::Blocked);
  EXPECT_EQ(at(2, 1), MapCell::Free);
  EXPECT_EQ(at(0, 2), MapCell::Free);
}

TEST(MovingAi, ToleratesCrlfTrailingBlanksAndTrailingEmptyLines) {
  const MovingAiMap m = parse_movingai(
      "type octile\r\nheight 2  \r\nwidth 3\t\r\nmap\r\n.@.  \r\nTT.\r\n\r\n\n", "crlf.map");
  EXPECT_EQ(m.cols, 3);
  EXPECT_EQ(m.rows, 2);
  EXPECT_EQ(m.cells[1], MapCell::Outside);
  EXPECT_EQ(m.cells[3], MapCell::Blocked);
  // No line end after the last row, and width before height.
  const MovingAiMap n = parse_movingai("type octile\nwidth 2\nheight 1\nmap\n.T", "n.map");
  EXPECT_EQ(n.cols, 2);
  EXPECT_EQ(n.rows, 1);
}

TEST(MovingAi, WrongHeaderIsAnError) {
  EXPECT_THAT(parse_error("typo octile\nheight 1\nwidth 1\nmap\n.\n"),
              HasSubstr("room.map:1:1: type: expected a MovingAI header starting with \"type "
                        "octile\", got \"typo octile\""));
  EXPECT_THAT(parse_error("type grid\nheight 1\nwidth 1\nmap\n.\n"),
              HasSubstr("room.map:1:6: type: expected \"octile\", got \"grid\""));
  EXPECT_THAT(parse_error(""), HasSubstr("room.map:1:1: type: expected a MovingAI header"));
  EXPECT_THAT(parse_error("type octile\nwidth 1\nmap\n.\n"),
              HasSubstr("room.map:3:1: height: expected \"height H\", got \"map\""));
  EXPECT_THAT(parse_error("type octile\nheight 1\nheight 1\nmap\n.\n"),
              HasSubstr("room.map:3:1: width: expected \"width W\", got \"height 1\""));
  EXPECT_THAT(parse_error("type octile\nheight 1\nwidth 1\n.\n"),
              HasSubstr("room.map:4:1: map: expected the line \"map\" after the sizes, got \".\""));
  EXPECT_THAT(parse_error("type octile\nheight 1\nwidth 1\n"),
              HasSubstr("room.map:4:1: map: expected the line \"map\" after the sizes, got an "
                        "empty line"));
}

TEST(MovingAi, SizesMustBePositiveIntegersWithinTheLimit) {
  EXPECT_THAT(parse_error("type octile\nheight x\nwidth 1\nmap\n.\n"),
              HasSubstr("room.map:2:8: height: expected an integer in [1, 4096], got \"x\""));
  EXPECT_THAT(parse_error("type octile\nheight 1\nwidth 1.5\nmap\n.\n"),
              HasSubstr("room.map:3:7: width: expected an integer in [1, 4096], got \"1.5\""));
  EXPECT_THAT(parse_error("type octile\nheight 0\nwidth 1\nmap\n"),
              HasSubstr("height: expected an integer in [1, 4096], got \"0\""));
  EXPECT_THAT(parse_error("type octile\nheight -3\nwidth 1\nmap\n"),
              HasSubstr("height: expected an integer in [1, 4096], got \"-3\""));
  EXPECT_THAT(parse_error("type octile\nheight\nwidth 1\nmap\n"),
              HasSubstr("room.map:2:7: height: expected an integer in [1, 4096], got nothing"));
  // 10^4 x 10^4 is refused from the header, before any row is read.
  EXPECT_THAT(parse_error("type octile\nheight 10000\nwidth 10000\nmap\n"),
              HasSubstr("room.map:2:8: height: expected an integer in [1, 4096], got \"10000\""));
  EXPECT_THAT(parse_error("type octile\nheight 99999999999999999999999\nwidth 1\nmap\n"),
              HasSubstr("height: expected an integer in [1, 4096]"));
}

TEST(MovingAi, RowsOfTheWrongLengthOrCount) {
  EXPECT_THAT(parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
              HasSubstr("room.map:6:3: map: expected rows of 3 characters (width 3), got row 2 "
                        "with 2 characters"));
  EXPECT_THAT(parse_error("type octile\nheight 2\nwidth 3\nmap\n....\n...\n"),
              HasSubstr("room.map:5:4: map: expected rows of 3 characters (width 3), got row 1 "
                        "with 4 characters"));
  EXPECT_THAT(parse_error("type octile\nheight 3\nwidth 3\nmap\n...\n...\n"),
              HasSubstr("room.map:7:1: map: expected 3 rows (height 3), got the end of the file "
                        "after 2 rows"));
  EXPECT_THAT(parse_error("type octile\nheight 1\nwidth 3\nmap\n...\n...\n"),
              HasSubstr("room.map:6:1: map: expected only 1 rows (height 1) and blank lines after "
                        "them, got more: \"...\""));
  // An empty line inside the map is a row of the wrong length.
  EXPECT_THAT(parse_error("type octile\nheight 2\nwidth 3\nmap\n\n...\n"),
              HasSubstr("room.map:5:1: map: expected rows of 3 characters (width 3), got row 1 "
                        "with 0 characters"));
}

TEST(MovingAi, UnknownCharacterNamesRowColumnAndChar) {
  EXPECT_THAT(parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n.#.\n"),
              HasSubstr("room.map:6:2: map: expected '.', 'G', 'S' (passable), 'T', 'W' "
                        "(obstacle) or '@', 'O' (out of bounds) at row 2, column 2, got '#'"));
  EXPECT_THAT(parse_error("type octile\nheight 1\nwidth 2\nmap\n.\x01\n"),
              HasSubstr("room.map:5:2: map: expected"));
  EXPECT_THAT(parse_error("type octile\nheight 1\nwidth 2\nmap\n.\x01\n"),
              HasSubstr("got byte 0x01"));
}

TEST(MovingAi, LooksLikeMovingAi) {
  EXPECT_TRUE(looks_like_movingai(kRoom));
  EXPECT_TRUE(looks_like_movingai("type octile"));
  EXPECT_FALSE(looks_like_movingai("type = \"x\"\n"));
  EXPECT_FALSE(looks_like_movingai("[field]\n"));
  EXPECT_FALSE(looks_like_movingai(""));
}

// ---- .map files as scenarios and as field.map_file ----

TEST(MovingAiScenario, BareMapFileIsAScenarioWithDefaults) {
  const testing::TestDir dir;
  const std::string path = testing::spit(dir / "room-4-3.map", kRoom);
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.name, "room-4-3");
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.field.map_file, path);
  EXPECT_TRUE(s.field.has_map());
  EXPECT_EQ(s.field.cols, 4);
  EXPECT_EQ(s.field.rows, 3);
  EXPECT_TRUE(s.field.map_starts.empty());
  EXPECT_EQ(s.robots.count, 1);
  EXPECT_EQ(s.robots.placement, Placement::Random);  // MovingAI maps have no starts
  EXPECT_EQ(s.learner.alpha, Scenario{}.learner.alpha);
}

TEST(MovingAiScenario, OverridesApplyToAMapScenario) {
  const testing::TestDir dir;
  const std::string path = testing::spit(dir / "room.map", kRoom);
  const Scenario s = load_scenario(
      path, {parse_override("robots.count=3"), parse_override("learner.alpha=0.5"),
             parse_override("robots.min_separation=2"), parse_override("field.cell_size=2")});
  EXPECT_EQ(s.robots.count, 3);
  EXPECT_EQ(s.robots.min_separation, 2);
  EXPECT_DOUBLE_EQ(s.learner.alpha, 0.5);
  EXPECT_DOUBLE_EQ(s.field.cell_size, 2.0);
  // Too many robots for the 8 free cells names the override.
  try {
    load_scenario(path, {parse_override("robots.count=9")});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set robots.count=9: robots.count: expected at most 8 (free "
                                    "cells in field.map_file), got 9"));
  }
  // The field itself cannot be replaced.
  try {
    load_scenario(path, {parse_override("field.map=\"..\"")});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("field.map: the field is the MovingAI map"));
  }
  // Unknown keys are still unknown.
  try {
    load_scenario(path, {parse_override("robots.cont=2")});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("robots.cont: unknown key; did you mean 'robots.count'?"));
  }
}

TEST(MovingAiScenario, MapTextInMemoryIsDetected) {
  const Scenario s = load_scenario_string(kRoom, "mem.map");
  EXPECT_EQ(s.name, "mem");
  EXPECT_EQ(s.field.cols, 4);
}

TEST(MovingAiScenario, ErrorInAMapFileNamesTheMapFileAndLine) {
  const testing::TestDir dir;
  const std::string path =
      testing::spit(dir / "bad.map", "type octile\nheight 1\nwidth 2\nmap\n.X\n");
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":5:2: map: expected"));
  }
  // A .map with a TOML inside is a MovingAI error, not a TOML one.
  const std::string toml = testing::spit(dir / "toml.map", "[field]\nmap = \".\"\n");
  try {
    load_scenario(toml);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(toml + ":1:1: type: expected a MovingAI header"));
  }
}

TEST(MovingAiScenario, MapFileIsRelativeToTheScenarioFolder) {
  const testing::TestDir dir;
  testing::spit(dir / "maps/room.map", kRoom);
  const std::string scenario =
      testing::spit(dir / "studies/../room.toml",
                    "[field]\nmap_file = \"maps/room.map\"\ncell_size = 0.5\n"
                    "[robots]\ncount = 2\nradius = 0.25\n");
  const Scenario s = load_scenario(scenario);
  EXPECT_EQ(s.field.cols, 4);
  EXPECT_EQ(s.field.rows, 3);
  EXPECT_DOUBLE_EQ(s.field.cell_size, 0.5);
  EXPECT_EQ(s.robots.count, 2);
  EXPECT_EQ(std::filesystem::path(s.field.map_file).lexically_normal(),
            (dir.path() / "maps" / "room.map").lexically_normal());
  EXPECT_EQ(s.name, "room");

  // An error inside the map names the .map file.
  testing::spit(dir / "maps/bad.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.\n");
  const std::string bad = testing::spit(dir / "bad.toml", "[field]\nmap_file = \"maps/bad.map\"\n");
  try {
    load_scenario(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.map:6:2: map: expected rows of 2 characters"));
  }
  // map_file with holes is refused; map_file must be a string.
  const std::string holes = testing::spit(
      dir / "holes.toml", "[field]\nmap_file = \"maps/room.map\"\nholes = [[[0,0],[1,0],[0,1]]]\n");
  EXPECT_THROW(load_scenario(holes), InputError);
  const std::string number = testing::spit(dir / "number.toml", "[field]\nmap_file = 3\n");
  try {
    load_scenario(number);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(":2:12: field.map_file: expected a string, got integer 3"));
  }
}

TEST(MovingAiScenario, TooLargeFileIsRefused) {
  const testing::TestDir dir;
  const std::string path =
      testing::spit(dir / "huge.map", "type octile\nheight 1\nwidth 1\nmap\n" +
                                          std::string(limits::kMaxFileBytes + 10, '.'));
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot read the scenario: larger than 16 MiB"));
  }
}

}  // namespace
}  // namespace fieldcov::core
