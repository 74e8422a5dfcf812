#pragma once
// Observation-based Q-learning (the paper's Algorithm 1 with the authors' exact schedule):
// epsilon is decayed before each episode, one exploration coin per joint step for all robots,
// greedy ties go to the first action (left, up, right, down), and after the joint step the
// robots update the one shared table in robot order.
//
// The loops are templates over the world (GridWorld, PhysicsCoverageWorld: any type with the same
// reset / step / observe interface) and the key width W, so the hot path has no virtual calls.
#include <chrono>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/actions.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

/// How one episode is run.
struct EpisodeParams {
  double epsilon = 0.0;             ///< exploration probability of this episode
  bool learn = true;                ///< apply Q updates (false: pure evaluation, table untouched)
  std::int64_t max_steps = 100000;  ///< safety cap on joint steps
  double alpha = 0.01;
  double gamma = 0.6;
};

/// What one episode did.
struct EpisodeStats {
  int episode = 0;         ///< 1-based
  std::int64_t steps = 0;  ///< joint steps
  double reward = 0.0;     ///< summed over robots and steps
  double epsilon = 0.0;
  int covered = 0;           ///< target cells covered at the end
  int target = 0;            ///< target (reachable free) cells
  std::size_t q_states = 0;  ///< table states after the episode
  bool completed = false;    ///< every target cell covered within the cap
  // Physics metrics (filled by worlds with a metrics(state) hook; zero and `physics` false in
  // the grid world).
  bool physics = false;                ///< the fields below were filled
  double sim_time_s = 0.0;             ///< simulated seconds
  std::int64_t collisions = 0;         ///< robot-robot and robot-field contact begins
  double energy_j = 0.0;               ///< actuator work, joules
  std::int64_t failed_primitives = 0;  ///< primitives that did not arrive
};

/// Index of the greedy action: the first maximal value in action order.
inline int greedy_action(const double* q, int actions) {
  // Written for conditional moves: the branchy form mispredicted on every other state.
  int best = 0;
  double value = q[0];
  for (int a = 1; a < actions; ++a) {
    const bool better = q[a] > value;
    best = better ? a : best;
    value = better ? q[a] : value;
  }
  return best;
}

/// Runs one episode of `world` from reset, choosing actions epsilon-greedily from `table`.
/// `Cells` > 0 fixes the observation size at compile time (see GridWorld::observe).
template <int Cells, int W, int A, class World>
EpisodeStats run_episode(const World& world, QTable<W, A>& table, typename World::State& state,
                         core::Rng& rng, const EpisodeParams& p) {
  using Table = QTable<W, A>;
  using Row = typename Table::Row;
  using Key = typename Table::Key;
  const int n = world.robots();
  FIELDCOV_ASSERT(world.actions() == A);
  world.reset(state);
  // Per robot: the key and row of its current and next state. Rows live in the table's slots;
  // in evaluation (no learning) unseen states point at the table's shared zero row, never written.
  std::vector<Key> cur_key(n), next_key(n);
  std::vector<Row*> cur(n), next(n);
  std::vector<env::Action> act(n);
  std::vector<double> reward(n);
  auto row_of = [&](const Key& k) -> Row* {
    return p.learn ? table.find_or_insert(k) : const_cast<Row*>(std::as_const(table).find(k));
  };
  for (int i = 0; i < n; ++i) cur_key[i] = world.template observe<W, Cells>(state, i);
  for (int i = 0; i < n; ++i) cur[i] = row_of(cur_key[i]);
  if (p.learn) {  // inserting a later robot's row may have moved an earlier one
    for (int i = 0; i < n; ++i) cur[i] = table.find_or_insert(cur_key[i]);
  }

  EpisodeStats stats;
  stats.epsilon = p.epsilon;
  const double keep = 1.0 - p.alpha;
  bool done = world.is_done(state);
  while (!done && state.steps < p.max_steps) {
    // One coin for the whole team.
    if (p.epsilon > 0.0 && rng.uniform() < p.epsilon) {
      for (int i = 0; i < n; ++i) act[i] = static_cast<env::Action>(rng.below(A));
    } else {
      for (int i = 0; i < n; ++i)
        act[i] = static_cast<env::Action>(greedy_action(cur[i]->data(), A));
    }
    done = world.step(state, act, reward);
    // All robots' keys first, then their lookups: the table misses of the robots overlap.
    for (int i = 0; i < n; ++i) {
      next_key[i] = world.template observe<W, Cells>(state, i);
      table.prefetch(next_key[i]);
    }
    const std::size_t capacity = table.capacity();
    for (int i = 0; i < n; ++i) next[i] = row_of(next_key[i]);
    if (table.capacity() != capacity) {
      // The table grew and moved its rows: find them again (rare: once per doubling).
      for (int i = 0; i < n; ++i) {
        cur[i] = table.find_or_insert(cur_key[i]);
        next[i] = table.find_or_insert(next_key[i]);
      }
    }
    for (int i = 0; i < n; ++i) {
      stats.reward += reward[i];
      if (p.learn) {
        // Robots update in order; a row updated by an earlier robot is read as updated.
        const Row& nq = *next[i];
        double next_max = nq[0];
        for (int a = 1; a < A; ++a) next_max = nq[a] > next_max ? nq[a] : next_max;
        double& q = (*cur[i])[static_cast<int>(act[i])];
        q = keep * q + p.alpha * (reward[i] + p.gamma * next_max);
      }
    }
    cur.swap(next);
    cur_key.swap(next_key);
  }
  stats.steps = state.steps;
  stats.covered = world.covered(state);
  stats.target = world.target_cells();
  stats.q_states = table.states();
  stats.completed = done;
  if constexpr (requires { world.metrics(state); }) {
    const auto& m = world.metrics(state);
    stats.physics = true;
    stats.sim_time_s = m.sim_time_s;
    stats.collisions = m.collisions;
    stats.energy_j = m.energy_j;
    stats.failed_primitives = m.failed_primitives;
  }
  return stats;
}

/// Training settings (the scenario's [learner] section plus the run seed).
struct TrainOptions {
  core::LearnerSpec learner;
  std::uint64_t seed = 1;  ///< exploration seed
  /// Step cap of the greedy episode after training; 0: learner.max_steps. (A greedy policy can
  /// cycle forever; in the physics world every joint step costs real simulation time.)
  std::int64_t greedy_max_steps = 0;
};

/// The outcome of a training run.
struct TrainResult {
  std::vector<EpisodeStats> episodes;
  std::int64_t moves = 0;      ///< robot-moves (robots x joint steps) in training
  double train_seconds = 0.0;  ///< wall time of the training loop alone
  EpisodeStats greedy;         ///< one greedy (epsilon = 0, no updates) episode after training
};

/// Calls f(std::integral_constant<int, Delta>) for a runtime radius 1..kMaxDelta, so loops can
/// be compiled for each observation size.
template <typename F>
decltype(auto) with_delta(int delta, F&& f) {
  switch (delta) {
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    case 5:
      return f(std::integral_constant<int, 5>{});
    default:
      FIELDCOV_ASSERT(delta == 6);
      return f(std::integral_constant<int, 6>{});
  }
}

/// Called after each training episode (progress bars, streaming output).
using EpisodeCallback = std::function<void(const EpisodeStats&)>;

/// Trains `table` on `world` for options.learner.episodes episodes.
template <int Cells, int W, int A, class World>
TrainResult train(const World& world, QTable<W, A>& table, const TrainOptions& options,
                  const EpisodeCallback& on_episode = {}) {
  TrainResult result;
  core::Rng rng(options.seed, "exploration");
  typename World::State state;
  EpisodeParams p;
  p.alpha = options.learner.alpha;
  p.gamma = options.learner.gamma;
  p.max_steps = options.learner.max_steps;
  p.learn = true;
  double epsilon = options.learner.epsilon;
  result.episodes.reserve(static_cast<std::size_t>(options.learner.episodes));
  const auto t0 = std::chrono::steady_clock::now();
  for (int e = 1; e <= options.learner.episodes; ++e) {
    epsilon *= options.learner.decay;  // decayed before the episode: episode 1 uses 0.792
    p.epsilon = epsilon;
    EpisodeStats s = run_episode<Cells>(world, table, state, rng, p);
    s.episode = e;
    result.moves += s.steps * world.robots();
    result.episodes.push_back(s);
    if (on_episode) on_episode(result.episodes.back());
  }
  result.train_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EpisodeParams greedy = p;
  greedy.epsilon = 0.0;
  greedy.learn = false;
  if (options.greedy_max_steps > 0) greedy.max_steps = options.greedy_max_steps;
  result.greedy = run_episode<Cells>(world, table, state, rng, greedy);
  result.greedy.episode = options.learner.episodes + 1;
  return result;
}

}  // namespace fieldcov::learner
