#include "learner/runner.h"

namespace fieldcov::learner {

namespace {

// Runs f(table of the right width, constant key cells) for the world's radius.
template <typename F>
decltype(auto) dispatch(const env::GridWorld& world, AnyQTable& table, F&& f) {
  FIELDCOV_ASSERT(table_delta(table) == world.delta());
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  return with_delta(world.delta(), [&](auto delta) {
    constexpr int kDelta = decltype(delta)::value;
    constexpr int W = discretizer::key_words(kDelta);
    constexpr auto cells = std::integral_constant<int, discretizer::key_cells(kDelta)>{};
    return world.actions() == 4 ? f(std::get<QTable<W, 4>>(table), cells)
                                : f(std::get<QTable<W, 8>>(table), cells);
  });
}

}  // namespace

TrainResult train_grid(const env::GridWorld& world, const TrainOptions& options, AnyQTable& table,
                       const EpisodeCallback& on_episode) {
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  return dispatch(world, table, [&](auto& q, auto cells) {
    return train<decltype(cells)::value>(world, q, options, on_episode);
  });
}

EpisodeStats greedy_episode_grid(const env::GridWorld& world, AnyQTable& table,
                                 std::int64_t max_steps) {
  return dispatch(world, table, [&](auto& q, auto cells) {
    core::Rng unused(0, "greedy");
    env::GridState state;
    EpisodeParams p;
    p.epsilon = 0.0;
    p.learn = false;
    p.max_steps = max_steps;
    return run_episode<decltype(cells)::value>(world, q, state, unused, p);
  });
}

EpisodeStats random_episode_grid(const env::GridWorld& world, core::Rng& rng,
                                 std::int64_t max_steps) {
  // Epsilon 1 on an empty, never-updated table: every joint step is uniformly random.
  AnyQTable empty = make_qtable(world.delta(), world.actions());
  return dispatch(world, empty, [&](auto& q, auto cells) {
    env::GridState state;
    EpisodeParams p;
    p.epsilon = 1.0;
    p.learn = false;
    p.max_steps = max_steps;
    return run_episode<decltype(cells)::value>(world, q, state, rng, p);
  });
}

}  // namespace fieldcov::learner
