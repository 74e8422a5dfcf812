// The drive and noise keys of a scenario (issue 15): robots.drive and the wheel keys,
// [[robots.group]] (mixed fleets), [noise]: defaults, values read, the groups' inheritance and
// counts, and an InputError naming file, line, column and key for each class of bad value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/scenario.h"

namespace fieldcov::core {
namespace {

using ::testing::HasSubstr;

std::string load_error(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    load_scenario_string(text, "test.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return "";
}

// Seven lines: a 3 x 2 free field with three start digits (line 8 is the first after it).
constexpr const char* kMap = R"([field]
map = """
#####
#123#
#...#
#####
"""
)";

Scenario load(const std::string& extra) { return load_scenario_string(kMap + extra, "test.toml"); }

TEST(ScenarioDrive, DefaultsAreTodaysHolonomicRobotsWithoutNoise) {
  const Scenario s = load("");
  EXPECT_EQ(s.robots.drive, Drive::Holonomic);
  EXPECT_TRUE(s.robots.groups.empty());
  EXPECT_TRUE(s.robots.uniform_holonomic());
  EXPECT_FALSE(s.noise.any());
  const RobotModel m = s.robots.model(0);
  EXPECT_EQ(m.drive, Drive::Holonomic);
  EXPECT_EQ(m.radius, s.robots.radius);
  EXPECT_EQ(m.max_speed, s.robots.max_speed);
  // Derived wheel values: twice the radius, the robot's speed and acceleration.
  EXPECT_DOUBLE_EQ(m.wheel_base, 2.0 * s.robots.radius);
  EXPECT_EQ(m.max_wheel_speed, s.robots.max_speed);
  EXPECT_EQ(m.max_wheel_accel, s.robots.max_accel);
  // An empty [noise] section is no noise.
  EXPECT_FALSE(load("[noise]\n[noise.actuation]\nvelocity = 0\n").noise.any());
}

TEST(ScenarioDrive, DriveAndWheelKeysAreRead) {
  const Scenario s = load(
      "[robots]\ndrive = \"differential\"\nwheel_base = 0.4\nmax_wheel_speed = 0.7\n"
      "max_wheel_accel = 1.5\n");
  EXPECT_EQ(s.robots.drive, Drive::Differential);
  EXPECT_FALSE(s.robots.uniform_holonomic());
  const RobotModel m = s.robots.model(2);
  EXPECT_EQ(m.drive, Drive::Differential);
  EXPECT_EQ(m.wheel_base, 0.4);
  EXPECT_EQ(m.max_wheel_speed, 0.7);
  EXPECT_EQ(m.max_wheel_accel, 1.5);
  // --set reaches them too.
  const Scenario o =
      load_scenario_string(kMap, "test.toml", {{"robots.drive", "differential", ""}});
  EXPECT_EQ(o.robots.drive, Drive::Differential);
}

TEST(ScenarioDrive, GroupsInheritFromRobotsAndMapRobotsInOrder) {
  const Scenario s = load(
      "[robots]\nmax_speed = 1.5\nradius = 0.2\n"
      "[[robots.group]]\ncount = 2\n"
      "[[robots.group]]\ncount = 1\ndrive = \"differential\"\nradius = 0.4\nmax_wheel_speed = "
      "0.5\n");
  ASSERT_EQ(s.robots.groups.size(), 2u);
  EXPECT_EQ(s.robots.count, 3);
  EXPECT_EQ(s.robots.radius, 0.4);  // the largest group's: the raster's
  const RobotModel a = s.robots.model(0);
  const RobotModel b = s.robots.model(1);
  const RobotModel c = s.robots.model(2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.radius, 0.2);
  EXPECT_EQ(a.max_speed, 1.5);
  EXPECT_EQ(a.drive, Drive::Holonomic);
  EXPECT_EQ(c.drive, Drive::Differential);
  EXPECT_EQ(c.radius, 0.4);
  EXPECT_EQ(c.max_speed, 1.5);
  EXPECT_DOUBLE_EQ(c.wheel_base, 0.8);
  EXPECT_EQ(c.max_wheel_speed, 0.5);
  // Beyond the groups: the last group's model.
  EXPECT_EQ(s.robots.model(7), c);
}

TEST(ScenarioDrive, GroupsSetTheCountWhenNothingElseDoes) {
  const Scenario s = load_scenario_string(
      "[field]\nmap = \"\"\"\n#######\n#.....#\n#.....#\n#######\n\"\"\"\n"
      "[[robots.group]]\ncount = 2\n[[robots.group]]\ncount = 3\n",
      "test.toml");
  EXPECT_EQ(s.robots.count, 5);
  EXPECT_EQ(s.robots.placement, Placement::Random);
}

TEST(ScenarioDrive, NoiseKeysAreRead) {
  const Scenario s = load(
      "[noise.actuation]\nvelocity = 0.1\nslip = 0.05\n"
      "[noise.sensing]\nmissed_obstacle = 0.01\nphantom_obstacle = 0.02\nstale_coverage = 0.03\n"
      "[noise.localisation]\ndrift = 0.05\ncorrection_rate = 0.5\n");
  EXPECT_TRUE(s.noise.any());
  EXPECT_EQ(s.noise.actuation.velocity, 0.1);
  EXPECT_EQ(s.noise.actuation.slip, 0.05);
  EXPECT_EQ(s.noise.sensing.missed_obstacle, 0.01);
  EXPECT_EQ(s.noise.sensing.phantom_obstacle, 0.02);
  EXPECT_EQ(s.noise.sensing.stale_coverage, 0.03);
  EXPECT_EQ(s.noise.localisation.drift, 0.05);
  EXPECT_EQ(s.noise.localisation.correction_rate, 0.5);
  EXPECT_TRUE(load("[noise.sensing]\nstale_coverage = 1\n").noise.sensing.any());
  EXPECT_FALSE(load("[noise.sensing]\nstale_coverage = 1\n").noise.actuation.any());
}

// ---- bad values: file:line:column: key: expected ..., got ... ----

TEST(ScenarioDriveError, UnknownDrive) {
  EXPECT_THAT(load_error(std::string(kMap) + "[robots]\ndrive = \"tracked\"\n"),
              HasSubstr("test.toml:9:9: robots.drive: expected \"holonomic\" or \"differential\", "
                        "got \"tracked\""));
  EXPECT_THAT(load_error(std::string(kMap) + "[robots]\ndrive = \"diferential\"\n"),
              HasSubstr("did you mean 'differential'?"));
  EXPECT_THAT(load_error(std::string(kMap) + "[robots]\ndrive = 2\n"),
              HasSubstr("test.toml:9:9: robots.drive:"));
}

TEST(ScenarioDriveError, NegativeOrZeroWheelValues) {
  EXPECT_THAT(load_error(std::string(kMap) + "[robots]\nwheel_base = -0.5\n"),
              HasSubstr("test.toml:9:14: robots.wheel_base: expected > 0, got -0.5"));
  EXPECT_THAT(load_error(std::string(kMap) + "[robots]\nmax_wheel_speed = 0\n"),
              HasSubstr("test.toml:9:19: robots.max_wheel_speed: expected > 0, got 0"));
  EXPECT_THAT(load_error(std::string(kMap) + "[robots]\nmax_wheel_accel = \"fast\"\n"),
              HasSubstr("test.toml:9:19: robots.max_wheel_accel: expected a number"));
}

TEST(ScenarioDriveError, GroupCountsThatDoNotAddUp) {
  // The map's three digits fix the count.
  EXPECT_THAT(
      load_error(std::string(kMap) + "[[robots.group]]\ncount = 2\n[[robots.group]]\ncount = 2\n"),
      HasSubstr("test.toml:8:1: robots.group: expected group counts adding up to robots.count "
                "(3), got 4"));
  // robots.count fixes it too.
  EXPECT_THAT(
      load_error(std::string(kMap) + "[robots]\ncount = 2\n[[robots.group]]\ncount = 3\n"),
      HasSubstr("robots.group: expected group counts adding up to robots.count (2), got 3"));
  // A group needs its count, at least 1.
  EXPECT_THAT(load_error(std::string(kMap) + "[[robots.group]]\nradius = 0.2\n"),
              HasSubstr("test.toml:8:1: robots.group[0].count: expected a robot count, got none"));
  EXPECT_THAT(load_error(std::string(kMap) + "[[robots.group]]\ncount = 0\n"),
              HasSubstr("test.toml:9:9: robots.group[0].count: expected an integer in [1, 1024], "
                        "got 0"));
}

TEST(ScenarioDriveError, BadGroupValues) {
  EXPECT_THAT(load_error(std::string(kMap) + "[[robots.group]]\ncount = 3\nradius = 0.6\n"),
              HasSubstr("test.toml:10:10: robots.group[0].radius: expected a robot no larger "
                        "than a cell: at most field.cell_size / 2 (0.5 m), got radius 0.6 m"));
  EXPECT_THAT(load_error(std::string(kMap) + "[[robots.group]]\ncount = 3\nwheel_base = -1\n"),
              HasSubstr("test.toml:10:14: robots.group[0].wheel_base: expected > 0, got -1"));
  EXPECT_THAT(load_error(std::string(kMap) + "[[robots.group]]\ncount = 3\ndrive = \"legs\"\n"),
              HasSubstr("test.toml:10:9: robots.group[0].drive: expected \"holonomic\" or "
                        "\"differential\", got \"legs\""));
  EXPECT_THAT(load_error(std::string(kMap) + "[[robots.group]]\ncount = 3\nspeed = 1\n"),
              HasSubstr("test.toml:10:1: robots.group[0].speed: unknown key"));
  EXPECT_THAT(load_error(std::string(kMap) + "[robots]\ngroup = 3\n"),
              HasSubstr("test.toml:9:9: robots.group: expected one or more [[robots.group]] "
                        "tables, got integer 3"));
}

TEST(ScenarioDriveError, NoiseOutOfRange) {
  EXPECT_THAT(load_error(std::string(kMap) + "[noise.sensing]\nphantom_obstacle = 1.5\n"),
              HasSubstr("test.toml:9:20: noise.sensing.phantom_obstacle: expected in [0, 1], got "
                        "1.5"));
  EXPECT_THAT(load_error(std::string(kMap) + "[noise.sensing]\nmissed_obstacle = -0.1\n"),
              HasSubstr("test.toml:9:19: noise.sensing.missed_obstacle: expected in [0, 1], got "
                        "-0.1"));
  EXPECT_THAT(load_error(std::string(kMap) + "[noise.actuation]\nslip = 1\n"),
              HasSubstr("test.toml:9:8: noise.actuation.slip: expected in [0, 1), got 1"));
  EXPECT_THAT(load_error(std::string(kMap) + "[noise.actuation]\nvelocity = nan\n"),
              HasSubstr("test.toml:9:12: noise.actuation.velocity: expected a finite number"));
  EXPECT_THAT(load_error(std::string(kMap) + "[noise.localisation]\ndrift = -1\n"),
              HasSubstr("test.toml:9:9: noise.localisation.drift: expected in [0, 10], got -1"));
  EXPECT_THAT(load_error(std::string(kMap) + "[noise.localisation]\ncorrection_rate = inf\n"),
              HasSubstr("noise.localisation.correction_rate: expected a finite number"));
  EXPECT_THAT(load_error(std::string(kMap) + "[noise]\nactuation = 0.1\n"),
              HasSubstr("test.toml:9:13: noise.actuation: expected a table, got float 0.1"));
  EXPECT_THAT(load_error(std::string(kMap) + "[noise.localization]\ndrift = 0.1\n"),
              HasSubstr("noise.localization: unknown key; did you mean 'noise.localisation'?"));
  // Through --set, the override is named.
  EXPECT_THAT(load_error(kMap, {{"noise.actuation.slip", "2", ""}}),
              HasSubstr("--set noise.actuation.slip=2: noise.actuation.slip: expected in [0, 1)"));
}

}  // namespace
}  // namespace fieldcov::core
