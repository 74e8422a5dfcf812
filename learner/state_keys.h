#pragma once
// How the learning loop turns a robot's situation into a Q-table key. run_episode_with is
// templated on one of these, so the paper's loop (ObservationKeys) compiles to exactly the code
// it had before the other designs existed.
//
// A key maker has
//   void prepare(const World&, const State&)                  once before the robots' keys of a
//   step ObsKey<W> key<W>(const World&, const State&, int robot)   the key of one robot
// and works on either world: it uses only the interface both share (observe, cell_of, map,
// target_mask, to_padded, stride, state.visits).
#include <cstdint>
#include <limits>
#include <vector>

#include "discretizer/observation.h"
#include "env/actions.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

/// The paper's state: the observation window (the world's own packing).
template <int Cells>
struct ObservationKeys {
  static constexpr StateDesign kDesign = StateDesign::Observation;
  template <class World>
  void prepare(const World&, const typename World::State&) {}
  template <int W, class World>
  discretizer::ObsKey<W> key(const World& world, const typename World::State& state,
                             int robot) const {
    return world.template observe<W, Cells>(state, robot);
  }
};

/// The authors' location-based state: the robot's map cell index (row * cols + col) in word 0.
/// The table then holds at most one state per free cell, whatever the robot count.
struct LocationKeys {
  static constexpr StateDesign kDesign = StateDesign::Location;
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

/// Observation window plus the direction digit (direction_digit) in the word after the window's:
/// a coarse pointer to uncovered cells beyond the window, computed from the shared coverage map
/// (one multi-source BFS per joint step, from every uncovered target cell).
template <int Cells>
class DirectionKeys {
 public:
  static constexpr StateDesign kDesign = StateDesign::ObservationDirection;

  template <class World>
  DirectionKeys(const World& world, bool beyond_window)
      : m_stride(world.stride()), m_delta(world.delta()), m_beyond(beyond_window) {
    build(world);
  }

  /// The target cells of `world` (again when the world changes layout, see prepare()).
  template <class World>
  void build(const World& world) {
    const auto& map = world.map();
    m_stride = world.stride();
    const std::size_t padded =
        static_cast<std::size_t>(m_stride) * static_cast<std::size_t>(map.rows + 2 * m_delta);
    m_target.assign(padded, 0);
    m_cells.clear();
    for (int r = 0; r < map.rows; ++r) {
      for (int c = 0; c < map.cols; ++c) {
        if (world.target_mask()[static_cast<std::size_t>(map.index({c, r}))]) {
          const std::int32_t p = world.to_padded({c, r});
          m_target[static_cast<std::size_t>(p)] = 1;
          m_cells.push_back(p);
        }
      }
    }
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
///   - a robot claims the cells no other robot is closer to (a Voronoi split by BFS distance over
///     target cells; at equal distance the lower robot index claims);
///   - among its nearest claimed uncovered cells it takes the one with the fewest uncovered
///     neighbours (Warnsdorff's rule: cover the cells that would otherwise be left behind as
///     holes first), ties to the first in BFS order;
///   - the digit is 1 + the first move of a shortest path to that cell (ties to the first action
///     in left, up, right, down order); a robot that claims no uncovered cell points at the
///     nearest uncovered cell, and 0 means no uncovered cell is reachable.
/// The digit is always given, also when the cell is in the window: the window does not show
/// what other robots claim. Computed each joint step from the shared coverage map and the
/// robots' cells (one BFS from every robot), in either world.
///
/// A state seen for the first time starts with kPrior on the move its digit points along
/// (run_episode_with), so training starts from "follow the claim" and an unseen state in
/// evaluation follows it instead of tying to "left". Initial values are potential-based shaping
/// in disguise (Wiewiora 2003): the learned optimum is the same, only exploration changes.
template <int Cells>
class ClaimedDirectionKeys {
 public:
  static constexpr StateDesign kDesign = StateDesign::ObservationClaimed;
  /// Initial value of the pointed-to move of a new state (docs/tuned-learner.md: 0.5, 1, 1.5, 2).
  static constexpr double kPrior = 1.0;

  template <class World>
  explicit ClaimedDirectionKeys(const World& world) : m_delta(world.delta()) {
    build(world);
  }

  /// The target cells and per-robot buffers of `world` (again when the layout changes).
  template <class World>
  void build(const World& world) {
    const auto& map = world.map();
    m_stride = world.stride();
    const std::size_t padded =
        static_cast<std::size_t>(m_stride) * static_cast<std::size_t>(map.rows + 2 * m_delta);
    m_target.assign(padded, 0);
    for (int r = 0; r < map.rows; ++r) {
      for (int c = 0; c < map.cols; ++c) {
        if (world.target_mask()[static_cast<std::size_t>(map.index({c, r}))]) {
          m_target[static_cast<std::size_t>(world.to_padded({c, r}))] = 1;
        }
      }
    }
    const auto n = static_cast<std::size_t>(world.robots());
    m_dist.assign(n, std::vector<std::int32_t>(padded, kFar));
    m_first.assign(n, std::vector<std::int8_t>(padded, -1));
    m_order.assign(n, {});
    m_digit.assign(n, 0);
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
    for (int i = 0; i < n; ++i) bfs_from(i, world.to_padded(world.cell_of(state, i)));
    for (int i = 0; i < n; ++i) m_digit[static_cast<std::size_t>(i)] = claimed_digit(state, i, n);
  }

  template <int W, class World>
  discretizer::ObsKey<W> key(const World& world, const typename World::State& state,
                             int robot) const {
    discretizer::ObsKey<W> k = world.template observe<W, Cells>(state, robot);
    k.w[window_words(m_delta)] = static_cast<std::uint64_t>(m_digit[static_cast<std::size_t>(robot)]);
    return k;
  }

  /// Each robot's digit after the last prepare().
  const std::vector<int>& digits() const { return m_digit; }

 private:
  // BFS over target cells from `start`: distance and first move of robot i to every cell.
  void bfs_from(int i, std::int32_t start) {
    auto& dist = m_dist[static_cast<std::size_t>(i)];
    auto& first = m_first[static_cast<std::size_t>(i)];
    auto& order = m_order[static_cast<std::size_t>(i)];
    for (const std::int32_t p : order) {
      dist[static_cast<std::size_t>(p)] = kFar;
      first[static_cast<std::size_t>(p)] = -1;
    }
    order.clear();
    dist[static_cast<std::size_t>(start)] = 0;
    order.push_back(start);
    for (std::size_t head = 0; head < order.size(); ++head) {
      const std::int32_t p = order[head];
      const auto pi = static_cast<std::size_t>(p);
      for (int a = 0; a < 4; ++a) {
        const std::int32_t q = p + env::kActionDRow[a] * m_stride + env::kActionDCol[a];
        const auto qi = static_cast<std::size_t>(q);
        if (m_target[qi] && dist[qi] == kFar) {
          dist[qi] = dist[pi] + 1;
          first[qi] = p == start ? static_cast<std::int8_t>(a) : first[pi];
          order.push_back(q);
        }
      }
    }
  }

  // True when robot `who` claims padded cell `c`: no robot is closer, none of lower index as close.
  bool claims(std::size_t c, int who, int n) const {
    const std::int32_t mine = m_dist[static_cast<std::size_t>(who)][c];
    for (int j = 0; j < n; ++j) {
      if (j == who) continue;
      const std::int32_t theirs = m_dist[static_cast<std::size_t>(j)][c];
      if (theirs < mine || (theirs == mine && j < who)) return false;
    }
    return true;
  }

  template <class State>
  int claimed_digit(const State& state, int i, int n) const {
    const auto& dist = m_dist[static_cast<std::size_t>(i)];
    const auto& first = m_first[static_cast<std::size_t>(i)];
    int digit = 0, nearest = 0;
    std::int32_t digit_dist = kFar;
    int digit_open = 5;
    for (const std::int32_t p : m_order[static_cast<std::size_t>(i)]) {
      const auto pi = static_cast<std::size_t>(p);
      if (dist[pi] > digit_dist) break;  // past the nearest claimed cells
      if (state.visits[pi] != 0) continue;
      const int move = 1 + first[pi];
      if (nearest == 0) nearest = move;
      if (!claims(pi, i, n)) continue;
      int open = 0;
      for (int a = 0; a < 4; ++a) {
        const auto qi =
            static_cast<std::size_t>(p + env::kActionDRow[a] * m_stride + env::kActionDCol[a]);
        open += m_target[qi] && state.visits[qi] == 0;
      }
      if (open < digit_open) {
        digit = move;
        digit_dist = dist[pi];
        digit_open = open;
      }
    }
    return digit != 0 ? digit : nearest;
  }

  int m_delta;
  std::int32_t m_stride = 0;
  std::vector<std::uint8_t> m_target;             ///< per padded cell: a target cell
  std::vector<std::vector<std::int32_t>> m_dist;  ///< per robot, per padded cell: BFS moves
  std::vector<std::vector<std::int8_t>> m_first;  ///< per robot, per padded cell: first move
  std::vector<std::vector<std::int32_t>> m_order; ///< per robot: reached cells in BFS order
  std::vector<int> m_digit;                       ///< per robot: the claimed direction digit
  int m_layout = 0;  ///< layout the target cells are of (worlds with layout_index())
};

}  // namespace fieldcov::learner
