#pragma once
// Non-template entry points: pick the key width for a radius and run the templated loops, on
// either world. The loops themselves (run_episode, train) are shared by both.
#include <cstdint>

#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

/// Trains a fresh table on the grid world. options.variant selects the loop: the paper's when
/// variant.paper_loop(), else the variant's state design and options (a fresh `table` of
/// another design is replaced by an empty one of variant.state).
TrainResult train_grid(const env::GridWorld& world, const TrainOptions& options, AnyQTable& table,
                       const EpisodeCallback& on_episode = {});

/// One greedy episode (epsilon 0, no updates) of `table` on the grid world.
EpisodeStats greedy_episode_grid(const env::GridWorld& world, AnyQTable& table,
                                 std::int64_t max_steps);

/// One episode without updates at exploration `epsilon`, with the keys of the table's design
/// (variant.direction_beyond_window is read for ObservationDirection tables). Tuned tables are
/// evaluated with epsilon = tuned_options().eval_epsilon.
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

}  // namespace fieldcov::learner
