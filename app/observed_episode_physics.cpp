#include "app/observed_episode.h"
#include "learner/designs.h"

// The watched episode in the physics world (own translation unit: see app/observed_episode.h).
namespace fieldcov::app {

learner::EpisodeStats observed_episode(
    const env::PhysicsCoverageWorld& world, learner::AnyQTable& table, core::Rng& rng, double epsilon,
    std::int64_t max_steps, const StateFn<env::PhysicsCoverageWorld>& on_state,
    const StateFn<env::PhysicsCoverageWorld>* on_physics_step) {
  const RecordingWorld<env::PhysicsCoverageWorld> rw{world, on_state, on_physics_step};
  return learner::evaluate_table(rw, table, rng, epsilon, max_steps);
}

}  // namespace fieldcov::app
