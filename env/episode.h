#pragma once
// What one episode did, in any coverage world, and the end-of-episode bookkeeping every episode
// loop shares (the learner's, the baselines', the recorder's).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "env/realism.h"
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
  double turn_time_s = 0.0;            ///< robot-seconds turning in place (differential drive)
  double turn_energy_j = 0.0;          ///< turning's share of energy_j, joules
  // A greedy grid-world episode whose whole state repeated (learner/qlearning.h): it stopped at
  // cycle_after joint steps, its state recurring every cycle_period steps (0: no cycle found).
  std::int64_t cycle_after = 0;
  std::int64_t cycle_period = 0;
  // Study metrics (issue 15, env/realism.h): filled, and `detail` true, by a world whose
  // detailed() is on ([failures], [communication] with a finite range, or [metrics] detail).
  bool detail = false;
  std::int64_t redundant_cells = 0;  ///< target cells covered more than once (visit count > 1)
  std::vector<double> path;          ///< per robot: cells moved (grid) or metres (physics)
  std::vector<std::int64_t> idle;    ///< per robot: joint steps alive without leaving its cell
  MoveFailures move_failures;        ///< refused (grid) or failed (physics) moves by cause
  std::int64_t messages = 0;         ///< communication messages sent
  std::int64_t bytes = 0;            ///< communication bytes sent
  int failed_robots = 0;             ///< robots failed ([failures])
  int lost_cells = 0;                ///< uncovered target cells the survivors could not reach
  std::vector<CoveragePoint> trace;  ///< covered cells after reset and every joint step
};

/// The path lengths of `e` summed over robots.
inline double total_path(const EpisodeStats& e) {
  double sum = 0.0;
  for (double p : e.path) sum += p;
  return sum;
}
/// The idle joint steps of `e` summed over robots.
inline std::int64_t total_idle(const EpisodeStats& e) {
  std::int64_t sum = 0;
  for (std::int64_t i : e.idle) sum += i;
  return sum;
}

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
    if constexpr (requires { m.turn_time_s; }) {
      stats.turn_time_s = m.turn_time_s;
      stats.turn_energy_j = m.turn_energy_j;
    }
  }
  if constexpr (requires {
                  world.detailed();
                  state.study;
                  state.failures;
                  state.lost;
                }) {
    if (world.detailed()) {
      stats.detail = true;
      const auto& map = world.map();
      std::int64_t redundant = 0;
      for (int r = 0; r < map.rows; ++r) {
        for (int c = 0; c < map.cols; ++c) {
          if (!world.target_mask()[static_cast<std::size_t>(map.index({c, r}))]) continue;
          redundant += state.visits[static_cast<std::size_t>(world.to_padded({c, r}))] > 1;
        }
      }
      stats.redundant_cells = redundant;
      stats.path = state.study.path;
      stats.idle = state.study.idle;
      stats.move_failures = state.study.failures;
      stats.messages = state.study.messages;
      stats.bytes = state.study.bytes;
      stats.failed_robots = state.failures;
      stats.lost_cells = state.lost;
      stats.trace = state.study.trace;
    }
  }
}

}  // namespace fieldcov::env
