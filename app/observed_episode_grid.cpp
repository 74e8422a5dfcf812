#include "app/observed_episode.h"
#include "learner/designs.h"

// The watched episode in the grid world (own translation unit: see app/observed_episode.h).
namespace fieldcov::app {

learner::EpisodeStats observed_episode(
    const env::GridWorld& world, learner::AnyQTable& table, core::Rng& rng, double epsilon,
    std::int64_t max_steps, const StateFn<env::GridWorld>& on_state) {
  const RecordingWorld<env::GridWorld> rw{world, on_state, nullptr};
  return learner::evaluate_table(rw, table, rng, epsilon, max_steps);
}

}  // namespace fieldcov::app
