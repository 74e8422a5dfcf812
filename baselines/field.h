#pragma once
// What a baseline policy works on: the field as a plain grid (free cells, target cells, starts,
// move set) and, at each joint step, a view of the team (robot cells, covered cells). Both are
// read from either world (GridWorld, PhysicsCoverageWorld) through what they expose publicly, so
// the policies themselves are written once and know nothing of the world they drive.
//
// Cells are indexed row-major over the map (row * cols + col), as discretizer::GridMap::index.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/scenario.h"
#include "env/actions.h"
#include "env/grid_world.h"
#include "env/physics_world.h"

namespace fieldcov::baselines {

/// Distance of a cell no search reached.
inline constexpr int kUnreached = -1;
/// A distance not worked out (yet).
inline constexpr int kNotSettled = -2;

/// The fixed field of a world, as the baselines see it.
struct Field {
  int cols = 0;
  int rows = 0;
  std::vector<std::uint8_t> free;    ///< per map cell: a free cell of the raster
  std::vector<std::uint8_t> target;  ///< per map cell: a target (reachable free) cell
  std::vector<int> starts;           ///< per robot: start cell index
  int robots = 0;
  int delta = 0;    ///< observation radius (the frontier's window)
  int actions = 4;  ///< 4 cardinal moves, or 8 with the diagonals
  /// True when the world applies the moves one robot after the other (GridWorld: a robot may
  /// enter a cell an earlier robot left in the same step); false when all robots move at once
  /// (the physics world: a robot never enters a cell that is occupied at the start of the step).
  bool sequential = true;

  int index(core::Cell c) const { return c.row * cols + c.col; }
  core::Cell cell(int index) const { return {index % cols, index / cols}; }
  bool operator==(const Field&) const = default;
};

/// The team at one joint step.
struct View {
  std::vector<int> robots;            ///< per robot: cell index
  std::vector<std::uint8_t> covered;  ///< per map cell: covered (visit count > 0)
  std::int64_t step = 0;              ///< joint steps taken so far
  /// Per robot: 1 when it has failed ([failures], env/realism.h: it never moves again and its
  /// cell is an obstacle); empty when the world has no failures.
  std::vector<std::uint8_t> failed;
  /// Limited communication ([communication], env/realism.h): per robot, per map cell
  /// (robot-major), 1 when the robot knows the cell covered; empty when the team shares one map.
  std::vector<std::uint8_t> know;
};

/// Whether robot `i` of `view` has failed.
inline bool has_failed(const View& view, int i) {
  return !view.failed.empty() && view.failed[static_cast<std::size_t>(i)] != 0;
}

/// The field of a world from its raster, targets, starts and team.
Field make_field(const discretizer::GridMap& map, const std::vector<std::uint8_t>& target,
                 const std::vector<core::Cell>& starts, int robots, int delta, int actions,
                 bool sequential);

/// The field of a grid world (sequential moves).
inline Field make_field(const env::GridWorld& world) {
  return make_field(world.map(), world.target_mask(), world.starts(), world.robots(), world.delta(),
                    world.actions(), true);
}
/// The field of a physics world (simultaneous moves).
inline Field make_field(const env::PhysicsCoverageWorld& world) {
  return make_field(world.map(), world.target_mask(), world.starts(), world.robots(), world.delta(),
                    world.actions(), false);
}

/// Fills `view` from a world's state: robot cells from cell_of, coverage from the padded visit
/// counts both states keep (indexed by world.to_padded; read a row at a time where the row is
/// contiguous there, as in both worlds).
template <class World>
void read_view(const World& world, const typename World::State& state, const Field& field,
               View& view) {
  view.robots.resize(static_cast<std::size_t>(field.robots));
  for (int i = 0; i < field.robots; ++i) view.robots[i] = field.index(world.cell_of(state, i));
  view.covered.resize(field.free.size());
  for (int r = 0; r < field.rows; ++r) {
    const std::uint8_t* free = &field.free[static_cast<std::size_t>(r) * field.cols];
    std::uint8_t* covered = &view.covered[static_cast<std::size_t>(r) * field.cols];
    const auto first = world.to_padded({0, r});
    if (world.to_padded({field.cols - 1, r}) - first == field.cols - 1) {
      const auto* visits = &state.visits[first];
      for (int c = 0; c < field.cols; ++c) covered[c] = free[c] && visits[c] > 0 ? 1 : 0;
    } else {
      for (int c = 0; c < field.cols; ++c) {
        covered[c] = free[c] && state.visits[world.to_padded({c, r})] > 0 ? 1 : 0;
      }
    }
  }
  view.step = state.steps;
  if constexpr (requires { state.failed; }) {
    view.failed = state.failed;
  } else {
    view.failed.clear();
  }
  view.know.clear();
  if constexpr (requires { state.know; }) {
    if (!state.know.empty()) {
      const std::size_t cells = field.free.size();
      const std::size_t padded = state.visits.size();
      view.know.assign(cells * static_cast<std::size_t>(field.robots), 0);
      for (int i = 0; i < field.robots; ++i) {
        const std::uint8_t* k = state.know.data() + static_cast<std::size_t>(i) * padded;
        std::uint8_t* out = view.know.data() + static_cast<std::size_t>(i) * cells;
        for (int r = 0; r < field.rows; ++r) {
          for (int c = 0; c < field.cols; ++c) {
            const std::size_t m = static_cast<std::size_t>(r) * field.cols + c;
            out[m] = field.free[m] && k[world.to_padded({c, r})] ? 1 : 0;
          }
        }
      }
    }
  }
}

/// The cell one move `a` leads to from `from` when `passable` allows it, else kUnreached: the
/// target cell must be passable and, for a diagonal, both cells beside the corner too (the
/// worlds refuse a diagonal that cuts an obstacle's corner).
int move_target(const Field& field, std::span<const std::uint8_t> passable, int from, int a);

/// The action leading from cell `from` to its neighbour `to`.
env::Action action_between(const Field& field, int from, int to);

/// Breadth-first search over `passable` cells from `sources` (all at distance 0), expanding
/// neighbours in action order (left, up, right, down, then the diagonals when the field has
/// them). Writes the distance of every cell (kUnreached where none) and, when `order` is given,
/// the cells in the order they were reached (so ties between equally near cells are broken by
/// this fixed order). Sources need not be passable themselves.
void bfs(const Field& field, std::span<const std::uint8_t> passable, std::span<const int> sources,
         std::vector<int>& dist, std::vector<int>* order = nullptr);

/// The same breadth-first search from one source, expanded one distance level at a time on
/// demand, so a caller stops as soon as what it looks for is settled; its scratch (distances,
/// queue, the field's move geometry) is kept between searches and generation-stamped, so starting
/// a search costs nothing per cell of the field. `pass(cell)` says whether a cell may be entered
/// (the source need not pass); moves, their order and the corner rule are move_target's, so the
/// cells are reached in bfs's order with bfs's distances.
class LevelSearch {
 public:
  /// Starts a search from `source` over `field`: level 0 is the source alone.
  void start(const Field& field, int source);
  /// Expands the current level: the next level becomes current. False when it is empty (the
  /// search is exhausted: every cell it can reach is reached).
  template <class Pass>
  bool expand(const Pass& pass) {
    return m_actions == 4 ? expand_impl<4, false>(pass, 0) : expand_impl<8, false>(pass, 0);
  }
  /// The same, entering only cells that can lie on a way of at most `bound` steps from the
  /// source to the rectangle `box` (cols box[0]..box[1], rows box[2]..box[3]): distance so far
  /// plus the distance to the box ignoring obstacles (Manhattan with 4 moves, Chebyshev with 8).
  /// Every cell reached is reached at its exact distance, and so is every cell of the box within
  /// `bound` steps. Sets `*pruned` when a cell was left out.
  template <class Pass>
  bool expand_within(const Pass& pass, int bound, const std::array<int, 4>& box, bool* pruned) {
    m_bound = bound;
    m_box = box;
    m_pruned = false;
    const bool more =
        m_actions == 4 ? expand_impl<4, true>(pass, bound) : expand_impl<8, true>(pass, bound);
    if (m_pruned) *pruned = true;
    return more;
  }

  /// Distance of the current level.
  int level() const { return m_level; }
  /// The cells of the current level, in the order bfs reaches them.
  std::span<const int> current() const {
    return std::span<const int>(m_queue).subspan(m_begin, m_end - m_begin);
  }
  /// No cell left to expand (the current level is empty).
  bool exhausted() const { return m_begin == m_end; }
  bool reached(int cell) const { return m_stamp[cell] == m_generation; }
  /// Distance of a reached cell, kUnreached for one not reached (yet).
  int dist(int cell) const { return reached(cell) ? m_dist[cell] : kUnreached; }
  /// Expands until `cell` is reached or the search is exhausted; returns its distance (exact: a
  /// cell is reached at its final distance), kUnreached when the search cannot reach it.
  template <class Pass>
  int settle(const Pass& pass, int cell) {
    while (!reached(cell)) {
      if (!expand(pass)) return kUnreached;
    }
    return m_dist[cell];
  }
  int col(int cell) const { return m_col[cell]; }
  int row(int cell) const { return m_row[cell]; }

 private:
  template <int Actions, bool Bounded, class Pass>
  bool expand_impl(const Pass& pass, int bound);

  // The field's geometry, computed when the field's shape changes.
  int m_cols = -1, m_rows = -1, m_actions = 0;
  std::array<int, 8> m_offset{};      // per action: index step
  std::vector<std::uint8_t> m_moves;  // per cell: bit a set when action a stays in the map
  std::vector<std::uint16_t> m_col, m_row;
  // The search.
  std::vector<std::uint32_t> m_stamp;              // per cell: m_generation when reached
  std::vector<int> m_dist;                         // per cell: valid where reached
  std::vector<int> m_queue;                        // reached cells in order (room for every cell)
  std::size_t m_begin = 0, m_end = 0, m_tail = 0;  // the current level, the end of the queue
  int m_level = 0;
  std::uint32_t m_generation = 0;
  int m_bound = 0;
  std::array<int, 4> m_box{};
  bool m_pruned = false;
};

template <int Actions, bool Bounded, class Pass>
bool LevelSearch::expand_impl(const Pass& pass, int bound) {
  const int next = m_level + 1;
  int* const queue = m_queue.data();
  std::uint32_t* const stamp = m_stamp.data();
  int* const dist = m_dist.data();
  const std::uint32_t gen = m_generation;
  std::size_t tail = m_tail;
  for (std::size_t head = m_begin; head < m_end; ++head) {
    const int from = queue[head];
    const unsigned moves = m_moves[from];
    for (int a = 0; a < Actions; ++a) {
      if (!(moves >> a & 1u)) continue;
      const int to = from + m_offset[a];
      if (stamp[to] == gen || !pass(to)) continue;
      if (a >= 4 &&
          (!pass(from + env::kActionDCol[a]) || !pass(from + env::kActionDRow[a] * m_cols))) {
        continue;
      }
      if constexpr (Bounded) {
        const int c = m_col[to], r = m_row[to];
        const int dx = std::max({0, m_box[0] - c, c - m_box[1]});
        const int dy = std::max({0, m_box[2] - r, r - m_box[3]});
        const int h = Actions == 4 ? dx + dy : std::max(dx, dy);
        if (next + h > bound) {
          m_pruned = true;
          continue;
        }
      }
      stamp[to] = gen;
      dist[to] = next;
      queue[tail++] = to;
    }
  }
  m_tail = tail;
  m_begin = m_end;
  m_end = tail;
  m_level = next;
  return m_begin != m_end;
}

/// Steps from `goal` over `pass` to each of `cells` (all in the 3 x 3 box around `center`), exact
/// (kUnreached where there is no way), into `out`: what a full bfs from the goal gives there. The
/// search is cut to cells that can lie on a way of at most `bound` steps to the box (a hint: the
/// distance expected, e.g. the robot's distance to its goal plus one), and run again with a larger
/// bound when a cell was not settled and cells were left out.
template <class Pass>
void near_distances(LevelSearch& search, const Field& field, int goal, int center, const Pass& pass,
                    int bound, std::span<const int> cells, std::span<int> out) {
  int pending = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const int x = cells[k];
    out[k] = x == goal ? 0 : (pass(x) ? kNotSettled : kUnreached);
    pending += out[k] == kNotSettled;
  }
  if (pending == 0) return;
  const int cc = center % field.cols, cr = center / field.cols;
  const std::array<int, 4> box = {cc - 1, cc + 1, cr - 1, cr + 1};
  while (true) {
    search.start(field, goal);
    bool pruned = false;
    while (true) {
      bool all = true;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (out[k] == kNotSettled && !search.reached(cells[k])) all = false;
      }
      if (all || !search.expand_within(pass, bound, box, &pruned)) break;
    }
    pending = 0;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (out[k] != kNotSettled) continue;
      if (search.reached(cells[k])) {
        out[k] = search.dist(cells[k]);
      } else if (!pruned) {
        out[k] = kUnreached;  // the search was exhausted without leaving anything out
      } else {
        ++pending;
      }
    }
    if (pending == 0) return;
    bound = std::max(2 * bound, bound + 8);
  }
}

}  // namespace fieldcov::baselines
