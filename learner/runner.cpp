#include "learner/runner.h"

#include "learner/designs.h"

namespace fieldcov::learner {

namespace {

template <env::CoverageWorld World>
EpisodeStats greedy_any(const World& world, AnyQTable& table, std::int64_t max_steps) {
  core::Rng unused(0, "greedy");  // epsilon 0 draws nothing
  return evaluate_table(world, table, unused, 0.0, max_steps);
}

template <env::CoverageWorld World>
EpisodeStats random_any(const World& world, core::Rng& rng, std::int64_t max_steps) {
  // Epsilon 1 on an empty table: every joint step is uniformly random.
  AnyQTable empty = make_qtable(world.delta(), world.actions());
  return evaluate_table(world, empty, rng, 1.0, max_steps);
}

}  // namespace

TrainOptions make_train_options(const core::LearnerSpec& spec, LearnerName name,
                                std::span<const std::string> explicit_keys, std::uint64_t seed,
                                std::int64_t greedy_max_steps) {
  TrainOptions options;
  options.variant = learner_options(spec, name, explicit_keys);
  options.learner = options.variant.apply(spec);
  options.seed = seed;
  options.greedy_max_steps = greedy_max_steps;
  return options;
}

TrainResult train_grid(const env::GridWorld& world, const TrainOptions& options, AnyQTable& table,
                       const EpisodeCallback& on_episode) {
  return train_table(world, options, table, on_episode);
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
  return evaluate_table(world, table, rng, epsilon, max_steps, variant);
}

EpisodeStats evaluate_physics(const env::PhysicsCoverageWorld& world, AnyQTable& table,
                              core::Rng& rng, double epsilon, std::int64_t max_steps,
                              const LearnerOptions& variant) {
  return evaluate_table(world, table, rng, epsilon, max_steps, variant);
}

TrainResult train_physics(const env::PhysicsCoverageWorld& world, const TrainOptions& options,
                          AnyQTable& table, const EpisodeCallback& on_episode) {
  return train_table(world, options, table, on_episode);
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
