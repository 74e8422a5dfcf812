#include "learner/runner.h"

#include "learner/dispatch.h"

namespace fieldcov::learner {

namespace {

template <class World>
TrainResult train_any(const World& world, const TrainOptions& options, AnyQTable& table,
                      const EpisodeCallback& on_episode) {
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  if (options.variant.paper_loop()) {
    // The paper's loop, exactly as before the variants existed.
    FIELDCOV_ASSERT(table_design(table) == StateDesign::Observation);
    TrainOptions paper = options;
    paper.learner = options.variant.apply(options.learner);  // hyperparameters only
    return dispatch(world, table, [&](auto& q, auto cells) {
      return train<decltype(cells)::value>(world, q, paper, on_episode);
    });
  }
  if (table_design(table) != options.variant.state) {
    FIELDCOV_ASSERT(table_states(table) == 0);  // a fresh table of the other design
    table = make_qtable(world.delta(), world.actions(), options.variant.state);
  }
  return dispatch_design(world, table, [&](auto& q, auto cells, auto d) {
    constexpr int kCells = decltype(cells)::value;
    return with_keys<kCells, decltype(d)::value>(world, options.variant, [&](auto& keys) {
      return train_with<std::decay_t<decltype(keys)>, true>(world, q, options, keys, on_episode);
    });
  });
}

// One episode without learning at a fixed epsilon, with the keys of the table's design.
template <class World>
EpisodeStats evaluate(const World& world, AnyQTable& table, core::Rng& rng, double epsilon,
                      std::int64_t max_steps, const LearnerOptions& variant = {}) {
  EpisodeParams p;
  p.epsilon = epsilon;
  p.learn = false;
  p.max_steps = max_steps;
  if (table_design(table) == StateDesign::Observation) {
    return dispatch(world, table, [&](auto& q, auto cells) {
      typename World::State state;
      return run_episode<decltype(cells)::value>(world, q, state, rng, p);
    });
  }
  return dispatch_design(world, table, [&](auto& q, auto cells, auto d) {
    constexpr int kCells = decltype(cells)::value;
    return with_keys<kCells, decltype(d)::value>(world, variant, [&](auto& keys) {
      typename World::State state;
      return run_episode_with<std::decay_t<decltype(keys)>, false>(world, q, state, rng, p, keys);
    });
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

EpisodeStats evaluate_grid(const env::GridWorld& world, AnyQTable& table, core::Rng& rng,
                           double epsilon, std::int64_t max_steps, const LearnerOptions& variant) {
  return evaluate(world, table, rng, epsilon, max_steps, variant);
}

EpisodeStats evaluate_physics(const env::PhysicsCoverageWorld& world, AnyQTable& table,
                              core::Rng& rng, double epsilon, std::int64_t max_steps,
                              const LearnerOptions& variant) {
  return evaluate(world, table, rng, epsilon, max_steps, variant);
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

TableOneFigures table_one_figures(const std::vector<EpisodeStats>& episodes) {
  TableOneFigures f;
  f.long_run = episodes.size() > 500;
  double after = 0.0;
  int after_n = 0;
  for (const EpisodeStats& e : episodes) {
    f.steps_max = std::max(f.steps_max, e.steps);
    f.steps_min = f.steps_min == 0 ? e.steps : std::min(f.steps_min, e.steps);
    if (!f.long_run || e.episode > 500) {
      after += static_cast<double>(e.steps);
      ++after_n;
    }
  }
  f.steps_avg_after_500 = after_n > 0 ? after / after_n : 0.0;
  return f;
}

}  // namespace fieldcov::learner
