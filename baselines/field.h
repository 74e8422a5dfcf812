#pragma once
// What a baseline policy works on: the field as a plain grid (free cells, target cells, starts,
// move set) and, at each joint step, a view of the team (robot cells, covered cells). Both are
// read from either world (GridWorld, PhysicsCoverageWorld) through what they expose publicly, so
// the policies themselves are written once and know nothing of the world they drive.
//
// Cells are indexed row-major over the map (row * cols + col), as discretizer::GridMap::index.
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
};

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
/// queue) is kept between searches and generation-stamped, so starting a search costs nothing per
/// cell of the field. `pass(cell)` says whether a cell may be entered (the source need not pass);
/// moves, their order and the corner rule are move_target's, so the cells are reached in bfs's
/// order with bfs's distances.
class LevelSearch {
 public:
  /// Starts a search from `source` over a field of `field`'s size: level 0 is the source alone.
  void start(const Field& field, int source);
  /// Expands the current level: the next level becomes current. False when it is empty (the
  /// search is exhausted: every cell it can reach is reached).
  template <class Pass>
  bool expand(const Field& field, const Pass& pass);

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
  int settle(const Field& field, const Pass& pass, int cell) {
    while (!reached(cell)) {
      if (!expand(field, pass)) return kUnreached;
    }
    return m_dist[cell];
  }

 private:
  std::vector<std::uint32_t> m_stamp;  // per cell: m_generation when reached
  std::vector<int> m_dist;             // per cell: valid where reached
  std::vector<int> m_queue;            // reached cells in order
  std::size_t m_begin = 0, m_end = 0;  // the current level in m_queue
  int m_level = 0;
  std::uint32_t m_generation = 0;
};

template <class Pass>
bool LevelSearch::expand(const Field& field, const Pass& pass) {
  const int cols = field.cols;
  const int rows = field.rows;
  const int next = m_level + 1;
  for (std::size_t head = m_begin; head < m_end; ++head) {
    const int from = m_queue[head];
    const int col = from % cols;
    const int row = from / cols;
    for (int a = 0; a < field.actions; ++a) {
      const int dc = env::kActionDCol[a];
      const int dr = env::kActionDRow[a];
      const int c = col + dc;
      const int r = row + dr;
      if (static_cast<unsigned>(c) >= static_cast<unsigned>(cols) ||
          static_cast<unsigned>(r) >= static_cast<unsigned>(rows)) {
        continue;
      }
      const int to = r * cols + c;
      if (m_stamp[to] == m_generation || !pass(to)) continue;
      if (dc != 0 && dr != 0 && (!pass(row * cols + c) || !pass(r * cols + col))) continue;
      m_stamp[to] = m_generation;
      m_dist[to] = next;
      m_queue.push_back(to);
    }
  }
  m_begin = m_end;
  m_end = m_queue.size();
  m_level = next;
  return m_begin != m_end;
}

}  // namespace fieldcov::baselines
