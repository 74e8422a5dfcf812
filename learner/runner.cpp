#include "learner/runner.h"

namespace fieldcov::learner {

TrainResult train_grid(const env::GridWorld& world, const TrainOptions& options, AnyQTable& table,
                       const EpisodeCallback& on_episode) {
  FIELDCOV_ASSERT(table_delta(table) == world.delta());
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  return std::visit(
      [&](auto& q) {
        constexpr int W = std::decay_t<decltype(q)>::kWords;
        return train<W>(world, q, options, on_episode);
      },
      table);
}

EpisodeStats greedy_episode_grid(const env::GridWorld& world, AnyQTable& table,
                                 std::int64_t max_steps) {
  FIELDCOV_ASSERT(table_delta(table) == world.delta());
  return std::visit(
      [&](auto& q) {
        constexpr int W = std::decay_t<decltype(q)>::kWords;
        core::Rng unused(0, "greedy");
        env::GridState state;
        EpisodeParams p;
        p.epsilon = 0.0;
        p.learn = false;
        p.max_steps = max_steps;
        return run_episode<W>(world, q, state, unused, p);
      },
      table);
}

EpisodeStats random_episode_grid(const env::GridWorld& world, core::Rng& rng,
                                 std::int64_t max_steps) {
  // Epsilon 1 on an empty, never-updated table: every joint step is uniformly random.
  AnyQTable dummy = make_qtable(world.delta(), world.actions());
  return std::visit(
      [&](auto& q) {
        constexpr int W = std::decay_t<decltype(q)>::kWords;
        env::GridState state;
        EpisodeParams p;
        p.epsilon = 1.0;
        p.learn = false;
        p.max_steps = max_steps;
        return run_episode<W>(world, q, state, rng, p);
      },
      dummy);
}

}  // namespace fieldcov::learner
