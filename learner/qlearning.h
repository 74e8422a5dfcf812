#pragma once
// Observation-based Q-learning (the paper's Algorithm 1 with the authors' exact schedule):
// epsilon is decayed before each episode, one exploration coin per joint step for all robots,
// greedy ties go to the first action (left, up, right, down), and after the joint step the
// robots update the one shared table in robot order.
//
// The loops are templates over the world (any env::CoverageWorld: GridWorld, PhysicsCoverageWorld,
// a layout cycle), the key maker (any learner::KeyMaker) and the key width W, so the hot path has
// no virtual calls.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/actions.h"
#include "env/episode.h"
#include "env/world.h"
#include "learner/options.h"
#include "learner/qtable.h"
#include "learner/state_keys.h"

namespace fieldcov::learner {

/// How one episode is run.
struct EpisodeParams {
  double epsilon = 0.0;             ///< exploration probability of this episode
  bool learn = true;                ///< apply Q updates (false: pure evaluation, table untouched)
  std::int64_t max_steps = 100000;  ///< safety cap on joint steps
  double alpha = 0.01;
  double gamma = 0.6;
  double q_init = 0.0;  ///< value of a new row (run_episode_with<Keys, true> only)
};

/// What one episode did (env/episode.h: episode results belong to the world, so the baselines
/// need not include the learner).
using env::EpisodeStats;
using env::finish_episode_stats;

namespace detail {
/// Greedy choice among q[0], ..., q[N - 1] (N a power of two): the first maximal one, as a
/// tournament of pairs whose left side wins ties. Its index and value.
struct Choice {
  int index;
  double value;
};
template <int N>
[[gnu::always_inline]] inline Choice first_max(const double* q) {
  if constexpr (N == 1) {
    return {0, q[0]};
  } else {
    const Choice left = first_max<N / 2>(q);
    Choice right = first_max<N / 2>(q + N / 2);
    right.index += N / 2;
    // Masks and a maximum, not `take_right ? ... : ...`, which GCC compiles to a branch.
    const int take_right = -static_cast<int>(right.value > left.value);  // all ones or zero
    return {left.index ^ ((left.index ^ right.index) & take_right),
            right.value > left.value ? right.value : left.value};
  }
}
}  // namespace detail

/// Index of the greedy action: the first maximal value in action order.
inline int greedy_action(const double* q, int actions) {
  // Which action is greedy is unpredictable from state to state: the 4 and 8 action cases are
  // a branch-free tournament (compares, masks, maxima), not a loop GCC compiles to branches.
  if (actions == 4) return detail::first_max<4>(q).index;
  if (actions == 8) return detail::first_max<8>(q).index;
  int best = 0;
  for (int a = 1; a < actions; ++a) best = q[a] > q[best] ? a : best;
  return best;
}

/// Table size (slots) beyond which the learning loop prefetches the robots' next slots: about
/// the size of a last-level cache (2^19 slots: 20 MiB at delta <= 2 with four actions).
inline constexpr std::size_t kPrefetchSlots = std::size_t{1} << 19;

namespace detail {
/// run_episode_with's loop, compiled apart for learning and evaluation (kLearn is p.learn).
template <class Keys, bool kInit, bool kLearn, int W, int A, env::CoverageWorld World>
requires KeyMaker<Keys, World> EpisodeStats episode_loop(const World& world, QTable<W, A>& table,
                                                         typename World::State& state,
                                                         core::Rng& rng, const EpisodeParams& p,
                                                         Keys& keys) {
  using Table = QTable<W, A>;
  using Row = typename Table::Row;
  using Key = typename Table::Key;
  const int n = world.robots();
  FIELDCOV_ASSERT(world.actions() == A);
  world.reset(state);
  // Per robot: the key and row of its current and next state. Rows live in the table's slots;
  // in evaluation (no learning) unseen states point at a shared first row (the table's zero
  // row, or init_rows), never written.
  std::vector<Key> keys_storage(2 * static_cast<std::size_t>(n));
  std::vector<Row*> rows_storage(2 * static_cast<std::size_t>(n));
  std::vector<env::Action> act_storage(n);
  std::vector<double> reward_storage(n);
  // Raw pointers into the storage, held in registers (a vector's data pointer would be reloaded
  // after every store the compiler cannot prove unrelated).
  Key* cur_key = keys_storage.data();
  Key* next_key = cur_key + n;
  Row** cur = rows_storage.data();
  Row** next = cur + n;
  env::Action* const act = act_storage.data();
  double* const reward = reward_storage.data();
  // The first row of a state: p.q_init everywhere with kInit (else zeros), plus the prior of a
  // key maker that points a move (kPrior, kHeuristic: ClaimedDirectionKeys) on the move its
  // direction digit points along.
  // Evaluation reads it for unseen states without inserting.
  constexpr bool kClaimed = requires {
    Keys::kPrior;
    Keys::kHeuristic;
  };
  constexpr bool kInitRows = kInit || kClaimed;
  [[maybe_unused]] std::array<Row, kInitRows ? kDirections : 1> init_rows{};
  if constexpr (kInitRows) {
    for (int d = 0; d < kDirections; ++d) {
      init_rows[d].fill(kInit ? p.q_init : 0.0);
      if constexpr (kClaimed) {
        if (d > 0) init_rows[d][d - 1] += Keys::kPrior;
      }
    }
  }
  [[maybe_unused]] const int digit_word = kClaimed ? window_words(table.delta()) : 0;
  auto init_row = [&](const Key& k) -> const Row& {
    if constexpr (kClaimed) {
      return init_rows[k.w[digit_word]];
    } else {
      return init_rows[0];
    }
  };
  auto row_of = [&](const Key& k) -> Row* {
    if constexpr (kInitRows) {
      return kLearn ? table.find_or_insert(k, init_row(k))
                    : const_cast<Row*>(std::as_const(table).find_or(k, &init_row(k)));
    } else {
      return kLearn ? table.find_or_insert(k) : const_cast<Row*>(std::as_const(table).find(k));
    }
  };
  keys.prepare(world, state);
  for (int i = 0; i < n; ++i) cur_key[i] = keys.template key<W>(world, state, i);
  for (int i = 0; i < n; ++i) cur[i] = row_of(cur_key[i]);
  if constexpr (kLearn) {  // inserting a later robot's row may have moved an earlier one
    for (int i = 0; i < n; ++i) cur[i] = row_of(cur_key[i]);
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
      for (int i = 0; i < n; ++i) {
        if constexpr (kClaimed) {
          // Heuristically accelerated Q-learning: the pointed move gets a bonus in the choice.
          const auto digit = static_cast<int>(cur_key[i].w[digit_word]);
          Row biased = *cur[i];
          if (digit > 0) biased[digit - 1] += Keys::kHeuristic;
          act[i] = static_cast<env::Action>(greedy_action(biased.data(), A));
        } else {
          act[i] = static_cast<env::Action>(greedy_action(cur[i]->data(), A));
        }
      }
    }
    done = world.step(state, std::span<const env::Action>(act, static_cast<std::size_t>(n)),
                      std::span<double>(reward, static_cast<std::size_t>(n)));
    // All robots' keys first, then their lookups. A table beyond the cache (delta >= 3, or a
    // large one) gets its slots prefetched so that the robots' misses overlap; a table in cache
    // (delta <= 2 on the paper field) does not: the prefetch, a second hash and probe, would cost
    // more than it saves.
    keys.prepare(world, state);
    for (int i = 0; i < n; ++i) next_key[i] = keys.template key<W>(world, state, i);
    if (W > 1 || table.capacity() > kPrefetchSlots) {
      for (int i = 0; i < n; ++i) table.prefetch(next_key[i]);
    }
    const std::size_t capacity = table.capacity();
    for (int i = 0; i < n; ++i) next[i] = row_of(next_key[i]);
    if (table.capacity() != capacity) {
      // The table grew and moved its rows: find them again (rare: once per doubling).
      for (int i = 0; i < n; ++i) {
        cur[i] = row_of(cur_key[i]);
        next[i] = row_of(next_key[i]);
      }
    }
    for (int i = 0; i < n; ++i) {
      stats.reward += reward[i];
      if constexpr (kLearn) {
        // Robots update in order; a row updated by an earlier robot is read as updated.
        const Row& nq = *next[i];
        double next_max = nq[0];
        for (int a = 1; a < A; ++a) next_max = nq[a] > next_max ? nq[a] : next_max;
        double& q = (*cur[i])[static_cast<int>(act[i])];
        q = keep * q + p.alpha * (reward[i] + p.gamma * next_max);
      }
    }
    std::swap(cur, next);
    std::swap(cur_key, next_key);
  }
  finish_episode_stats(world, state, done, stats);
  stats.q_states = table.states();
  return stats;
}
}  // namespace detail

/// Runs one episode of `world` from reset, choosing actions epsilon-greedily from `table`, with
/// the state of each robot made by `keys` (learner/state_keys.h). With kInit, new rows start at
/// p.q_init instead of 0; with ClaimedDirectionKeys they also get its prior on the pointed move,
/// and greedy choices its heuristic bonus. run_episode is this loop with the paper's keys and
/// zero rows.
template <class Keys, bool kInit, int W, int A, env::CoverageWorld World>
requires KeyMaker<Keys, World> EpisodeStats run_episode_with(const World& world,
                                                             QTable<W, A>& table,
                                                             typename World::State& state,
                                                             core::Rng& rng, const EpisodeParams& p,
                                                             Keys& keys) {
  return p.learn ? detail::episode_loop<Keys, kInit, true>(world, table, state, rng, p, keys)
                 : detail::episode_loop<Keys, kInit, false>(world, table, state, rng, p, keys);
}

/// Runs one episode of `world` from reset, choosing actions epsilon-greedily from `table`.
/// `Cells` > 0 fixes the observation size at compile time (see GridWorld::observe).
template <int Cells, int W, int A, env::CoverageWorld World>
EpisodeStats run_episode(const World& world, QTable<W, A>& table, typename World::State& state,
                         core::Rng& rng, const EpisodeParams& p) {
  ObservationKeys<Cells> keys;
  return run_episode_with<ObservationKeys<Cells>, false>(world, table, state, rng, p, keys);
}

/// Training settings (the scenario's [learner] section plus the run seed).
struct TrainOptions {
  core::LearnerSpec learner;
  std::uint64_t seed = 1;  ///< exploration seed
  /// Step cap of the greedy episode after training; 0: learner.max_steps. (A greedy policy can
  /// cycle forever; in the physics world every joint step costs real simulation time.)
  std::int64_t greedy_max_steps = 0;
  /// Variations beyond the paper (default: none). train_grid / train_physics honour them; the
  /// template train<Cells> is the paper's loop and ignores them.
  LearnerOptions variant;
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

/// Trains `table` on `world` with the states of `keys`: options.learner, with the set
/// hyperparameters of options.variant applied, for its episodes; then one evaluation episode
/// (epsilon options.variant.eval_epsilon, drawn from its own "evaluation" stream, no updates).
/// With kInit, new rows start at options.variant.q_init.
template <class Keys, bool kInit, int W, int A, env::CoverageWorld World>
requires KeyMaker<Keys, World> TrainResult train_with(const World& world, QTable<W, A>& table,
                                                      const TrainOptions& options, Keys& keys,
                                                      const EpisodeCallback& on_episode = {}) {
  TrainResult result;
  const core::LearnerSpec spec = options.variant.apply(options.learner);
  core::Rng rng(options.seed, "exploration");
  typename World::State state;
  EpisodeParams p;
  p.alpha = spec.alpha;
  p.gamma = spec.gamma;
  p.max_steps = spec.max_steps;
  p.q_init = options.variant.q_init;
  p.learn = true;
  double epsilon = spec.epsilon;
  result.episodes.reserve(static_cast<std::size_t>(spec.episodes));
  const auto t0 = std::chrono::steady_clock::now();
  for (int e = 1; e <= spec.episodes; ++e) {
    epsilon *= spec.decay;  // decayed before the episode: episode 1 uses 0.792
    if (epsilon < options.variant.epsilon_min) epsilon = options.variant.epsilon_min;
    p.epsilon = epsilon;
    EpisodeStats s = run_episode_with<Keys, kInit>(world, table, state, rng, p, keys);
    s.episode = e;
    result.moves += s.steps * world.robots();
    result.episodes.push_back(s);
    if (on_episode) on_episode(result.episodes.back());
  }
  result.train_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EpisodeParams greedy = p;
  greedy.epsilon = options.variant.eval_epsilon;
  greedy.learn = false;
  if (options.greedy_max_steps > 0) greedy.max_steps = options.greedy_max_steps;
  if (greedy.epsilon > 0.0) {
    core::Rng eval_rng(options.seed, "evaluation");
    result.greedy = run_episode_with<Keys, kInit>(world, table, state, eval_rng, greedy, keys);
  } else {
    result.greedy = run_episode_with<Keys, kInit>(world, table, state, rng, greedy, keys);
  }
  result.greedy.episode = spec.episodes + 1;
  return result;
}

/// Trains `table` on `world` for options.learner.episodes episodes: the paper's loop
/// (options.variant is not consulted; train_grid / train_physics dispatch the variants).
template <int Cells, int W, int A, env::CoverageWorld World>
TrainResult train(const World& world, QTable<W, A>& table, const TrainOptions& options,
                  const EpisodeCallback& on_episode = {}) {
  ObservationKeys<Cells> keys;
  TrainOptions paper = options;
  paper.variant = {};
  return train_with<ObservationKeys<Cells>, false>(world, table, paper, keys, on_episode);
}

}  // namespace fieldcov::learner
