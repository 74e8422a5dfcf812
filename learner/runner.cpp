#include "learner/runner.h"

namespace fieldcov::learner {

namespace {

// Runs f(table of the right width, constant key cells) for the world's radius.
template <class World, typename F>
decltype(auto) dispatch(const World& world, AnyQTable& table, F&& f) {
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

template <class World>
TrainResult train_any(const World& world, const TrainOptions& options, AnyQTable& table,
                      const EpisodeCallback& on_episode) {
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  return dispatch(world, table, [&](auto& q, auto cells) {
    return train<decltype(cells)::value>(world, q, options, on_episode);
  });
}

// One episode without learning at a fixed epsilon.
template <class World>
EpisodeStats evaluate(const World& world, AnyQTable& table, core::Rng& rng, double epsilon,
                      std::int64_t max_steps) {
  return dispatch(world, table, [&](auto& q, auto cells) {
    typename World::State state;
    EpisodeParams p;
    p.epsilon = epsilon;
    p.learn = false;
    p.max_steps = max_steps;
    return run_episode<decltype(cells)::value>(world, q, state, rng, p);
  });
}

template <class World>
EpisodeStats greedy_any(const World& world, AnyQTable& table, std::int64_t max_steps) {
  core::Rng unused(0, "greedy");  // epsilon 0 draws nothing
  return evaluate(world, table, unused, 0.0, max_steps);
}

template <class World>
EpisodeStats random_any(const World& world, core::Rng& rng, std::int64_t max_steps) {
  // Epsilon 1 on an empty table: every joint step is uniformly random.
  AnyQTable empty = make_qtable(world.delta(), world.actions());
  return evaluate(world, empty, rng, 1.0, max_steps);
}

}  // namespace

TrainResult train_grid(const env::GridWorld& world, const TrainOptions& options, AnyQTable& table,
                       const EpisodeCallback& on_episode) {
  return train_any(world, options, table, on_episode);
}

EpisodeStats greedy_episode_grid(const env::GridWorld& world, AnyQTable& table,
                                 std::int64_t max_steps) {
  return greedy_any(world, table, max_steps);
}

EpisodeStats random_episode_grid(const env::GridWorld& world, core::Rng& rng,
                                 std::int64_t max_steps) {
  return random_any(world, rng, max_steps);
}

TrainResult train_physics(const env::PhysicsCoverageWorld& world, const TrainOptions& options,
                          AnyQTable& table, const EpisodeCallback& on_episode) {
  return train_any(world, options, table, on_episode);
}

EpisodeStats greedy_episode_physics(const env::PhysicsCoverageWorld& world, AnyQTable& table,
                                    std::int64_t max_steps) {
  return greedy_any(world, table, max_steps);
}

EpisodeStats random_episode_physics(const env::PhysicsCoverageWorld& world, core::Rng& rng,
                                    std::int64_t max_steps) {
  return random_any(world, rng, max_steps);
}

}  // namespace fieldcov::learner
