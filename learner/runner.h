#pragma once
// Non-template entry points: pick the key width for a radius and run the templated loops, on
// either world. The loops themselves (run_episode, train) are shared by both.
#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/options.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

/// The training settings of a run, for every command that trains (train, sweep, paper): the
/// named learner with the scenario's learner.state and the user's explicit keys
/// (learner_options), its hyperparameters applied to `spec`, the exploration seed, and the step
/// cap of the greedy episode after training.
TrainOptions make_train_options(const core::LearnerSpec& spec, LearnerName name,
                                std::span<const std::string> explicit_keys, std::uint64_t seed,
                                std::int64_t greedy_max_steps);

/// Trains a fresh table on the grid world. options.variant selects the loop: the paper's when
/// variant.paper_loop(), else the variant's state design and options (a fresh `table` of
/// another design is replaced by an empty one of variant.state).
TrainResult train_grid(const env::GridWorld& world, const TrainOptions& options, AnyQTable& table,
                       const EpisodeCallback& on_episode = {});

/// One greedy episode (epsilon 0, no updates) of `table` on the grid world.
EpisodeStats greedy_episode_grid(const env::GridWorld& world, AnyQTable& table,
                                 std::int64_t max_steps);

/// One episode without updates at exploration `epsilon`, with the keys of the table's design
/// (variant.direction_beyond_window is read for ObservationDirection tables).
EpisodeStats evaluate_grid(const env::GridWorld& world, AnyQTable& table, core::Rng& rng,
                           double epsilon, std::int64_t max_steps,
                           const LearnerOptions& variant = {});
/// The same on the physics world.
EpisodeStats evaluate_physics(const env::PhysicsCoverageWorld& world, AnyQTable& table,
                              core::Rng& rng, double epsilon, std::int64_t max_steps,
                              const LearnerOptions& variant = {});

/// One episode of uniformly random moves on the grid world (the baseline floor).
EpisodeStats random_episode_grid(const env::GridWorld& world, core::Rng& rng,
                                 std::int64_t max_steps);

/// Trains `table` on the physics world (same loop and table format as train_grid, so the table
/// runs in either world). Episode stats carry the physics metrics.
TrainResult train_physics(const env::PhysicsCoverageWorld& world, const TrainOptions& options,
                          AnyQTable& table, const EpisodeCallback& on_episode = {});

/// One greedy episode (epsilon 0, no updates) of `table` on the physics world; the table may
/// come from either world.
EpisodeStats greedy_episode_physics(const env::PhysicsCoverageWorld& world, AnyQTable& table,
                                    std::int64_t max_steps);

/// One episode of uniformly random moves on the physics world.
EpisodeStats random_episode_physics(const env::PhysicsCoverageWorld& world, core::Rng& rng,
                                    std::int64_t max_steps);

// The same entry points overloaded on the world, for code templated on it.
inline TrainResult train_on(const env::GridWorld& w, const TrainOptions& o, AnyQTable& t,
                            const EpisodeCallback& on_episode = {}) {
  return train_grid(w, o, t, on_episode);
}
inline TrainResult train_on(const env::PhysicsCoverageWorld& w, const TrainOptions& o, AnyQTable& t,
                            const EpisodeCallback& on_episode = {}) {
  return train_physics(w, o, t, on_episode);
}
inline EpisodeStats greedy_on(const env::GridWorld& w, AnyQTable& t, std::int64_t max_steps) {
  return greedy_episode_grid(w, t, max_steps);
}
inline EpisodeStats greedy_on(const env::PhysicsCoverageWorld& w, AnyQTable& t,
                              std::int64_t max_steps) {
  return greedy_episode_physics(w, t, max_steps);
}
inline EpisodeStats evaluate_on(const env::GridWorld& w, AnyQTable& t, core::Rng& rng,
                                double epsilon, std::int64_t max_steps) {
  return evaluate_grid(w, t, rng, epsilon, max_steps);
}
inline EpisodeStats evaluate_on(const env::PhysicsCoverageWorld& w, AnyQTable& t, core::Rng& rng,
                                double epsilon, std::int64_t max_steps) {
  return evaluate_physics(w, t, rng, epsilon, max_steps);
}
inline EpisodeStats random_on(const env::GridWorld& w, core::Rng& rng, std::int64_t max_steps) {
  return random_episode_grid(w, rng, max_steps);
}
inline EpisodeStats random_on(const env::PhysicsCoverageWorld& w, core::Rng& rng,
                              std::int64_t max_steps) {
  return random_episode_physics(w, rng, max_steps);
}

/// Step cap of an evaluation (or the greedy episode after training) when none is given. A greedy
/// policy may cycle without ever finishing; in the grid world a cycle to learner.max_steps costs
/// milliseconds, in the physics world every joint step is a simulated primitive, so there the cap
/// is at most 20 joint steps per cell to cover (far above any finishing episode).
inline std::int64_t default_eval_cap(const env::GridWorld&, const core::LearnerSpec& spec) {
  return spec.max_steps;
}
inline std::int64_t default_eval_cap(const env::PhysicsCoverageWorld& w,
                                     const core::LearnerSpec& spec) {
  return std::min<std::int64_t>(spec.max_steps, 20LL * std::max(1, w.target_cells()));
}

/// The paper's Table I figures of a training run.
struct TableOneFigures {
  std::int64_t steps_max = 0;
  std::int64_t steps_min = 0;
  double steps_avg_after_500 = 0.0;  ///< mean over episodes after the 500th (all, if fewer)
  bool long_run = false;             ///< more than 500 episodes
};
TableOneFigures table_one_figures(const std::vector<EpisodeStats>& episodes);

}  // namespace fieldcov::learner
