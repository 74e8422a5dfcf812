// Does a table generalise? The README's claim, at a size CI affords: a table trained with the
// tuned learner on one layout of scenarios/random-12x12.toml (the paper's generator, N = 3,
// delta = 2) completes layouts it never saw, greedily, in about the frontier baseline's steps or
// fewer; the paper's learner does not carry over. The README's table measured 50 unseen layouts
// (seeds 100000-100049, cap 5000): tuned 50/50 in 35.2 steps on average (trained on one layout or
// on 200), frontier 38.2, planner 30.5, the paper's learner 0/50.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "baselines/baseline.h"
#include "core/layout.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "learner/runner.h"
#include "support/study.h"

namespace fieldcov::learner {
namespace {

using testing::Row;
using testing::Tally;

constexpr std::uint64_t kFirstUnseen = 100000;  // the README's held-out layout seeds
constexpr int kUnseen = 20;                     // of its 50
constexpr std::int64_t kCap = 5000;             // the README's step cap

core::Scenario random_field() {
  return core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/random-12x12.toml");
}

// The scenario's own layout (seed 1111, never one of the unseen ones), trained with `variant`.
AnyQTable trained_on_one_layout(const LearnerOptions& variant, std::uint64_t seed) {
  const core::Scenario s = random_field();
  const env::GridWorld world(s);
  TrainOptions o;
  o.learner = s.learner;
  o.seed = seed;
  o.greedy_max_steps = kCap;
  o.variant = variant;
  AnyQTable table = make_qtable(world.delta(), world.actions());
  train_grid(world, o, table);
  return table;
}

// Greedy episodes of `table` on the unseen layouts.
Row greedy_on_unseen(AnyQTable& table) {
  const core::Scenario base = random_field();
  Tally t;
  for (int l = 0; l < kUnseen; ++l) {
    const env::GridWorld world(core::with_layout_seed(base, kFirstUnseen + l));
    const auto g = greedy_episode_grid(world, table, kCap);
    t.add(g);
    if (g.completed) {
      EXPECT_GE(g.steps, world.bounds().parity) << "layout " << kFirstUnseen + l;
    }
  }
  return t.row();
}

Row baseline_on_unseen(baselines::BaselineKind kind) {
  const core::Scenario base = random_field();
  Tally t;
  for (int l = 0; l < kUnseen; ++l) {
    const env::GridWorld world(core::with_layout_seed(base, kFirstUnseen + l));
    const auto e = baselines::baseline_episode(world, kind, kCap);
    EXPECT_TRUE(e.completed) << "layout " << kFirstUnseen + l;
    t.add(e);
  }
  return t.row();
}

TEST(Generalisation, TunedTableFromOneLayoutCompletesUnseenLayouts) {
  const Row frontier = baseline_on_unseen(baselines::BaselineKind::Frontier);
  const Row planner = baseline_on_unseen(baselines::BaselineKind::Planner);
  for (const std::uint64_t seed : {1, 2}) {
    AnyQTable table = trained_on_one_layout(tuned_options(), seed);
    const Row tuned = greedy_on_unseen(table);
    std::printf("seed %llu: tuned %d/%d in %.2f steps; frontier %.2f, planner %.2f\n",
                static_cast<unsigned long long>(seed), tuned.completed, kUnseen, tuned.mean,
                frontier.mean, planner.mean);
    EXPECT_EQ(tuned.completed, kUnseen) << "seed " << seed;
    // On the README's 50 layouts the tuned table was 8 % faster than the frontier (35.2 against
    // 38.2) and 15 % slower than the planner, which knows the field (30.5): it must at least
    // match the frontier, and the planner's full knowledge stays out of its reach.
    EXPECT_LE(tuned.mean, frontier.mean) << "seed " << seed;
    EXPECT_GE(tuned.mean, planner.mean) << "seed " << seed;
  }
}

TEST(Generalisation, PaperTableFromOneLayoutDoesNotCarryOver) {
  // A state never seen in training has an all-zero row: the greedy tie says "left", and a robot
  // whose left is blocked never moves again. The README measured 0 of 50 completed.
  AnyQTable table = trained_on_one_layout(paper_options(), 1);
  EXPECT_EQ(greedy_on_unseen(table).completed, 0);
}

}  // namespace
}  // namespace fieldcov::learner
