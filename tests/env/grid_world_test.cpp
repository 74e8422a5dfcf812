// The authors' rules (docs/rules.md), one by one, on hand-built situations.
#include "env/grid_world.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

using discretizer::CellType;

struct Sim {
  GridWorld world;
  GridState state;
  std::vector<double> rewards;
  explicit Sim(const core::Scenario& s, GridWorldConfig c = {}) : world(s, c) {
    world.reset(state);
    rewards.assign(static_cast<std::size_t>(world.robots()), 0.0);
  }
  bool step(std::vector<Action> a) { return world.step(state, a, rewards); }
  core::Cell cell(int robot) const { return world.cell_of(state, robot); }
  int visits(core::Cell c) const { return state.visits[world.to_padded(c)]; }
  std::string window(int robot) const {
    return discretizer::window_to_string(
        discretizer::decode(world.observe<1>(state, robot), world.delta()), world.delta());
  }
};

constexpr const char* kRoom =
    "#####\n"
    "#1..#\n"
    "#.#.#\n"
    "#...#\n"
    "#####\n";

TEST(GridRules, StartCellsAreCoveredWithVisitCountOne) {
  Sim r(testing::map_scenario(kRoom));
  EXPECT_EQ(r.cell(0), (core::Cell{1, 1}));
  EXPECT_EQ(r.visits({1, 1}), 1);
  EXPECT_EQ(r.visits({2, 1}), 0);
  EXPECT_EQ(r.world.target_cells(), 8);
  EXPECT_EQ(r.world.covered(r.state), 1);
}

TEST(GridRules, BlockedByWallStaysAndIsScoredOnItsOwnCell) {
  Sim r(testing::map_scenario(kRoom));
  r.step({Action::Up});
  EXPECT_EQ(r.cell(0), (core::Cell{1, 1}));
  EXPECT_EQ(r.rewards[0], -1.0);  // visit count 1 before the step
  EXPECT_EQ(r.visits({1, 1}), 2);
  r.step({Action::Left});
  EXPECT_EQ(r.rewards[0], -2.0);
  EXPECT_EQ(r.visits({1, 1}), 3);
}

TEST(GridRules, BlockedByObstacle) {
  Sim r(testing::map_scenario(kRoom));
  r.step({Action::Right});
  EXPECT_EQ(r.rewards[0], 10.0);
  r.step({Action::Down});  // (2,2) is an obstacle
  EXPECT_EQ(r.cell(0), (core::Cell{2, 1}));
  EXPECT_EQ(r.rewards[0], -1.0);
}

TEST(GridRules, NewCellEarnsTenRevisitsCostTheirVisitCount) {
  Sim r(testing::map_scenario("#####\n#1..#\n#####\n"));
  const Action seq[] = {Action::Right, Action::Left, Action::Right, Action::Left, Action::Right};
  const double expect[] = {10, -1, -1, -2, -2};
  for (int k = 0; k < 5; ++k) {
    r.step({seq[k]});
    EXPECT_EQ(r.rewards[0], expect[k]) << "step " << k + 1;
  }
  EXPECT_EQ(r.visits({1, 1}), 3);
  EXPECT_EQ(r.visits({2, 1}), 3);
  EXPECT_FALSE(r.state.done);
}

TEST(GridRules, BlockedByARobotThatHasNotMovedYet) {
  // Robot 1 moves first: robot 2 is still in the way, so robot 1 is refused; robot 2 then moves.
  Sim r(testing::map_scenario("######\n#12..#\n######\n"));
  r.step({Action::Right, Action::Right});
  EXPECT_EQ(r.cell(0), (core::Cell{1, 1}));
  EXPECT_EQ(r.cell(1), (core::Cell{3, 1}));
  EXPECT_EQ(r.rewards[0], -1.0);
  EXPECT_EQ(r.rewards[1], 10.0);
}

TEST(GridRules, EntersACellVacatedEarlierInTheSameStep) {
  // Robot 1 is ahead and moves first, so robot 2 may follow into the cell it left.
  Sim r(testing::map_scenario("######\n#21..#\n######\n"));
  r.step({Action::Right, Action::Right});
  EXPECT_EQ(r.cell(0), (core::Cell{3, 1}));
  EXPECT_EQ(r.cell(1), (core::Cell{2, 1}));
  EXPECT_EQ(r.rewards[0], 10.0);
  EXPECT_EQ(r.rewards[1], -1.0);  // robot 1's start cell: visit count 1
  EXPECT_EQ(r.visits({2, 1}), 2);
}

TEST(GridRules, RobotsNeverSwap) {
  Sim r(testing::map_scenario("######\n#12..#\n######\n"));
  r.step({Action::Right, Action::Left});
  EXPECT_EQ(r.cell(0), (core::Cell{1, 1}));
  EXPECT_EQ(r.cell(1), (core::Cell{2, 1}));
  EXPECT_EQ(r.rewards[0], -1.0);
  EXPECT_EQ(r.rewards[1], -1.0);
}

TEST(GridRules, EpisodeEndsWhenNoFreeCellIsUncovered) {
  Sim r(testing::map_scenario("#####\n#1..#\n#####\n"));
  EXPECT_FALSE(r.step({Action::Right}));
  EXPECT_TRUE(r.step({Action::Right}));
  EXPECT_TRUE(r.state.done);
  EXPECT_EQ(r.state.steps, 2);
  EXPECT_EQ(r.world.covered(r.state), 3);
}

TEST(GridRules, UnreachableCellsDoNotBlockTermination) {
  Sim r(testing::map_scenario("#######\n#1.#..#\n#######\n"));
  EXPECT_EQ(r.world.target_cells(), 2);
  EXPECT_EQ(r.world.free_cells(), 4);
  EXPECT_TRUE(r.step({Action::Right}));
}

TEST(GridRules, FirstCoveringRobotIsRecorded) {
  Sim r(testing::map_scenario("######\n#21..#\n######\n"));
  r.step({Action::Right, Action::Right});
  EXPECT_EQ(r.state.first_robot[r.world.to_padded({3, 1})], 1);  // robot 1 (index 0) + 1
  EXPECT_EQ(r.state.first_robot[r.world.to_padded({1, 1})], 2);
  EXPECT_EQ(r.state.first_robot[r.world.to_padded({4, 1})], 0);
}

TEST(GridRules, DiagonalCuttingAnObstacleCornerIsRefused) {
  const std::string eight = "[robots]\nactions = 8\n";
  Sim blocked(testing::map_scenario("#####\n#1#.#\n#...#\n#####\n", eight));
  blocked.step({Action::DownRight});  // (2,1) is an obstacle beside the diagonal
  EXPECT_EQ(blocked.cell(0), (core::Cell{1, 1}));
  EXPECT_EQ(blocked.rewards[0], -1.0);
  Sim open(testing::map_scenario("#####\n#1..#\n#...#\n#####\n", eight));
  open.step({Action::DownRight});
  EXPECT_EQ(open.cell(0), (core::Cell{2, 2}));
  EXPECT_EQ(open.rewards[0], 10.0);
  open.step({Action::UpLeft});
  EXPECT_EQ(open.cell(0), (core::Cell{1, 1}));
}

TEST(Observation, WallsObstaclesAndUncoveredCells) {
  Sim r(testing::map_scenario(kRoom), {.robots = 0, .delta = 1});
  EXPECT_EQ(r.window(0), "###\n#R.\n#.#\n");
  r.step({Action::Right});
  EXPECT_EQ(r.window(0), "###\n,R.\n.#.\n");
}

TEST(Observation, OutOfBoundsBeyondTheArray) {
  Sim r(testing::map_scenario("1..\n...\n"), {.robots = 0, .delta = 1});
  EXPECT_EQ(r.window(0), "@@@\n@R.\n@..\n");
  Sim wide(testing::map_scenario("1..\n...\n"), {.robots = 0, .delta = 2});
  EXPECT_EQ(wide.window(0), "@@@@@\n@@@@@\n@@R..\n@@...\n@@@@@\n");
}

TEST(Observation, OutsideCellsOfTheMapAreOutOfBounds) {
  Sim r(testing::map_scenario("@@@\n@1.\n@..\n"), {.robots = 0, .delta = 1});
  EXPECT_EQ(r.window(0), "@@@\n@R.\n@..\n");
}

TEST(Observation, OtherRobotsInView) {
  Sim r(testing::map_scenario("12.\n...\n"), {.robots = 0, .delta = 1});
  EXPECT_EQ(r.window(0), "@@@\n@RR\n@..\n");
  EXPECT_EQ(r.window(1), "@@@\nRR.\n...\n");
  r.step({Action::Down, Action::Right});
  EXPECT_EQ(r.window(0), "@,,\n@R.\n@@@\n");
}

TEST(Observation, Delta3KeysAreTwoWordsAndDecodeToTheWindow) {
  Sim r(testing::paper_scenario(), {.robots = 1, .delta = 3});
  const auto key = r.world.observe<2>(r.state, 0);
  const auto window = discretizer::decode(key, 3);
  // Robot 1 at (5,6): the window spans columns 2..8, rows 3..9. (5,4) is an obstacle: window
  // row 1, column 3.
  EXPECT_EQ(window[1 * 7 + 3], CellType::Obstacle);
  EXPECT_EQ(window[3 * 7 + 3], CellType::Robot);
  // (2,7) and (3,7) obstacles: window row 4, columns 0 and 1.
  EXPECT_EQ(window[4 * 7 + 0], CellType::Obstacle);
  EXPECT_EQ(window[4 * 7 + 1], CellType::Obstacle);
  EXPECT_EQ(window[0], CellType::Obstacle);           // (2,3)
  EXPECT_EQ(window[6 * 7 + 6], CellType::Obstacle);   // (8,9)
  EXPECT_EQ(window[1 * 7 + 6], CellType::Obstacle);   // (8,4)
  EXPECT_EQ(window[6 * 7 + 5], CellType::Uncovered);  // (7,9)
}

TEST(GridWorld, ResetRestoresTheInitialState) {
  Sim r(testing::paper_scenario());
  const GridState initial = r.state;
  r.step({Action::Left, Action::Up, Action::Right});
  EXPECT_FALSE(r.state == initial);
  r.world.reset(r.state);
  EXPECT_TRUE(r.state == initial);
}

TEST(GridWorld, RejectsRadiusOutOfRange) {
  EXPECT_THROW(GridWorld(testing::paper_scenario(), {.robots = 0, .delta = 7}), core::InputError);
}

}  // namespace
}  // namespace fieldcov::env

namespace fieldcov::env {
namespace {

// The strip-based packing (delta 1 and 2: window rows kept up to date by step()) must give
// exactly the cell-by-cell keys, at every step of random episodes, across resets, with 4 and 8
// actions (refused moves, diagonals, robots at the field's edges).
template <int Cells>
void compare_packings(int delta, int actions) {
  core::Scenario scenario = testing::paper_scenario();
  scenario.robots.actions = actions;
  Sim r(scenario, {.robots = 5, .delta = delta});
  core::Rng rng(3, "test");
  std::vector<Action> acts(5);
  int checked = 0;
  for (int episode = 0; episode < 3; ++episode) {
    r.world.reset(r.state);
    for (int step = 0; step < 2000 && !r.state.done; ++step) {
      for (int i = 0; i < 5; ++i) {
        ASSERT_EQ((r.world.observe<1, Cells>(r.state, i)), (r.world.observe<1, 0>(r.state, i)))
            << "actions " << actions << " episode " << episode << " step " << step << " robot "
            << i;
        ++checked;
      }
      for (auto& a : acts) a = static_cast<Action>(rng.below(static_cast<std::uint64_t>(actions)));
      r.step(acts);
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Observation, StripPackingEqualsCellPacking) {
  for (int actions : {4, 8}) {
    compare_packings<8>(1, actions);
    compare_packings<24>(2, actions);
  }
}

}  // namespace
}  // namespace fieldcov::env
