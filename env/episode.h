#pragma once
// What one episode did, in any coverage world, and the end-of-episode bookkeeping every episode
// loop shares (the learner's, the baselines', the recorder's).
#include <cstddef>
#include <cstdint>

#include "env/world.h"

namespace fieldcov::env {

/// What one episode did.
struct EpisodeStats {
  int episode = 0;         ///< 1-based
  std::int64_t steps = 0;  ///< joint steps
  double reward = 0.0;     ///< summed over robots and steps
  double epsilon = 0.0;
  int covered = 0;           ///< target cells covered at the end
  int target = 0;            ///< target (reachable free) cells
  std::size_t q_states = 0;  ///< table states after the episode (0 without a table)
  bool completed = false;    ///< every target cell covered within the cap
  // Physics metrics (filled by worlds with a metrics(state) hook, MetricWorld; zero and
  // `physics` false in the grid world).
  bool physics = false;                ///< the fields below were filled
  double sim_time_s = 0.0;             ///< simulated seconds
  std::int64_t collisions = 0;         ///< robot-robot and robot-field contact begins
  double energy_j = 0.0;               ///< actuator work, joules
  std::int64_t failed_primitives = 0;  ///< primitives that did not arrive
  // A greedy grid-world episode whose whole state repeated (learner/qlearning.h): it stopped at
  // cycle_after joint steps, its state recurring every cycle_period steps (0: no cycle found).
  std::int64_t cycle_after = 0;
  std::int64_t cycle_period = 0;
};

/// Fills the end-of-episode fields of `stats` from `world` in `state`: steps, coverage, `done`,
/// and the physics metrics of a MetricWorld (any episode loop's tail).
template <CoverageWorld World>
void finish_episode_stats(const World& world, const typename World::State& state, bool done,
                          EpisodeStats& stats) {
  stats.steps = state.steps;
  stats.covered = world.covered(state);
  stats.target = world.target_cells();
  stats.completed = done;
  if constexpr (MetricWorld<World>) {
    const auto& m = world.metrics(state);
    stats.physics = true;
    stats.sim_time_s = m.sim_time_s;
    stats.collisions = m.collisions;
    stats.energy_j = m.energy_j;
    stats.failed_primitives = m.failed_primitives;
  }
}

}  // namespace fieldcov::env
