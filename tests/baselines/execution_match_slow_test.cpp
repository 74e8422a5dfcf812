// The exact-match test (execution_match_test.cpp) on large generated fields: 128 x 128 cells with
// 10% random obstacles and 32 robots for a few hundred joint steps, and 64 x 64 with 32 robots
// for whole episodes, frontier and planner execution against their reference copies in the grid
// world. Slow: the reference does two full-field searches per robot per step.
#include <gtest/gtest.h>

#include <string>

#include "baselines/execution_match.h"
#include "core/scenario.h"
#include "env/grid_world.h"

namespace fieldcov::baselines {
namespace {

/// A walled side x side field with side^2 / 10 single obstacles ([field.random], connected) and
/// `robots` robots placed at random (the scenario's seed), with `actions` moves.
core::Scenario generated(int side, int robots, int actions, int seed) {
  const std::string s = std::to_string(side);
  const std::string text = "name = \"generated\"\nseed = " + std::to_string(seed) +
                           "\n[field.random]\ncols = " + s + "\nrows = " + s +
                           "\nobstacles = " + std::to_string(side * side / 10) +
                           "\n[robots]\ncount = " + std::to_string(robots) +
                           "\nactions = " + std::to_string(actions) + "\n";
  return core::load_scenario_string(text, "generated.toml");
}

constexpr std::int64_t kLargeSteps = 300;

TEST(ExecutionMatchLarge, FrontierOn128x128With32Robots) {
  const env::GridWorld world(generated(128, 32, 4, 1111));
  EXPECT_EQ(world.robots(), 32);
  EXPECT_EQ(testing::expect_frontier_matches(world, kLargeSteps, "128x128"), kLargeSteps);
}

TEST(ExecutionMatchLarge, PlannerOn128x128With32Robots) {
  const env::GridWorld world(generated(128, 32, 4, 1111));
  EXPECT_EQ(testing::expect_planner_matches(world, kLargeSteps, "128x128"), kLargeSteps);
}

TEST(ExecutionMatchLarge, FrontierOn128x128With32RobotsAndDiagonals) {
  const env::GridWorld world(generated(128, 32, 8, 7));
  EXPECT_EQ(testing::expect_frontier_matches(world, kLargeSteps, "128x128 diagonals"), kLargeSteps);
}

TEST(ExecutionMatchLarge, WholeEpisodesOn64x64With32Robots) {
  for (const int actions : {4, 8}) {
    const env::GridWorld world(generated(64, 32, actions, 5));
    const std::string what = "64x64, " + std::to_string(actions) + " moves";
    const std::int64_t cap = 40 * static_cast<std::int64_t>(world.target_cells());
    const std::int64_t frontier = testing::expect_frontier_matches(world, cap, what);
    EXPECT_LT(frontier, cap) << what << ": the episode ends by covering the field";
    const std::int64_t planner = testing::expect_planner_matches(world, cap, what);
    EXPECT_LT(planner, cap) << what;
  }
}

}  // namespace
}  // namespace fieldcov::baselines
