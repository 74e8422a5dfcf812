// Teams beyond 254 robots: the first-cover owner ("1 + the robot that covered a cell first") is
// 16 bits wide, so both worlds take up to core::limits::kMaxRobots robots and refuse more with an
// error naming robots.count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"

namespace fieldcov::env {
namespace {

// A generated 40 x 40 field (wall ring, 1444 free cells) with `robots` robots placed at random.
core::Scenario big_team(int robots) {
  return core::load_scenario_string(
      "name = \"team\"\nseed = 5\n[field]\n[field.random]\n"
      "cols = 40\nrows = 40\n[robots]\ncount = " +
          std::to_string(robots) + "\nplacement = \"random\"\n[sensing]\nradius = 1\n",
      "team.toml");
}

class RobotLimit : public ::testing::TestWithParam<int> {};

TEST_P(RobotLimit, GridWorldStoresOwnersBeyondAByte) {
  const int n = GetParam();
  const GridWorld w(big_team(n));
  ASSERT_EQ(w.robots(), n);
  GridState st;
  w.reset(st);
  const int last = n - 1;
  // Every start is covered by its own robot at reset.
  EXPECT_EQ(st.first_robot[static_cast<std::size_t>(st.pos[last])], n);
  EXPECT_EQ(st.first_robot[static_cast<std::size_t>(st.pos[254])], 255);
  core::Rng rng(7, "exploration");
  std::vector<Action> a(static_cast<std::size_t>(n));
  std::vector<double> r(static_cast<std::size_t>(n));
  int fresh_for_last = 0;
  for (int k = 0; k < 20 && !w.is_done(st); ++k) {
    for (auto& x : a) x = static_cast<Action>(rng.below(4));
    w.step(st, a, r);
    // A robot rewarded new_cell entered a cell nobody had covered: it is that cell's owner.
    for (int i : {254, last}) {
      const auto p = static_cast<std::size_t>(st.pos[i]);
      if (r[i] > 0.0) {
        EXPECT_EQ(st.first_robot[p], i + 1) << "robot " << i << " step " << k;
        fresh_for_last += i == last;
      }
      EXPECT_GE(st.first_robot[p], 1);
    }
  }
  EXPECT_GT(fresh_for_last, 0);
  EXPECT_EQ(*std::max_element(st.first_robot.begin(), st.first_robot.end()), n);
}

TEST_P(RobotLimit, PhysicsWorldStoresOwnersBeyondAByte) {
  const int n = GetParam();
  const PhysicsCoverageWorld w(big_team(n));
  ASSERT_EQ(w.robots(), n);
  PhysicsCoverageState st;
  w.reset(st);
  const int last = n - 1;
  EXPECT_EQ(st.first_robot[static_cast<std::size_t>(w.to_padded(w.cell_of(st, last)))], n);
  core::Rng rng(7, "exploration");
  std::vector<Action> a(static_cast<std::size_t>(n));
  std::vector<double> r(static_cast<std::size_t>(n));
  for (int k = 0; k < 3 && !w.is_done(st); ++k) {
    for (auto& x : a) x = static_cast<Action>(rng.below(4));
    w.step(st, a, r);
    const auto p = static_cast<std::size_t>(w.to_padded(w.cell_of(st, last)));
    EXPECT_GE(st.first_robot[p], 1);
    EXPECT_LE(st.first_robot[p], n);
  }
  EXPECT_EQ(st.steps, 3);
  EXPECT_EQ(*std::max_element(st.first_robot.begin(), st.first_robot.end()), n);
}

INSTANTIATE_TEST_SUITE_P(Teams, RobotLimit, ::testing::Values(255, 300));

TEST(RobotLimitBounds, OneMoreThanTheLimitIsRefusedNamingRobotsCount) {
  const int over = core::limits::kMaxRobots + 1;
  // The loader refuses robots.count beyond the limit...
  try {
    (void)big_team(over);
    FAIL() << "loaded " << over << " robots";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "robots.count");
  }
  // ... and so do the worlds when a team size is given beyond the scenario's.
  const core::Scenario s = big_team(8);
  try {
    const GridWorld w(s, {.robots = over});
    FAIL() << "grid world with " << over << " robots";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "robots.count");
    EXPECT_NE(std::string(e.what()).find(std::to_string(core::limits::kMaxRobots)),
              std::string::npos)
        << e.what();
  }
  try {
    PhysicsCoverageConfig config;
    config.robots = over;
    const PhysicsCoverageWorld w(s, config);
    FAIL() << "physics world with " << over << " robots";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "robots.count");
  }
}

TEST(RobotLimitBounds, ExactlyTheLimitIsAccepted) {
  // 1024 robots on a 40 x 40 field (1444 free cells): the grid world builds and steps.
  const int n = core::limits::kMaxRobots;
  const GridWorld w(big_team(n));
  GridState st;
  w.reset(st);
  EXPECT_EQ(st.first_robot[static_cast<std::size_t>(st.pos[n - 1])], n);
  std::vector<Action> a(static_cast<std::size_t>(n), static_cast<Action>(0));
  std::vector<double> r(static_cast<std::size_t>(n));
  w.step(st, a, r);
  EXPECT_EQ(st.steps, 1);
}

}  // namespace
}  // namespace fieldcov::env
