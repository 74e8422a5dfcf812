#include "learner/qlearning.h"

#include <gtest/gtest.h>

#include <numeric>

#include "env/grid_world.h"
#include "learner/runner.h"
#include "support/paper_field.h"

namespace fieldcov::learner {
namespace {

using discretizer::CellType;
using K1 = discretizer::ObsKey<1>;

// Pinned by the reference run below.
constexpr std::int64_t kGoldenFirstEpisodeSteps = 1327;
constexpr std::uint64_t kGoldenHash = 12901890704257789474ull;

// delta-1 key of a window given as 9 characters (row-major, centre included).
K1 key_of(const std::string& w) {
  std::vector<CellType> cells;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i == 4) continue;
    const char c = w[i];
    cells.push_back(c == '#'   ? CellType::Obstacle
                    : c == '.' ? CellType::Uncovered
                    : c == ',' ? CellType::Covered
                    : c == 'R' ? CellType::Robot
                               : CellType::OutOfBounds);
  }
  return discretizer::pack<1>(cells);
}

TEST(GreedyAction, TiesGoToTheFirstActionInLeftUpRightDownOrder) {
  const double zeros[4] = {0, 0, 0, 0};
  EXPECT_EQ(greedy_action(zeros, 4), 0);
  const double q[4] = {1, 3, 3, 2};
  EXPECT_EQ(greedy_action(q, 4), 1);
  const double neg[4] = {-1, -0.5, -0.5, -2};
  EXPECT_EQ(greedy_action(neg, 4), 1);
}

// The branch-free tournament (4 and 8 actions) must pick what the plain first-maximum scan picks,
// ties included: every row of values from {-1, 0, 1} for 4 actions, and random rows with many
// ties for 8.
TEST(GreedyAction, TournamentEqualsTheFirstMaximumScan) {
  auto scan = [](const double* q, int n) {
    int best = 0;
    for (int a = 1; a < n; ++a) best = q[a] > q[best] ? a : best;
    return best;
  };
  double q[8];
  for (int code = 0; code < 81; ++code) {
    for (int a = 0, c = code; a < 4; ++a, c /= 3) q[a] = c % 3 - 1.0;
    ASSERT_EQ(greedy_action(q, 4), scan(q, 4)) << "row " << code;
  }
  core::Rng rng(7, "test");
  for (int row = 0; row < 5000; ++row) {
    for (double& v : q)
      v = static_cast<double>(rng.below(3)) - 1.0 + (row % 2 ? 0.5 * rng.uniform() : 0.0);
    ASSERT_EQ(greedy_action(q, 8), scan(q, 8)) << "row " << row;
  }
}

TEST(QUpdate, ArithmeticOfTheFirstStepsByHand) {
  // Corridor of three cells, one robot, delta 1, epsilon 0: the greedy choice with Q = 0
  // everywhere is Left (ties), which hits the wall.
  const core::Scenario s =
      testing::map_scenario("#####\n#1..#\n#####\n", "[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  QTable<1, 4> q(1);
  env::GridState state;
  core::Rng rng(1, "exploration");
  EpisodeParams p;
  p.epsilon = 0.0;
  p.learn = true;
  p.max_steps = 4;
  const EpisodeStats st = run_episode<8>(world, q, state, rng, p);
  EXPECT_EQ(st.steps, 4);
  // Step 1: Left into the wall, r = -1 (start visit count 1), s' = s, max Q(s') = 0.
  // Step 2: argmax(-0.01, 0, 0, 0) = Up, wall, r = -2, max Q(s') = 0.
  // Step 3: argmax(-0.01, -0.02, 0, 0) = Right, new cell, r = +10, s'' unseen.
  // Step 4: in s'' all zero: Left, back to the start cell (visit count 3), r = -3.
  const K1 s0 = key_of("####R.###");
  const K1 s1 = key_of("###,R.###");
  const K1 s2 = key_of("####R,###");
  ASSERT_TRUE(q.contains(s0));
  const auto& r0 = *q.find(s0);
  EXPECT_DOUBLE_EQ(r0[0], 0.01 * -1.0);
  EXPECT_DOUBLE_EQ(r0[1], 0.01 * -2.0);
  EXPECT_DOUBLE_EQ(r0[2], 0.01 * 10.0);
  EXPECT_EQ(r0[3], 0.0);
  EXPECT_DOUBLE_EQ((*q.find(s1))[0], 0.01 * -3.0);
  ASSERT_TRUE(q.contains(s2));
  EXPECT_EQ(st.reward, -1 - 2 + 10 - 3);
  EXPECT_EQ(q.states(), 3u);
}

TEST(QUpdate, UsesGammaTimesTheBestNextValue) {
  const core::Scenario s =
      testing::map_scenario("#####\n#1..#\n#####\n", "[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  QTable<1, 4> q(1);
  (*q.find_or_insert(key_of("####R.###")))[2] = 5.0;  // greedy: Right
  auto& b = *q.find_or_insert(key_of("###,R.###"));
  b[0] = 2.0;
  b[1] = 1.0;
  env::GridState state;
  core::Rng rng(1, "exploration");
  EpisodeParams p;
  p.epsilon = 0.0;
  p.max_steps = 1;
  run_episode<8>(world, q, state, rng, p);
  EXPECT_DOUBLE_EQ((*q.find(key_of("####R.###")))[2], 0.99 * 5.0 + 0.01 * (10.0 + 0.6 * 2.0));
}

TEST(QUpdate, EvaluationLeavesTheTableUntouched) {
  const core::Scenario s = testing::paper_scenario();
  const env::GridWorld world(s);
  AnyQTable t = make_qtable(2, 4);
  const EpisodeStats st = greedy_episode_grid(world, t, 50);
  EXPECT_EQ(table_states(t), 0u);
  EXPECT_EQ(st.steps, 50);
  EXPECT_FALSE(st.completed);
}

TEST(Schedule, EpsilonDecaysBeforeEachEpisode) {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 3;
  const env::GridWorld world(s);
  TrainOptions o;
  o.learner = s.learner;
  AnyQTable t = make_qtable(2, 4);
  const TrainResult r = train_grid(world, o, t);
  ASSERT_EQ(r.episodes.size(), 3u);
  EXPECT_DOUBLE_EQ(r.episodes[0].epsilon, 0.8 * 0.99);  // episode 1 already uses 0.792
  EXPECT_DOUBLE_EQ(r.episodes[2].epsilon, 0.8 * 0.99 * 0.99 * 0.99);
  std::int64_t steps = 0;
  for (const auto& e : r.episodes) {
    EXPECT_TRUE(e.completed);
    EXPECT_EQ(e.covered, 85);
    steps += e.steps;
  }
  EXPECT_EQ(r.moves, steps * 3);
}

TEST(Determinism, SameSeedSameTableAndEpisodes) {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 40;
  const env::GridWorld world(s);
  TrainOptions o;
  o.learner = s.learner;
  o.seed = 7;
  AnyQTable a = make_qtable(2, 4), b = make_qtable(2, 4), c = make_qtable(2, 4);
  const TrainResult ra = train_grid(world, o, a);
  const TrainResult rb = train_grid(world, o, b);
  ASSERT_EQ(ra.episodes.size(), rb.episodes.size());
  for (std::size_t i = 0; i < ra.episodes.size(); ++i) {
    EXPECT_EQ(ra.episodes[i].steps, rb.episodes[i].steps);
    EXPECT_EQ(ra.episodes[i].reward, rb.episodes[i].reward);
  }
  EXPECT_EQ(serialize_qtable(a), serialize_qtable(b));
  o.seed = 8;
  train_grid(world, o, c);
  EXPECT_NE(serialize_qtable(a), serialize_qtable(c));
}

// Golden hash of a reference run: any change to the rules, the sampling or the update shows
// here. Update the constant only for a deliberate, documented change of behaviour.
TEST(Determinism, GoldenReferenceRun) {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 30;
  const env::GridWorld world(s);
  TrainOptions o;
  o.learner = s.learner;
  o.seed = 2020;
  AnyQTable t = make_qtable(2, 4);
  const TrainResult r = train_grid(world, o, t);
  std::string all = serialize_qtable(t);
  for (const auto& e : r.episodes)
    all += std::to_string(e.steps) + "," + std::to_string(e.reward) + ";";
  const std::uint64_t h = std::accumulate(
      all.begin(), all.end(), 0xcbf29ce484222325ull, [](std::uint64_t acc, char ch) {
        return (acc ^ static_cast<unsigned char>(ch)) * 0x100000001b3ull;
      });
  EXPECT_EQ(r.episodes[0].steps, kGoldenFirstEpisodeSteps);
  EXPECT_EQ(h, kGoldenHash);
}

}  // namespace
}  // namespace fieldcov::learner
