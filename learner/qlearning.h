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
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/actions.h"
#include "env/episode.h"
#include "env/grid_world.h"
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
  /// learner.max_states: once the table holds this many states (0: no cap), learning inserts no
  /// more; a state not in the table is read as its first row and its updates are discarded.
  std::int64_t max_states = 0;
  /// Stop a greedy grid-world episode (epsilon 0, no learning) whose state repeats (CycleWatch),
  /// reporting the cycle in its stats, instead of running it to max_steps.
  bool stop_cycles = true;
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

/// A progress hook inside episodes (progress bars of long episodes): while a ScopedStepHook is
/// alive on a thread, every episode the learner's loop runs on that thread calls it every
/// kStepHookEvery joint steps with the joint steps so far. It only watches: results do not
/// depend on it, and without one the loop pays one compare of two registers per joint step.
using StepHook = std::function<void(std::int64_t steps)>;
inline constexpr std::int64_t kStepHookEvery = 256;
namespace detail {
inline thread_local const StepHook* t_step_hook = nullptr;
}
/// Sets the step hook of this thread for its lifetime (the previous one is restored after).
class ScopedStepHook {
 public:
  explicit ScopedStepHook(const StepHook* hook) : m_previous(detail::t_step_hook) {
    detail::t_step_hook = hook != nullptr && *hook ? hook : nullptr;
  }
  ~ScopedStepHook() { detail::t_step_hook = m_previous; }
  ScopedStepHook(const ScopedStepHook&) = delete;
  ScopedStepHook& operator=(const ScopedStepHook&) = delete;

 private:
  const StepHook* m_previous;
};

/// Cycle detection of greedy grid-world episodes. With epsilon 0 and no learning, a grid-world
/// episode is a deterministic function of its state: the robots' cells and the coverage map (the
/// keys of the observation, location, direction and exact claimed designs are functions of
/// these; the incremental claims carry weights and are not watched). Coverage only grows, so a
/// state can recur only while the covered count stays the same, and then the coverage map is the
/// same too: the watch compares the robots' cells alone (a hash each step, an exact compare when
/// it matches) against a saved state, Brent's way (the saved state moves forward at powers of
/// two), and starts over whenever a cell is covered. It finds a cycle of period P entered after
/// M joint steps of constant coverage within about kQuiet + 2 (M + P) steps.
class CycleWatch {
 public:
  /// Joint steps of constant coverage after which the watch starts: a greedy policy that still
  /// covers never pays for it.
  static constexpr std::int64_t kQuiet = 64;

  /// Watches the state after joint step `steps` with `covered` cells covered and the robots on
  /// padded cells `pos`. Returns the period when this state was seen before, else 0.
  std::int64_t watch(std::span<const std::int32_t> pos, int covered, std::int64_t steps) {
    if (covered != m_covered) {
      m_covered = covered;
      m_since = steps;
      m_saved_step = -1;
      return 0;
    }
    if (steps - m_since < kQuiet) return 0;
    const std::uint64_t h = hash(pos);
    if (m_saved_step >= 0 && h == m_hash && std::equal(pos.begin(), pos.end(), m_saved.begin())) {
      return steps - m_saved_step;
    }
    if (m_saved_step < 0 || steps - m_saved_step >= m_power) {
      m_power = m_saved_step < 0 ? 1 : 2 * m_power;
      m_saved.assign(pos.begin(), pos.end());
      m_hash = h;
      m_saved_step = steps;
    }
    return 0;
  }

 private:
  static std::uint64_t hash(std::span<const std::int32_t> pos) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (const std::int32_t p : pos) h = core::mix64(h ^ static_cast<std::uint32_t>(p));
    return h;
  }
  int m_covered = -1;
  std::int64_t m_since = 0;
  std::int64_t m_saved_step = -1;
  std::int64_t m_power = 1;
  std::uint64_t m_hash = 0;
  std::vector<std::int32_t> m_saved;
};

/// Table size (slots) beyond which the learning loop prefetches the robots' next slots: about
/// the size of a last-level cache (2^19 slots: 20 MiB at delta <= 2 with four actions).
inline constexpr std::size_t kPrefetchSlots = std::size_t{1} << 19;

namespace detail {
/// run_episode_with's loop, compiled apart for learning and evaluation (kLearn is p.learn), and
/// for learning with a cap on the table's states (kCapped: p.max_states > 0), so that the
/// uncapped loop has no cap check at all.
template <class Keys, bool kInit, bool kLearn, bool kCapped, int W, int A, env::CoverageWorld World>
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
  // p.max_states: a learning lookup of a state the full table does not hold gets a scratch row,
  // one per key slot (keys_storage[j] has scratch_storage[j], so no two robots and no current
  // and next state share one), set to the state's first row at each lookup: it is read as
  // unseen and what the robot writes to it is lost at the next lookup.
  static_assert(kLearn || !kCapped);
  FIELDCOV_ASSERT(kCapped == (kLearn && p.max_states > 0));
  [[maybe_unused]] const auto cap_limit = static_cast<std::size_t>(p.max_states);
  [[maybe_unused]] std::vector<Row> scratch_storage(kCapped ? 2 * static_cast<std::size_t>(n) : 0);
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
  // The row of `k`, an element of keys_storage (its scratch row is the one at its index).
  [[maybe_unused]] auto capped_row = [&](const Key& k) -> Row* {
    if (Row* r = table.find_existing(k)) return r;
    Row& scratch = scratch_storage[static_cast<std::size_t>(&k - keys_storage.data())];
    if constexpr (kInitRows) {
      scratch = init_row(k);
    } else {
      scratch = Row{};
    }
    return &scratch;
  };
  auto row_of = [&](const Key& k) -> Row* {
    if constexpr (kCapped) {
      if (table.states() >= cap_limit) [[unlikely]] {
        return capped_row(k);
      }
    }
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
  const StepHook* const hook = t_step_hook;
  std::int64_t next_hook = hook ? kStepHookEvery : std::numeric_limits<std::int64_t>::max();
  // Greedy grid-world episodes can be watched for cycles (CycleWatch): a deterministic world and
  // keys that are a function of its state.
  constexpr bool kWatchable =
      !kLearn && std::is_same_v<typename World::State, env::GridState> &&
      Keys::kDesign != StateDesign::ObservationClaimedIncremental;
  // A world with noise, failures or limited communication is not decided by its cells
  // (GridWorld::cells_decide): its repeats are not cycles.
  [[maybe_unused]] bool watch_cycles = kWatchable && p.stop_cycles && p.epsilon == 0.0;
  if constexpr (requires { world.cells_decide(); }) {
    watch_cycles = watch_cycles && world.cells_decide();
  }
  [[maybe_unused]] CycleWatch cycles;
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
    if (state.steps >= next_hook) [[unlikely]] {
      (*hook)(state.steps);
      next_hook = state.steps + kStepHookEvery;
    }
    if constexpr (kWatchable) {
      if (watch_cycles && !done) {
        const std::int64_t period = cycles.watch(state.pos, world.covered(state), state.steps);
        if (period > 0) {
          stats.cycle_after = state.steps;
          stats.cycle_period = period;
          break;
        }
      }
    }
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
  if (!p.learn) {
    return detail::episode_loop<Keys, kInit, false, false>(world, table, state, rng, p, keys);
  }
  return p.max_states > 0
             ? detail::episode_loop<Keys, kInit, true, true>(world, table, state, rng, p, keys)
             : detail::episode_loop<Keys, kInit, true, false>(world, table, state, rng, p, keys);
}

/// Runs one episode of `world` from reset, choosing actions epsilon-greedily from `table`.
/// `Cells` > 0 fixes the observation size at compile time (see GridWorld::observe).
template <int Cells, int W, int A, env::CoverageWorld World>
EpisodeStats run_episode(const World& world, QTable<W, A>& table, typename World::State& state,
                         core::Rng& rng, const EpisodeParams& p) {
  ObservationKeys<Cells> keys;
  return run_episode_with<ObservationKeys<Cells>, false>(world, table, state, rng, p, keys);
}

struct TrainResult;

/// What the training loop carries from one episode to the next, in full: a run continued from
/// it (TrainControl::resume) trains exactly as the run it was taken from (learner/checkpoint.h
/// stores it with the table).
struct TrainProgress {
  std::vector<EpisodeStats> episodes;  ///< the episodes done, in order
  double epsilon = 0.0;                ///< epsilon of the last episode done
  std::string rng;                     ///< the exploration stream's state (core::Rng::state)
  std::int64_t moves = 0;              ///< robot-moves so far
  double train_seconds = 0.0;          ///< wall time of the training loop so far
};

/// The loop's state between two episodes, as TrainControl::at_boundary sees it.
struct TrainPoint {
  int done;                   ///< episodes done
  double epsilon;             ///< epsilon of episode `done`
  const core::Rng& rng;       ///< the exploration stream
  const TrainResult& result;  ///< episodes and moves so far
  double train_seconds;       ///< training wall time so far (earlier sessions included)
};

/// Checkpoints and interruption of a training run (default: none, the plain loop).
struct TrainControl {
  /// Continue from here instead of episode 1 (the table passed in holds the table of that point).
  const TrainProgress* resume = nullptr;
  /// Called after every training episode (after the episode callback); returning true stops the
  /// run there: TrainResult::interrupted, no greedy episode (after the last episode it is
  /// ignored). Its time is not training time (TrainResult::train_seconds).
  std::function<bool(const TrainPoint&)> at_boundary;
};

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
  /// Resuming and checkpoints (default: a plain run).
  TrainControl control;
};

/// The outcome of a training run.
struct TrainResult {
  std::vector<EpisodeStats> episodes;
  std::int64_t moves = 0;      ///< robot-moves (robots x joint steps) in training
  double train_seconds = 0.0;  ///< wall time of the training loop alone
  EpisodeStats greedy;         ///< one greedy (epsilon = 0, no updates) episode after training
  /// TrainControl::at_boundary stopped the run after episodes.size() episodes (no greedy episode).
  bool interrupted = false;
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
  p.max_states = spec.max_states;
  p.learn = true;
  double epsilon = spec.epsilon;
  result.episodes.reserve(static_cast<std::size_t>(spec.episodes));
  const TrainControl& control = options.control;
  double earlier_seconds = 0.0;  // of the sessions before a resume
  int first = 1;
  if (control.resume) {
    const TrainProgress& from = *control.resume;
    FIELDCOV_ASSERT(static_cast<int>(from.episodes.size()) <= spec.episodes);
    result.episodes = from.episodes;
    result.moves = from.moves;
    epsilon = from.episodes.empty() ? spec.epsilon : from.epsilon;
    if (!from.episodes.empty()) {
      const bool restored = rng.set_state(from.rng);
      FIELDCOV_ASSERT(restored);
    }
    earlier_seconds = from.train_seconds;
    first = static_cast<int>(from.episodes.size()) + 1;
    // A state that counts its resets (the physics world's noise streams are seeded by that
    // count) continues at the resumed episode, as the uninterrupted run's state would.
    if constexpr (requires { state.resets; }) {
      state.resets = static_cast<std::uint64_t>(first - 1);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::chrono::steady_clock::duration paused{};  // in at_boundary (checkpoints): not training
  auto seconds = [&] {
    return earlier_seconds +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0 - paused).count();
  };
  for (int e = first; e <= spec.episodes; ++e) {
    epsilon *= spec.decay;  // decayed before the episode: episode 1 uses 0.792
    if (epsilon < options.variant.epsilon_min) epsilon = options.variant.epsilon_min;
    p.epsilon = epsilon;
    EpisodeStats s = run_episode_with<Keys, kInit>(world, table, state, rng, p, keys);
    s.episode = e;
    result.moves += s.steps * world.robots();
    result.episodes.push_back(s);
    if (on_episode) on_episode(result.episodes.back());
    if (control.at_boundary) {
      const auto b0 = std::chrono::steady_clock::now();
      const bool stop = control.at_boundary(TrainPoint{e, epsilon, rng, result, seconds()});
      paused += std::chrono::steady_clock::now() - b0;
      if (stop && e < spec.episodes) {
        result.train_seconds = seconds();
        result.interrupted = true;
        return result;
      }
    }
  }
  result.train_seconds = seconds();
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
