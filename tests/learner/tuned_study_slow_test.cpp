// The longer rows of docs/tuned-learner.md, asserted (label "slow": each over 5 s in Release):
// the tuned learner on seeds 1-5 and on the held-out seeds.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "env/grid_world.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "support/paper_field.h"
#include "support/study.h"

namespace fieldcov::learner {
namespace {

using testing::expect_row;
using testing::greedy_row;
using testing::Row;

// The tuned configuration on the paper field, greedy after training, seeds 1..5 (the protocol of
// docs/tuned-learner.md, which measured 89.0 / 49.0 / 29.0 / 26.0 / 20.0 joint steps for
// N = 1..5, parity bounds 89 / 44 / 29 / 22 / 17, this repo's frontier baseline
// 89 / 51 / 36 / 29 / 21). Every seed completes, the mean meets the goal (<= 1.2x the
// parity bound, as the issue rounds it: 107 / 53 / 35 / 27 / 21), and a loaded copy of the table
// replays the same greedy episode. One test per team size N = 1..5 (ctest runs them side by side).
class TunedGoal : public ::testing::TestWithParam<int> {};

TEST_P(TunedGoal, MeetsTheGoalOnThePaperField) {
  const core::Scenario s = testing::paper_scenario();
  const double goal[6] = {0, 107, 53, 35, 27, 21};
  const double measured[6] = {0, 89.0, 49.0, 29.0, 26.0, 20.0};  // docs/tuned-learner.md
  const int n = GetParam();
  const env::GridWorld world(s, {.robots = n, .delta = 2});
  double sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    TrainOptions o;
    o.learner = s.learner;
    o.seed = seed;
    o.greedy_max_steps = 1000;
    o.variant = tuned_options();
    AnyQTable t = make_qtable(2, 4);
    const TrainResult r = train_grid(world, o, t);
    EXPECT_TRUE(r.greedy.completed) << "N = " << n << ", seed " << seed;
    sum += static_cast<double>(r.greedy.steps);
    if (seed == 1) {
      AnyQTable back = load_qtable_bytes(serialize_qtable(t), "mem");
      EXPECT_EQ(greedy_episode_grid(world, back, 1000).steps, r.greedy.steps);
    }
  }
  const double mean = sum / 5.0;
  std::printf("N = %d: mean greedy %.1f steps, %.2fx the parity bound %lld\n", n, mean,
              mean / static_cast<double>(world.bounds().parity),
              static_cast<long long>(world.bounds().parity));
  EXPECT_LE(mean, goal[n]) << "N = " << n;
  EXPECT_NEAR(mean, measured[n], 0.05 + 1e-9) << "N = " << n << ": the document's row";
}

// "tuned, held-out seeds 6–15" (run after the configuration was chosen on seeds 1–5): 89.0,
// 49.0, 29.0, 26.0, 20.2, every run completed. Seeds 1–5 are the test above.
class TunedHeldOut : public ::testing::TestWithParam<int> {};

TEST_P(TunedHeldOut, RowOfSeedsSixToFifteen) {
  const std::array<Row, 5> doc = {{{89.0, 10}, {49.0, 10}, {29.0, 10}, {26.0, 10}, {20.2, 10}}};
  const int n = GetParam();
  expect_row(greedy_row(n, tuned_options(), 6, 10), doc[n - 1],
             "tuned, held-out, N = " + std::to_string(n));
}

// "N1" .. "N5" (snprintf: GCC 12's -Wrestrict misreads "N" + std::to_string here).
std::string robots_name(const ::testing::TestParamInfo<int>& info) {
  char name[16];
  std::snprintf(name, sizeof name, "N%d", info.param);
  return name;
}
INSTANTIATE_TEST_SUITE_P(Tuned, TunedGoal, ::testing::Range(1, 6), robots_name);
INSTANTIATE_TEST_SUITE_P(TunedStudy, TunedHeldOut, ::testing::Range(1, 6), robots_name);

}  // namespace
}  // namespace fieldcov::learner
