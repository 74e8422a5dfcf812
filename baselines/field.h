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
/// counts both states keep (indexed by world.to_padded).
template <class World>
void read_view(const World& world, const typename World::State& state, const Field& field,
               View& view) {
  view.robots.resize(static_cast<std::size_t>(field.robots));
  for (int i = 0; i < field.robots; ++i) view.robots[i] = field.index(world.cell_of(state, i));
  view.covered.assign(field.free.size(), 0);
  for (int r = 0; r < field.rows; ++r) {
    for (int c = 0; c < field.cols; ++c) {
      const int k = r * field.cols + c;
      if (field.free[k]) view.covered[k] = state.visits[world.to_padded({c, r})] > 0 ? 1 : 0;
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

}  // namespace fieldcov::baselines
