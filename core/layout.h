#pragma once
// Generated obstacle layouts ([field.random]) and the robots' start cells (robots.placement),
// both seeded and deterministic.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/scenario.h"

namespace fieldcov::core {

/// Puts the generated obstacles of `field.random` on `field.cells` (starting again from
/// `field.random->base`) from `layout_seed` (stream "layout"). Blobs first, then single cells; see
/// RandomLayoutSpec for the rules. Throws InputError (naming field.random.obstacles or
/// field.random.blobs) when there are not enough eligible free cells. Does nothing when the field
/// has no random layout.
void generate_layout(FieldSpec& field, std::uint64_t layout_seed);

/// The scenario with its layout generated again from another seed (a new layout for each training
/// episode, `eval --layout-seed S`). Random robot placement follows the new seed too. A scenario
/// without [field.random] keeps its field; only its placement seed changes.
Scenario with_layout_seed(const Scenario& scenario, std::uint64_t layout_seed);

/// What start resolution needs to know of a raster: its size, the class of each cell and how a
/// point in metres maps to a cell (discretizer::GridFrame::cell_at).
struct StartGrid {
  int cols = 0;
  int rows = 0;
  std::function<MapCell(Cell)> cell;          ///< class of a cell inside the array
  std::function<Cell(const Point&)> cell_at;  ///< the cell holding a point; may be outside
};

/// Start cells of the first `count` robots by `scenario.robots.placement`: map digits, the given
/// robots.starts, or random free cells (stream "placement" of `scenario.layout_seed`; the order of
/// a shuffle of all free cells, skipping cells closer than min_separation to an earlier pick, so
/// robot k's start does not depend on `count`; at most 16 shuffles before giving up). Throws
/// InputError naming the key and its line for: more robots than digits, given starts or free
/// cells; starts outside the field or the array, in obstacles, or on one cell; a separation no
/// shuffle achieved.
std::vector<Cell> resolve_starts(const Scenario& scenario, int count, const StartGrid& grid);

/// The grid of a map field (cells as drawn; metres from the map's lower-left corner).
StartGrid map_grid(const FieldSpec& field);

}  // namespace fieldcov::core
