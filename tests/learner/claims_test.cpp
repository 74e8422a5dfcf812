// The claims of the claimed-direction state computed by one multi-source search per balancing
// round (learner/claims.h) against the one-BFS-per-robot implementation they replaced
// (reference/claimed_reference.h): on every library scenario, the paper field and generated
// fields, in both worlds, every joint step of whole episodes gives the same weights (bit for
// bit), the same owner of every target cell and the same digit for every robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "learner/state_keys.h"
#include "reference/claimed_reference.h"
#include "support/library.h"
#include "support/paper_field.h"

namespace fieldcov::learner {
namespace {

namespace fs = std::filesystem;

// Compares the two key makers on `state`; returns the number of differences (reported).
template <class World>
int compare(const World& world, const typename World::State& state, ClaimedDirectionKeys<8>& fast,
            reference::ClaimedDirectionKeys<8>& slow) {
  fast.prepare(world, state);
  slow.prepare(world, state);
  const int n = world.robots();
  int differences = 0;
  for (int i = 0; i < n; ++i) {
    if (fast.digits()[i] != slow.digits()[i] || fast.weights()[i] != slow.weights()[i]) {
      ADD_FAILURE() << "step " << state.steps << " robot " << i << ": digit " << fast.digits()[i]
                    << " vs " << slow.digits()[i] << ", weight " << fast.weights()[i] << " vs "
                    << slow.weights()[i];
      ++differences;
    }
  }
  const auto& map = world.map();
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      if (!world.target_mask()[static_cast<std::size_t>(map.index({c, r}))]) continue;
      const std::int32_t p = world.to_padded({c, r});
      if (state.visits[static_cast<std::size_t>(p)] != 0) continue;  // owners of uncovered cells
      if (fast.claimant(p, n) != slow.claimant(p, n)) {
        if (differences++ < 5) {
          ADD_FAILURE() << "step " << state.steps << " cell (" << c << ", " << r << "): owner "
                        << fast.claimant(p, n) << " vs " << slow.claimant(p, n);
        }
      }
    }
  }
  return differences;
}

// Runs an episode (at most `max_steps` joint steps) where each robot follows its digit, with a
// random move one time in five, comparing the claims at every step. Returns the steps compared.
template <class World>
std::int64_t compare_episode(const World& world, std::uint64_t seed, std::int64_t max_steps) {
  ClaimedDirectionKeys<8> fast(world);
  reference::ClaimedDirectionKeys<8> slow(world);
  typename World::State state;
  world.reset(state);
  core::Rng rng(seed, "claims-test");
  const int n = world.robots();
  std::vector<env::Action> actions(static_cast<std::size_t>(n));
  std::vector<double> rewards(static_cast<std::size_t>(n));
  std::int64_t steps = 0;
  for (; steps < max_steps; ++steps) {
    if (compare(world, state, fast, slow) != 0) break;
    if (world.is_done(state)) break;
    for (int i = 0; i < n; ++i) {
      const int digit = fast.digits()[i];
      const bool random = digit == 0 || rng.below(5) == 0;
      actions[i] = static_cast<env::Action>(random ? rng.below(4) : digit - 1);
    }
    world.step(state, actions, rewards);
  }
  return steps;
}

TEST(ClaimSplit, MatchesTheReferenceOnEveryLibraryScenarioInTheGridWorld) {
  const std::vector<fs::path> files = testing::library_scenarios();
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    for (const int robots : {0, 1, 2, 5, 8}) {
      // 0: the scenario's own team; else that many robots placed at random.
      core::Scenario s = core::load_scenario(file.string());
      if (robots > 0) {
        s.robots.count = robots;
        s.robots.placement = core::Placement::Random;
        s.robots.min_separation = 1;
      }
      SCOPED_TRACE(file.stem().string() + " N=" + std::to_string(s.robots.count));
      const env::GridWorld world(s);
      EXPECT_GT(compare_episode(world, 7 + robots, 3000), 0);
    }
  }
}

TEST(ClaimSplit, MatchesTheReferenceOnThePaperFieldOverSeeds) {
  const core::Scenario s = testing::paper_scenario();
  const env::GridWorld world(s);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    const std::int64_t steps = compare_episode(world, seed, 2000);
    EXPECT_GT(steps, 10);
  }
}

TEST(ClaimSplit, MatchesTheReferenceOnAGeneratedFieldWithManyRobots) {
  const core::Scenario s = core::load_scenario_string(
      "name = \"g\"\nseed = 3\n[field.random]\ncols = 48\nrows = 40\nobstacles = 190\n"
      "blobs = 12\nblob_size = 6\n[robots]\ncount = 24\n[sensing]\nradius = 2\n",
      "g.toml");
  const env::GridWorld world(s);
  EXPECT_GT(compare_episode(world, 5, 400), 50);
}

TEST(ClaimSplit, MatchesTheReferenceInThePhysicsWorld) {
  for (const char* name : {"paper-12x12", "office", "concave-obstacles"}) {
    SCOPED_TRACE(name);
    const core::Scenario s =
        core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/" + name + ".toml");
    const env::PhysicsCoverageWorld world(s);
    EXPECT_GT(compare_episode(world, 3, 40), 5);
  }
}

TEST(ClaimSplit, RobotsOnOneCellAndEqualCostsGoToTheLowerIndex) {
  // Two robots on the same cell of an open field: every cell costs both the same, so robot 0
  // claims everything before balancing; the balanced split still matches the reference.
  const core::Scenario s = testing::map_scenario(
      "#######\n#.....#\n#.....#\n#.....#\n#######\n",
      "[robots]\ncount = 3\nstarts = [[3, 2], [4, 2], [1, 1]]\n[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  state.pos[1] = state.pos[0];  // the world places robots on distinct cells; the claims need not
  ClaimedDirectionKeys<8> fast(world);
  reference::ClaimedDirectionKeys<8> slow(world);
  EXPECT_EQ(compare(world, state, fast, slow), 0);
  EXPECT_EQ(fast.claimant(world.to_padded({3, 2}), 3), 0);
}

// --- The incremental claims (IncrementalClaimedKeys, ClaimSplit::update) ---

TEST(IncrementalClaims, StartAsTheExactClaimsAndSplitAgainEveryPeriod) {
  const core::Scenario s = core::load_scenario_string(
      "name = \"g\"\nseed = 3\n[field.random]\ncols = 40\nrows = 40\nobstacles = 150\n"
      "[robots]\ncount = 12\n[sensing]\nradius = 2\n",
      "g.toml");
  const env::GridWorld world(s);
  IncrementalClaimedKeys<8> inc(world);
  ClaimedDirectionKeys<8> exact(world);
  EXPECT_EQ(IncrementalClaimedKeys<8>::kDesign, StateDesign::ObservationClaimedIncremental);
  env::GridState state;
  world.reset(state);
  inc.prepare(world, state);
  exact.prepare(world, state);
  // The incremental claims' weights are integers in units of 2^-32 moves (exact keys): the
  // rounds' steps are rounded, by at most 2^-33 each.
  EXPECT_EQ(inc.digits(), exact.digits());
  ASSERT_EQ(inc.weights().size(), exact.weights().size());
  for (std::size_t j = 0; j < inc.weights().size(); ++j) {
    EXPECT_NEAR(inc.weights()[j], exact.weights()[j], 1e-8);
  }
  core::Rng rng(4, "claims-test");
  std::vector<env::Action> actions(12);
  std::vector<double> rewards(12);
  std::vector<double> weights = inc.weights();
  int splits = 0;
  std::int64_t last_split = 0;
  for (int t = 0; t < 105; ++t) {
    for (int i = 0; i < 12; ++i) {
      const int d = inc.digits()[i];
      actions[i] = static_cast<env::Action>(d == 0 ? rng.below(4) : d - 1);
    }
    world.step(state, actions, rewards);
    inc.prepare(world, state);
    if (inc.weights() != weights) {
      ++splits;
      EXPECT_EQ(state.steps - last_split, inc.period()) << "a split every period() joint steps";
      last_split = state.steps;
      weights = inc.weights();
    }
    // The digits follow the claims of the last split, from where the robots are now: each
    // robot with a digit moves towards an uncovered cell.
    for (int i = 0; i < 12; ++i) EXPECT_GE(inc.digits()[i], 0);
  }
  EXPECT_EQ(inc.period(), 21);  // about 1300 target cells / 12 robots: 2 sqrt(108)
  EXPECT_EQ(splits, 105 / inc.period());
}

// BFS distances over target cells from padded cell `from` (-1: not reached).
std::vector<int> distances_from(const env::GridWorld& world, std::int32_t from,
                                const std::vector<std::uint8_t>& target) {
  std::vector<int> dist(target.size(), -1);
  std::vector<std::int32_t> queue{from};
  dist[static_cast<std::size_t>(from)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t p = queue[head];
    for (int a = 0; a < 4; ++a) {
      const std::int32_t q = p + env::kActionDRow[a] * world.stride() + env::kActionDCol[a];
      const auto qi = static_cast<std::size_t>(q);
      if (target[qi] && dist[qi] < 0) {
        dist[qi] = dist[static_cast<std::size_t>(p)] + 1;
        queue.push_back(q);
      }
    }
  }
  return dist;
}

TEST(IncrementalClaims, KeptPathsPointAlongAShortestPathToANearestClaim) {
  // update() keeps each robot's path to its target between searches. Robots that do what their
  // digits say (here: every move, whatever the world refuses) never leave their paths, and then
  // every digit of a robot that claims an uncovered cell it reaches must still be the first move
  // of a shortest path to one of its nearest claimed uncovered cells, as the searched digits are.
  // (A robot that claims none keeps its way to the uncovered cells it headed for, which may have
  // been covered since, and a robot that steps off its path rejoins it: the tests below.)
  const core::Scenario s = core::load_scenario_string(
      "name = \"g\"\nseed = 5\n[field.random]\ncols = 32\nrows = 32\nobstacles = 90\n"
      "[robots]\ncount = 6\n[sensing]\nradius = 2\n",
      "g.toml");
  const env::GridWorld world(s);
  IncrementalClaimedKeys<8> inc(world);
  std::vector<std::uint8_t> target;
  std::vector<std::int32_t> cells;
  mark_target_cells(world, world.delta(), target, cells);
  env::GridState state;
  world.reset(state);
  inc.prepare(world, state);
  core::Rng rng(11, "claims-test");
  std::vector<env::Action> actions(6);
  std::vector<double> rewards(6);
  int checked = 0;
  for (int t = 0; t < 400 && !state.done; ++t) {
    for (int i = 0; i < 6; ++i) {
      const int d = inc.digits()[i];
      actions[i] = static_cast<env::Action>(d != 0 ? d - 1 : rng.below(4));
    }
    if (world.step(state, actions, rewards)) break;
    inc.prepare(world, state);
    for (int i = 0; i < 6; ++i) {
      const int d = inc.digits()[i];
      if (d == 0) continue;
      const std::int32_t at = world.to_padded(world.cell_of(state, i));
      const std::vector<int> dist = distances_from(world, at, target);
      // The nearest claimed uncovered cells' distance, and the nearest uncovered one's.
      int claimed = -1, any = -1;
      for (const std::int32_t c : cells) {
        const auto ci = static_cast<std::size_t>(c);
        if (state.visits[ci] != 0 || dist[ci] < 0) continue;
        if (any < 0 || dist[ci] < any) any = dist[ci];
        if (inc.claimant(c, 6) == i && (claimed < 0 || dist[ci] < claimed)) claimed = dist[ci];
      }
      ASSERT_GE(any, 1) << "step " << state.steps << " robot " << i;
      const std::int32_t next =
          at + env::kActionDRow[d - 1] * world.stride() + env::kActionDCol[d - 1];
      ASSERT_TRUE(target[static_cast<std::size_t>(next)]) << "the digit moves onto the field";
      if (claimed < 0) continue;
      const int goal = claimed;
      // From the next cell, some such cell is goal - 1 moves away.
      const std::vector<int> from_next = distances_from(world, next, target);
      bool closer = false;
      for (const std::int32_t c : cells) {
        const auto ci = static_cast<std::size_t>(c);
        if (state.visits[ci] != 0 || dist[ci] != goal || inc.claimant(c, 6) != i) continue;
        closer = closer || from_next[ci] == goal - 1;
      }
      EXPECT_TRUE(closer) << "step " << state.steps << " robot " << i << " digit " << d;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(IncrementalClaims, ARobotThatStepsOffItsPathRejoinsIt) {
  // An open 10 x 5 field (padded by one cell: stride 12), one robot at (1, 2), one uncovered cell
  // at (8, 2): the searched path runs right along row 2.
  constexpr std::int32_t kStride = 12;
  auto at = [](int col, int row) { return (row + 1) * kStride + col + 1; };
  std::vector<std::uint8_t> target(static_cast<std::size_t>(kStride * 7), 0);
  std::vector<std::int32_t> cells;
  std::vector<int> visits(target.size(), 1);
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 10; ++c) {
      target[static_cast<std::size_t>(at(c, r))] = 1;
      cells.push_back(at(c, r));
    }
  }
  visits[static_cast<std::size_t>(at(8, 2))] = 0;
  ClaimSplit split;
  split.build(target, cells, kStride, 1);
  ASSERT_GT(split.period(), 10);  // no split during the test
  constexpr int kRight = 1 + static_cast<int>(env::Action::Right);
  constexpr int kDown = 1 + static_cast<int>(env::Action::Down);
  // The robot's digit at joint step `step`, standing on `cell`.
  std::vector<std::int32_t> robot{0};
  auto digit_at = [&](std::int32_t cell, std::int64_t step) {
    robot[0] = cell;
    split.update(robot, visits, step);
    return split.digits()[0];
  };
  EXPECT_EQ(digit_at(at(1, 2), 0), kRight);
  // Up, off the path: a search from (1, 1) would say right (as short); the kept path says back
  // down onto the cell it left.
  EXPECT_EQ(digit_at(at(1, 1), 1), kDown);
  // Back on it: right along it. Then the same once more (the second rejoin).
  EXPECT_EQ(digit_at(at(1, 2), 2), kRight);
  EXPECT_EQ(digit_at(at(1, 1), 3), kDown);
  EXPECT_EQ(digit_at(at(1, 2), 4), kRight);
  // The ClaimSplit::kDetours rejoins are spent: the next step off the path is searched again,
  // and the search from (1, 1) says right.
  EXPECT_EQ(digit_at(at(1, 1), 5), kRight);
}

TEST(IncrementalClaims, AtATieTheDigitKeepsTheRobotsHeading) {
  // A junction J with three one-cell arms (left, up, right) and the robot's start S below it
  // (padded: stride 5). From J the three arms are equally near and have no uncovered neighbour:
  // the exact design's search takes the first in action order (left); update() prefers the one
  // the robot's last move heads into (it came up from S: up).
  constexpr std::int32_t kStride = 5;
  auto at = [](int col, int row) { return row * kStride + col; };
  std::vector<std::uint8_t> target(static_cast<std::size_t>(kStride * 5), 0);
  std::vector<std::int32_t> cells;
  const std::int32_t junction = at(2, 2), start = at(2, 3);
  for (const std::int32_t c : {at(1, 2), at(2, 1), junction, at(3, 2), start}) {
    target[static_cast<std::size_t>(c)] = 1;
    cells.push_back(c);
  }
  std::vector<int> visits(target.size(), 0);
  visits[static_cast<std::size_t>(start)] = 1;
  constexpr int kLeft = 1 + static_cast<int>(env::Action::Left);
  constexpr int kUp = 1 + static_cast<int>(env::Action::Up);
  constexpr int kRight = 1 + static_cast<int>(env::Action::Right);
  ClaimSplit split;
  split.build(target, cells, kStride, 1, true);
  std::vector<std::int32_t> robot{start};
  split.update(robot, visits, 0);
  EXPECT_EQ(split.digits()[0], kUp);  // the junction, the only cell one move away
  robot[0] = junction;
  visits[static_cast<std::size_t>(junction)] = 1;
  split.update(robot, visits, 1);
  EXPECT_EQ(split.digits()[0], kUp);
  ClaimSplit exact;
  exact.build(target, cells, kStride, 1);
  exact.compute(robot, visits);
  EXPECT_EQ(exact.digits()[0], kLeft);
  // Heading right instead (from the left arm, covered): right. And a new episode forgets the
  // heading: from the junction at step 0, left.
  ClaimSplit other;
  other.build(target, cells, kStride, 1, true);
  std::vector<int> other_visits = visits;
  other_visits[static_cast<std::size_t>(at(1, 2))] = 1;
  other_visits[static_cast<std::size_t>(junction)] = 0;
  robot[0] = at(1, 2);
  other.update(robot, other_visits, 0);
  robot[0] = junction;
  other_visits[static_cast<std::size_t>(junction)] = 1;
  other.update(robot, other_visits, 1);
  EXPECT_EQ(other.digits()[0], kRight);
  other.update(robot, other_visits, 0);
  EXPECT_EQ(other.digits()[0], kUp);  // no heading: up before right (left is covered)
}

TEST(IncrementalClaims, ARobotThatClaimsNothingKeepsItsWayToTheUncoveredCells) {
  // A corridor of 101 cells (padded: stride 103). Robot 1 at col 75 next to uncovered cols
  // 70..72, robot 2 at col 22 next to uncovered cols 25..27; robot 0 at col 50, 17 and 20 moves
  // farther from them than their neighbours, more than the balancing can make up: it claims
  // nothing and heads for the nearest uncovered cell, col 70 (20 moves; col 27 is 23).
  constexpr std::int32_t kStride = 103;
  auto at = [](int col) { return kStride + col + 1; };
  std::vector<std::uint8_t> target(static_cast<std::size_t>(kStride * 3), 0);
  std::vector<std::int32_t> cells;
  std::vector<int> visits(target.size(), 1);
  for (int c = 0; c < 101; ++c) {
    target[static_cast<std::size_t>(at(c))] = 1;
    cells.push_back(at(c));
  }
  for (int c : {70, 71, 72, 25, 26, 27}) visits[static_cast<std::size_t>(at(c))] = 0;
  constexpr int kLeft = 1 + static_cast<int>(env::Action::Left);
  constexpr int kRight = 1 + static_cast<int>(env::Action::Right);
  ClaimSplit split;
  split.build(target, cells, kStride, 3);
  ASSERT_GT(split.period(), 2);
  std::vector<std::int32_t> robots{at(50), at(75), at(22)};
  split.update(robots, visits, 0);
  EXPECT_EQ(split.digits()[0], kRight);
  for (int c = 70; c <= 72; ++c) EXPECT_EQ(split.owner(static_cast<std::size_t>(at(c))), 1);
  // Robot 1 covers its cells while robot 0 takes a step along its way: the cells it headed for
  // are gone, and a search would now send it left, to col 27 ...
  for (int c : {70, 71, 72}) visits[static_cast<std::size_t>(at(c))] = 1;
  robots[0] = at(51);
  ClaimSplit fresh;
  fresh.build(target, cells, kStride, 3);
  fresh.compute(robots, visits);
  EXPECT_EQ(fresh.digits()[0], kLeft);
  // ... but 18 moves of its way are left, more than kStaleReach: it keeps going right (its
  // digit is not searched again at every step while the uncovered cells move away from it).
  split.update(robots, visits, 1);
  EXPECT_EQ(split.digits()[0], kRight);
}

TEST(IncrementalClaims, ThePeriodIsTwiceTheWidthOfARobotsShare) {
  const core::Scenario paper = testing::paper_scenario();
  const env::GridWorld small(paper, {.robots = 3, .delta = 2});
  // 85 target cells / 3 robots: 2 sqrt(28.3) = 10.6 -> 11; 1 robot: 2 sqrt(85) = 18.4 -> 18.
  EXPECT_EQ(IncrementalClaimedKeys<8>(small).period(), 11);
  const env::GridWorld one(paper, {.robots = 1, .delta = 2});
  EXPECT_EQ(IncrementalClaimedKeys<8>(one).period(), 18);
}

TEST(IncrementalClaims, AnUntrainedTableCoversTheField) {
  // Like the exact claims, the incremental ones are a policy already: an empty table follows
  // them and covers the field.
  const core::Scenario s = core::load_scenario_string(
      "name = \"g\"\nseed = 9\n[field.random]\ncols = 48\nrows = 48\nobstacles = 230\n"
      "[robots]\ncount = 16\n[sensing]\nradius = 2\n",
      "g.toml");
  const env::GridWorld world(s);
  AnyQTable inc = make_qtable(2, 4, StateDesign::ObservationClaimedIncremental);
  AnyQTable exact = make_qtable(2, 4, StateDesign::ObservationClaimed);
  const EpisodeStats gi = greedy_episode_grid(world, inc, 5000);
  const EpisodeStats ge = greedy_episode_grid(world, exact, 5000);
  EXPECT_TRUE(gi.completed);
  EXPECT_TRUE(ge.completed);
  EXPECT_LE(gi.steps, ge.steps * 6 / 5) << "no more than a fifth longer than the exact claims";
}

TEST(IncrementalClaims, TheGreedyPolicyFollowsTheClaimsWhateverTheTableLearned) {
  // The incremental design's bonus is infinite (ClaimedDirectionKeys::kHeuristic): a greedy choice
  // takes the pointed move wherever there is one. On a maze with 16 robots, where the learned
  // values of aliased corridor states pull against the claims (with bonus 10, 30 training
  // episodes here give a greedy episode of the same length as the untrained one's but with
  // another reward: other moves), a trained table's greedy episode is the untrained table's.
  const core::Scenario s = core::load_scenario_string(
      "name = \"m\"\nseed = 1111\n[field.random]\nkind = \"maze\"\ncols = 48\nrows = 48\n"
      "obstacles = 0\n[robots]\ncount = 16\n[sensing]\nradius = 2\n",
      "m.toml");
  const env::GridWorld world(s);
  core::LearnerSpec spec = s.learner;
  spec.state = StateDesign::ObservationClaimedIncremental;
  spec.episodes = 30;
  spec.max_steps = 3000;
  const std::vector<std::string> explicit_keys{"learner.episodes", "learner.max_steps"};
  AnyQTable trained = make_qtable(2, 4, StateDesign::ObservationClaimedIncremental);
  const TrainResult r = train_grid(
      world, make_train_options(spec, LearnerName::Tuned, explicit_keys, 1, 5000), trained);
  ASSERT_GT(table_states(trained), 1000u) << "the table learned";
  AnyQTable untrained = make_qtable(2, 4, StateDesign::ObservationClaimedIncremental);
  const EpisodeStats g = greedy_episode_grid(world, untrained, 5000);
  EXPECT_TRUE(g.completed);
  EXPECT_TRUE(r.greedy.completed);
  EXPECT_EQ(r.greedy.steps, g.steps);
  EXPECT_EQ(r.greedy.reward, g.reward);
}

}  // namespace
}  // namespace fieldcov::learner
