#pragma once
// How the learning loop turns a robot's situation into a Q-table key. run_episode_with is
// templated on a key maker (the KeyMaker concept below), so the paper's loop (ObservationKeys)
// compiles to exactly the code it had before the other designs existed. Key makers work on any
// env::CoverageWorld, through that interface alone. Which key maker belongs to which
// StateDesign is the one table in learner/designs.h.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "discretizer/observation.h"
#include "env/actions.h"
#include "env/world.h"
#include "learner/claims.h"
#include "learner/options.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

/// What the words of a key hold (qtable.bin checks every word against it).
enum class KeyLayout : std::uint8_t {
  Window,       ///< the packed observation window (discretizer::pack), in key_words(delta) words
  Cell,         ///< word 0: a map cell index (row * cols + col), below 2^32
  WindowDigit,  ///< the window's words, then one word with a direction digit 0..kDirections - 1
};

/// A key maker for `World`: its design (kDesign, stored in qtable.bin), prepare() once per joint
/// step before the robots' keys (shared work such as a BFS), and key<W>() for one robot. A key
/// maker may declare constants run_episode_with reads for its design (ClaimedDirectionKeys:
/// kPrior, kHeuristic).
template <class K, class World>
concept KeyMaker = env::CoverageWorld<World> &&
    requires(K& k, const K& ck, const World& w, const typename World::State& s) {
  { K::kDesign } -> std::convertible_to<StateDesign>;
  { K::kLayout } -> std::convertible_to<KeyLayout>;
  k.prepare(w, s);
  { ck.template key<1>(w, s, 0) } -> std::same_as<discretizer::ObsKey<1>>;
};

/// The paper's state: the observation window (the world's own packing).
template <int Cells>
struct ObservationKeys {
  static constexpr StateDesign kDesign = StateDesign::Observation;
  static constexpr KeyLayout kLayout = KeyLayout::Window;
  template <class World>
  void prepare(const World&, const typename World::State&) {}
  template <int W, class World>
  [[gnu::always_inline]] discretizer::ObsKey<W> key(const World& world,
                                                    const typename World::State& state,
                                                    int robot) const {
    return world.template observe<W, Cells>(state, robot);
  }
};

/// The authors' location-based state: the robot's map cell index (row * cols + col) in word 0.
/// The table then holds at most one state per free cell, whatever the robot count.
struct LocationKeys {
  static constexpr StateDesign kDesign = StateDesign::Location;
  static constexpr KeyLayout kLayout = KeyLayout::Cell;
  template <class World>
  void prepare(const World&, const typename World::State&) {}
  template <int W, class World>
  discretizer::ObsKey<W> key(const World& world, const typename World::State& state,
                             int robot) const {
    discretizer::ObsKey<W> k;
    k.w[0] = static_cast<std::uint64_t>(world.map().index(world.cell_of(state, robot)));
    return k;
  }
};

/// The direction digit of a robot: 0 when no uncovered target cell is reachable (or, with
/// `beyond_window`, when the nearest one is at most `delta` moves away, so the window shows it),
/// else 1 + the first cardinal action (left, up, right, down; ties to the first) of a shortest
/// path to the nearest uncovered target cell. `dist` holds, per padded cell, the BFS distance in
/// cardinal moves over target cells to the nearest uncovered target cell (kFar: none);
/// `centre` is the robot's padded cell.
inline constexpr std::int32_t kFar = std::numeric_limits<std::int32_t>::max();
inline int direction_digit(const std::vector<std::int32_t>& dist, std::int32_t centre,
                           std::int32_t stride, int delta, bool beyond_window) {
  int best = -1;
  std::int32_t best_d = kFar;
  for (int a = 0; a < 4; ++a) {
    const std::int32_t d = dist[centre + env::kActionDRow[a] * stride + env::kActionDCol[a]];
    if (d < best_d) {
      best_d = d;
      best = a;
    }
  }
  if (best < 0) return 0;
  if (beyond_window && best_d + 1 <= delta) return 0;
  return best + 1;
}

/// Marks the target cells of `world` on its padded grid (radius `delta`): `target` gets 1 per
/// target cell, `cells` their padded indices in row-major order. Returns the padded size.
template <class World>
std::size_t mark_target_cells(const World& world, int delta, std::vector<std::uint8_t>& target,
                              std::vector<std::int32_t>& cells) {
  const auto& map = world.map();
  const std::size_t padded =
      static_cast<std::size_t>(world.stride()) * static_cast<std::size_t>(map.rows + 2 * delta);
  target.assign(padded, 0);
  cells.clear();
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      if (world.target_mask()[static_cast<std::size_t>(map.index({c, r}))]) {
        const std::int32_t p = world.to_padded({c, r});
        target[static_cast<std::size_t>(p)] = 1;
        cells.push_back(p);
      }
    }
  }
  return padded;
}

/// Observation window plus the direction digit (direction_digit) in the word after the window's:
/// a coarse pointer to uncovered cells beyond the window, computed from the shared coverage map
/// (one multi-source BFS per joint step, from every uncovered target cell).
template <int Cells>
class DirectionKeys {
 public:
  static constexpr StateDesign kDesign = StateDesign::ObservationDirection;
  static constexpr KeyLayout kLayout = KeyLayout::WindowDigit;

  template <class World>
  DirectionKeys(const World& world, bool beyond_window)
      : m_stride(world.stride()), m_delta(world.delta()), m_beyond(beyond_window) {
    build(world);
  }
  /// With the learner's option variant.direction_beyond_window (learner/designs.h make_keys).
  template <class World>
  DirectionKeys(const World& world, const LearnerOptions& variant)
      : DirectionKeys(world, variant.direction_beyond_window) {}

  /// The target cells of `world` (again when the world changes layout, see prepare()).
  template <class World>
  void build(const World& world) {
    m_stride = world.stride();
    const std::size_t padded = mark_target_cells(world, m_delta, m_target, m_cells);
    m_dist.assign(padded, kFar);
    m_queue.reserve(m_cells.size());
  }

  /// A world that cycles through layouts (app::LayoutCycle) says which one runs; the target cells
  /// are rebuilt when it changes.
  template <class World>
  void prepare(const World& world, const typename World::State& state) {
    if constexpr (requires { world.layout_index(); }) {
      if (world.layout_index() != m_layout) {
        build(world);
        m_layout = world.layout_index();
      }
    }
    m_queue.clear();
    for (const std::int32_t p : m_cells) {
      const bool uncovered = state.visits[static_cast<std::size_t>(p)] == 0;
      m_dist[static_cast<std::size_t>(p)] = uncovered ? 0 : kFar;
      if (uncovered) m_queue.push_back(p);
    }
    for (std::size_t head = 0; head < m_queue.size(); ++head) {
      const std::int32_t p = m_queue[head];
      const std::int32_t next = m_dist[static_cast<std::size_t>(p)] + 1;
      for (int a = 0; a < 4; ++a) {
        const std::int32_t q = p + env::kActionDRow[a] * m_stride + env::kActionDCol[a];
        const auto qi = static_cast<std::size_t>(q);
        if (m_target[qi] && m_dist[qi] == kFar) {
          m_dist[qi] = next;
          m_queue.push_back(q);
        }
      }
    }
  }

  template <int W, class World>
  discretizer::ObsKey<W> key(const World& world, const typename World::State& state,
                             int robot) const {
    discretizer::ObsKey<W> k = world.template observe<W, Cells>(state, robot);
    const std::int32_t centre = world.to_padded(world.cell_of(state, robot));
    k.w[window_words(m_delta)] =
        static_cast<std::uint64_t>(direction_digit(m_dist, centre, m_stride, m_delta, m_beyond));
    return k;
  }

  /// The BFS distances of the last prepare() (per padded cell; kFar: no uncovered cell).
  const std::vector<std::int32_t>& distances() const { return m_dist; }

 private:
  std::int32_t m_stride;
  int m_delta;
  bool m_beyond;
  std::vector<std::uint8_t> m_target;  ///< per padded cell: a target cell
  std::vector<std::int32_t> m_cells;   ///< padded indices of the target cells
  std::vector<std::int32_t> m_dist;    ///< per padded cell: moves to the nearest uncovered cell
  std::vector<std::int32_t> m_queue;
  int m_layout = 0;  ///< layout the target cells are of (worlds with layout_index())
};

/// Observation window plus a *claimed* direction digit (StateDesign::ObservationClaimed). Where
/// DirectionKeys points every robot at the nearest uncovered cell, so robots near each other chase
/// the same cells, here each robot points at an uncovered cell it *claims*:
///   - the uncovered cells are split among the robots by a balanced Voronoi rule: robot i claims
///     cell c when d_i(c) + w_i is smallest (d: BFS distance over target cells; at equal cost the
///     lower index claims), with weights w_i found by kBalanceRounds rounds of
///     w_i += kBalanceRate * (claimed_i - mean) / mean from w = 0, so a robot with more uncovered
///     cells near it than the others gives its farthest ones to its neighbours (a DARP-like
///     split, recomputed every joint step from the current coverage and robot cells);
///   - among its nearest claimed uncovered cells (by d_i) it takes the one with the fewest
///     uncovered neighbours (Warnsdorff's rule: cover the cells that would otherwise be left
///     behind as holes first), ties to the first in BFS order;
///   - the digit is 1 + the first move of a shortest path to that cell (ties to the first action
///     in left, up, right, down order); a robot that claims no uncovered cell points at the
///     nearest uncovered cell, and 0 means no uncovered cell is reachable.
/// The digit is always given, also when the cell is in the window: the window does not show
/// what other robots claim. Computed each joint step from the shared coverage map and the
/// robots' cells (one multi-source search per balancing round, learner/claims.h), in either
/// world.
///
/// How run_episode_with uses the digit beyond the key:
///   - a state seen for the first time starts with kPrior on the move its digit points along, so
///     training starts from "follow the claim" and an unseen state in evaluation follows it
///     instead of tying to "left" (initial values are potential-based shaping in disguise,
///     Wiewiora 2003: the learned optimum is the same, only exploration changes);
///   - every greedy choice, in training and evaluation, is argmax_a Q(s, a) + kHeuristic [a is
///     the pointed move]: heuristically accelerated Q-learning (Bianchi, Ribeiro and Costa 2004).
///     The updates are the paper's (the bonus is not part of Q), so learned values override the
///     heuristic where they disagree by more than kHeuristic.
///
/// With `Incremental` (StateDesign::ObservationClaimedIncremental, IncrementalClaimedKeys) the
/// claims are redone with ClaimSplit::kIncrementalRounds balancing rounds, from the weights of the
/// last split, only every ClaimSplit::period() joint steps (learner/claims.h, ClaimSplit::update):
/// the same digit rules on claims that are at most that many steps old (a robot's digit follows
/// the path of its last search while it stays on it or rejoins it), on exact integer weights
/// whose balancing rounds after a split's first repair the round before (learner/claims.h,
/// "Exact keys"), at a cost per joint step far below the exact design's eleven searches of the
/// whole field; and the bonus is infinite (the greedy choice follows the claim; see kHeuristic).
template <int Cells, bool Incremental = false>
class ClaimedDirectionKeys {
 public:
  static constexpr StateDesign kDesign =
      Incremental ? StateDesign::ObservationClaimedIncremental : StateDesign::ObservationClaimed;
  static constexpr KeyLayout kLayout = KeyLayout::WindowDigit;
  /// Initial value of the pointed-to move of a new state (docs/tuned-learner.md: 0, 0.5, 1, 2).
  static constexpr double kPrior = 1.0;
  /// Bonus of the pointed-to move in every greedy choice, trained or not (heuristically
  /// accelerated Q-learning; docs/tuned-learner.md: 0, 0.5, 1, 3, 10). The incremental claims,
  /// made for large fields, take an infinite bonus: a greedy choice follows the claim wherever
  /// there is one, and the table decides only where nothing uncovered is reachable. There the
  /// learned values of the window's aliased states made the greedy policy worse than the claims it
  /// is given (measured with bonus 1 and 10: training episodes that grow longer as the values
  /// learn, up to greedy episodes that stall; docs/tuned-learner.md, "The claims at size").
  static constexpr double kHeuristic = Incremental ? std::numeric_limits<double>::infinity() : 1.0;
  /// Rounds and rate of the claim balancing (docs/tuned-learner.md: rounds 5..40, rates
  /// 0.1..1.2). The fixed-rate update can oscillate where whole groups of cells are at equal cost
  /// difference; the weights of the last round are kept.
  static constexpr int kBalanceRounds = ClaimSplit::kBalanceRounds;
  static constexpr double kBalanceRate = ClaimSplit::kBalanceRate;

  template <class World>
  explicit ClaimedDirectionKeys(const World& world) : m_delta(world.delta()) {
    build(world);
  }

  /// The target cells and per-robot buffers of `world` (again when the layout changes).
  template <class World>
  void build(const World& world) {
    std::vector<std::uint8_t> target;
    std::vector<std::int32_t> cells;
    mark_target_cells(world, m_delta, target, cells);
    m_split.build(std::move(target), std::move(cells), world.stride(), world.robots(), Incremental);
    m_robot_cells.assign(static_cast<std::size_t>(world.robots()), 0);
  }

  template <class World>
  void prepare(const World& world, const typename World::State& state) {
    if constexpr (requires { world.layout_index(); }) {
      if (world.layout_index() != m_layout) {
        build(world);
        m_layout = world.layout_index();
      }
    }
    const int n = world.robots();
    for (int i = 0; i < n; ++i) {
      m_robot_cells[static_cast<std::size_t>(i)] = world.to_padded(world.cell_of(state, i));
    }
    if constexpr (requires { state.failed; }) {
      // Failures (env/realism.h): the failed robots' shares go to the others.
      // A new episode (step 0, or fewer failures than marked) starts from the whole team.
      if (m_split.failed_count() > 0 &&
          (state.steps == 0 || state.failures < m_split.failed_count())) {
        build(world);
        for (int i = 0; i < n; ++i) {
          m_robot_cells[static_cast<std::size_t>(i)] = world.to_padded(world.cell_of(state, i));
        }
      }
      if (!state.failed.empty()) m_split.set_failed(state.failed, m_robot_cells);
    }
    if constexpr (requires { state.know; }) {
      // Limited communication (env/realism.h): each robot's digit comes from a split of what it
      // knows covered (one split per robot; the incremental claims' reuse does not apply).
      if (!state.know.empty()) {
        const std::size_t cells = state.visits.size();
        m_known_digits.resize(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) {
          const std::span<const std::uint8_t> know(
              state.know.data() + static_cast<std::size_t>(i) * cells, cells);
          m_split.compute(m_robot_cells, know);
          m_known_digits[static_cast<std::size_t>(i)] =
              m_split.digits()[static_cast<std::size_t>(i)];
        }
        m_use_known = true;
        return;
      }
    }
    m_use_known = false;
    if constexpr (Incremental) {
      m_split.update(m_robot_cells, state.visits, state.steps);
    } else {
      m_split.compute(m_robot_cells, state.visits);
    }
  }

  template <int W, class World>
  discretizer::ObsKey<W> key(const World& world, const typename World::State& state,
                             int robot) const {
    discretizer::ObsKey<W> k = world.template observe<W, Cells>(state, robot);
    k.w[window_words(m_delta)] = static_cast<std::uint64_t>(
        (m_use_known ? m_known_digits : m_split.digits())[static_cast<std::size_t>(robot)]);
    return k;
  }

  /// Each robot's digit after the last prepare().
  const std::vector<int>& digits() const { return m_use_known ? m_known_digits : m_split.digits(); }
  /// Joint steps between the incremental claims' splits (ClaimSplit::period()).
  int period() const { return m_split.period(); }
  /// Each robot's claim weight w_i after the last prepare().
  const std::vector<double>& weights() const { return m_split.weights(); }
  /// The robot that claims padded cell `c` after the last prepare() (of `robots`).
  int claimant(std::int32_t c, int /*robots*/) const {
    return m_split.owner(static_cast<std::size_t>(c));
  }

 private:
  int m_delta;
  ClaimSplit m_split;                       ///< the claims and digits (learner/claims.h)
  std::vector<std::int32_t> m_robot_cells;  ///< per robot: its padded cell
  int m_layout = 0;                 ///< layout the target cells are of (worlds with layout_index())
  std::vector<int> m_known_digits;  ///< limited communication: each robot's own digit
  bool m_use_known = false;         ///< the last prepare() used them
};

/// The claimed direction with incremental claims (see ClaimedDirectionKeys).
template <int Cells>
using IncrementalClaimedKeys = ClaimedDirectionKeys<Cells, true>;

}  // namespace fieldcov::learner
