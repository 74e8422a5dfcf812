#pragma once
// The floor plans of `field.random.kind` besides "scatter": rooms, maze, warehouse and cave, each
// drawn on a whole cols x rows array from a layout seed, and the step that leaves one connected
// free region. core::generate_layout (core/layout.h) runs them; they are separate so tests and
// benchmarks can call them on any size.
#include <cstdint>
#include <vector>

#include "core/scenario.h"

namespace fieldcov::core {

/// The floor plan of `spec.kind` (not Scatter) on a `cols` x `rows` array, row-major, each cell
/// Free or Blocked, the outer ring Blocked; drawn from stream "layout.<kind>" of `layout_seed`.
/// Deterministic: the same spec, size and seed give the same cells. The kinds' own parameters
/// must already be valid for the size (check_floor_plan); the result is connected for rooms, maze
/// and warehouse, and may have several free regions for caves (settle_floor_plan joins or fills
/// them).
std::vector<MapCell> draw_floor_plan(const RandomLayoutSpec& spec, int cols, int rows,
                                     std::uint64_t layout_seed);

/// Leaves one 4-connected free region in `cells` (cols x rows): every free region but the largest
/// (the first in row-major order among equals) is filled with Blocked, except that a region
/// holding a cell of `keep` is first joined to the largest by opening the fewest cells of
/// `openable` (cells that may turn Free: the floor plan's walls, not the map's), along the path a
/// 0-1 breadth-first search finds; a `keep` cell no such path reaches keeps its region. Returns
/// the number of free cells left.
int settle_floor_plan(std::vector<MapCell>& cells, int cols, int rows,
                      const std::vector<std::uint8_t>& openable, const std::vector<Cell>& keep);

/// The first reason `spec`'s floor plan cannot be drawn on `cols` x `rows` cells, as the key at
/// fault and what it needs ("" when it can); the ranges of single keys are checked when they are
/// read, this checks keys against each other and against the size.
struct FloorPlanProblem {
  std::string key;       ///< e.g. "field.random.rooms.max_size"; "" when there is none
  std::string expected;  ///< e.g. "at least 2 * min_size + 1 = 11"
  std::string found;     ///< the value found
};
FloorPlanProblem check_floor_plan(const RandomLayoutSpec& spec, int cols, int rows);

}  // namespace fieldcov::core
