#pragma once
// Observation-based Q-learning (the paper's Algorithm 1 with the authors' exact schedule):
// epsilon is decayed before each episode, one exploration coin per joint step for all robots,
// greedy ties go to the first action (left, up, right, down), and after the joint step the
// robots update the one shared table in robot order.
//
// The loops are templates over the world (GridWorld now; any type with the same reset / step /
// observe interface) and the key width W, so the hot path has no virtual calls.
#include <chrono>
#include <utility>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/actions.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

/// How one episode is run.
struct EpisodeParams {
  double epsilon = 0.0;         ///< exploration probability of this episode
  bool learn = true;            ///< apply Q updates (false: pure evaluation, table untouched)
  std::int64_t max_steps = 100000;  ///< safety cap on joint steps
  double alpha = 0.01;
  double gamma = 0.6;
};

/// What one episode did.
struct EpisodeStats {
  int episode = 0;            ///< 1-based
  std::int64_t steps = 0;     ///< joint steps
  double reward = 0.0;        ///< summed over robots and steps
  double epsilon = 0.0;
  int covered = 0;            ///< target cells covered at the end
  int target = 0;             ///< target (reachable free) cells
  std::size_t q_states = 0;   ///< table states after the episode
  bool completed = false;     ///< every target cell covered within the cap
};

/// Index of the greedy action: the first maximal value in action order.
inline int greedy_action(const double* q, int actions) {
  int best = 0;
  for (int a = 1; a < actions; ++a) {
    if (q[a] > q[best]) best = a;
  }
  return best;
}

/// Runs one episode of `world` from reset, choosing actions epsilon-greedily from `table`.
/// `Cells` > 0 fixes the observation size at compile time (see GridWorld::observe).
template <int W, int Cells, class World>
EpisodeStats run_episode(const World& world, QTable<W>& table, typename World::State& state,
                         core::Rng& rng, const EpisodeParams& p) {
  const int n = world.robots();
  const int actions = world.actions();
  const QTable<W>& values = table;  // reads; kNone rows read as zeros
  world.reset(state);
  std::vector<std::uint32_t> cur(n), next(n);
  std::vector<env::Action> act(n);
  std::vector<double> reward(n);
  std::vector<typename QTable<W>::Key> keys(n);
  auto lookup = [&](int i) {
    const auto key = world.template observe<W, Cells>(state, i);
    return p.learn ? table.find_or_insert(key) : table.find(key);
  };
  for (int i = 0; i < n; ++i) cur[i] = lookup(i);

  EpisodeStats stats;
  stats.epsilon = p.epsilon;
  const double keep = 1.0 - p.alpha;
  bool done = world.is_done(state);
  while (!done && state.steps < p.max_steps) {
    // One coin for the whole team.
    if (p.epsilon > 0.0 && rng.uniform() < p.epsilon) {
      for (int i = 0; i < n; ++i) act[i] = static_cast<env::Action>(rng.below(actions));
    } else {
      for (int i = 0; i < n; ++i) act[i] = static_cast<env::Action>(greedy_action(values.row(cur[i]), actions));
    }
    done = world.step(state, act, reward);
    // All robots' keys first, then their lookups: the table misses of the robots overlap.
    for (int i = 0; i < n; ++i) {
      keys[i] = world.template observe<W, Cells>(state, i);
      table.prefetch(keys[i]);
    }
    for (int i = 0; i < n; ++i) {
      next[i] = p.learn ? table.find_or_insert(keys[i]) : values.find(keys[i]);
      values.prefetch_row(next[i]);
    }
    for (int i = 0; i < n; ++i) {
      stats.reward += reward[i];
      if (p.learn) {
        const double* nq = values.row(next[i]);
        double next_max = nq[0];
        for (int a = 1; a < actions; ++a) next_max = nq[a] > next_max ? nq[a] : next_max;
        double& q = table.row(cur[i])[static_cast<int>(act[i])];
        q = keep * q + p.alpha * (reward[i] + p.gamma * next_max);
      }
    }
    cur.swap(next);
  }
  stats.steps = state.steps;
  stats.covered = world.covered(state);
  stats.target = world.target_cells();
  stats.q_states = table.states();
  stats.completed = done;
  return stats;
}

/// Training settings (the scenario's [learner] section plus the run seed).
struct TrainOptions {
  core::LearnerSpec learner;
  std::uint64_t seed = 1;  ///< exploration seed
};

/// The outcome of a training run.
struct TrainResult {
  std::vector<EpisodeStats> episodes;
  std::int64_t moves = 0;        ///< robot-moves (robots x joint steps) in training
  double train_seconds = 0.0;    ///< wall time of the training loop alone
  EpisodeStats greedy;           ///< one greedy (epsilon = 0, no updates) episode after training
};

/// Calls f(std::integral_constant<int, Delta>) for a runtime radius 1..kMaxDelta, so loops can
/// be compiled for each observation size.
template <typename F>
decltype(auto) with_delta(int delta, F&& f) {
  switch (delta) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    default: FIELDCOV_ASSERT(delta == 6); return f(std::integral_constant<int, 6>{});
  }
}

/// Called after each training episode (progress bars, streaming output).
using EpisodeCallback = std::function<void(const EpisodeStats&)>;

/// Trains `table` on `world` for options.learner.episodes episodes.
template <int W, int Cells, class World>
TrainResult train(const World& world, QTable<W>& table, const TrainOptions& options,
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
    EpisodeStats s = run_episode<W, Cells>(world, table, state, rng, p);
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
  result.greedy = run_episode<W, Cells>(world, table, state, rng, greedy);
  result.greedy.episode = options.learner.episodes + 1;
  return result;
}

}  // namespace fieldcov::learner
