#pragma once
// Resuming a training run, checked against the run that was never stopped: shared by the
// checkpoint tests and the Q-table cap's.
#include <gtest/gtest.h>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>

#include "learner/checkpoint.h"
#include "learner/qtable.h"
#include "learner/runner.h"

namespace fieldcov::testing {

/// Expects every field of two episodes' stats to be equal.
inline void expect_same_episode(const env::EpisodeStats& x, const env::EpisodeStats& y) {
  EXPECT_EQ(x.episode, y.episode);
  EXPECT_EQ(x.steps, y.steps);
  EXPECT_EQ(x.reward, y.reward);
  EXPECT_EQ(x.epsilon, y.epsilon);
  EXPECT_EQ(x.covered, y.covered);
  EXPECT_EQ(x.q_states, y.q_states);
  EXPECT_EQ(x.completed, y.completed);
  EXPECT_EQ(x.sim_time_s, y.sim_time_s);
  EXPECT_EQ(x.collisions, y.collisions);
  EXPECT_EQ(x.energy_j, y.energy_j);
  EXPECT_EQ(x.failed_primitives, y.failed_primitives);
  EXPECT_EQ(x.cycle_after, y.cycle_after);
}

// Trains `world` for the options' episodes straight, and again stopped after each of `stops`
// (a checkpoint written there, read back from its bytes, the run continued from it): both end
// with the same episodes, table bytes and greedy episode.
template <class World>
void expect_resume_matches(const World& world, const learner::TrainOptions& options,
                           std::initializer_list<int> stops) {
  learner::AnyQTable straight = learner::make_qtable(world.delta(), world.actions());
  const learner::TrainResult want = learner::train_on(world, options, straight);
  ASSERT_FALSE(want.interrupted);

  std::optional<learner::Checkpoint> at;
  for (const int stop : stops) {
    learner::TrainOptions o = options;
    learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
    if (at) {
      table = std::move(at->table);
      o.control.resume = &at->progress;
    }
    std::string bytes;
    o.control.at_boundary = [&](const learner::TrainPoint& p) {
      if (p.done != stop) return false;
      bytes = learner::serialize_checkpoint("run\n", p, table);
      return true;
    };
    const learner::TrainResult part = learner::train_on(world, o, table);
    ASSERT_TRUE(part.interrupted);
    ASSERT_EQ(static_cast<int>(part.episodes.size()), stop);
    learner::Checkpoint next = learner::parse_checkpoint(bytes, "checkpoint.bin");
    EXPECT_EQ(next.run_text, "run\n");
    EXPECT_EQ(learner::serialize_qtable(next.table), learner::serialize_qtable(table));
    at.emplace(std::move(next));
  }
  learner::TrainOptions o = options;
  learner::AnyQTable table = std::move(at->table);
  o.control.resume = &at->progress;
  const learner::TrainResult got = learner::train_on(world, o, table);
  ASSERT_FALSE(got.interrupted);
  ASSERT_EQ(got.episodes.size(), want.episodes.size());
  for (std::size_t e = 0; e < want.episodes.size(); ++e) {
    SCOPED_TRACE("episode " + std::to_string(e + 1));
    expect_same_episode(got.episodes[e], want.episodes[e]);
  }
  EXPECT_EQ(got.moves, want.moves);
  expect_same_episode(got.greedy, want.greedy);
  EXPECT_EQ(learner::serialize_qtable(table), learner::serialize_qtable(straight));
}

}  // namespace fieldcov::testing
