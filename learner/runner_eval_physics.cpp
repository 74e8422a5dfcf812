#include "learner/runner.h"

#include "learner/designs.h"

// Evaluation episodes in the physics world (own translation unit: see runner_train_grid.cpp).
namespace fieldcov::learner {

EpisodeStats greedy_episode_physics(const env::PhysicsCoverageWorld& world, AnyQTable& table,
                                    std::int64_t max_steps) {
  return greedy_table(world, table, max_steps);
}

EpisodeStats random_episode_physics(const env::PhysicsCoverageWorld& world, core::Rng& rng,
                                    std::int64_t max_steps) {
  return random_table(world, rng, max_steps);
}

EpisodeStats evaluate_physics(const env::PhysicsCoverageWorld& world, AnyQTable& table,
                              core::Rng& rng, double epsilon, std::int64_t max_steps,
                              const LearnerOptions& variant) {
  return evaluate_table(world, table, rng, epsilon, max_steps, variant);
}

}  // namespace fieldcov::learner
