#pragma once
// The raster of a field: what each grid cell is, which free cells robots can reach, and the
// lower bounds on joint steps to full coverage.
#include <cstdint>
#include <vector>

#include "core/scenario.h"

namespace fieldcov::discretizer {

/// The class of one grid cell of a field's raster.
enum class CellClass : std::uint8_t { Free, Obstacle, OutOfBounds };

/// A field as a grid of cells. Row 0 is the top row, as in the map picture.
struct GridMap {
  int cols = 0;
  int rows = 0;
  std::vector<CellClass> cells;  ///< row-major, rows * cols

  /// Class of a cell; cells beyond the array are OutOfBounds.
  CellClass at(int col, int row) const {
    if (col < 0 || row < 0 || col >= cols || row >= rows) return CellClass::OutOfBounds;
    return cells[static_cast<std::size_t>(row) * cols + col];
  }
  /// Row-major index of a cell inside the array.
  int index(core::Cell c) const { return c.row * cols + c.col; }
  /// Number of Free cells.
  int free_count() const;
};

/// Rasterizes a scenario's field. Map fields map one character to one cell; metric fields get
/// the configuration-space raster of discretizer/cspace.h (a cell is Free when a robot disc
/// centred on it fits).
GridMap rasterize(const core::Scenario& scenario);

/// Start cells of the first `count` robots, by robots.placement (core::resolve_starts): the map's
/// start digits, robots.starts (cells, or metres mapped to cells by the GridFrame of
/// discretizer/cspace.h, as the C-space raster uses), or seeded random free cells. Map and metric
/// fields alike; a metric field's cells are those of its C-space raster, so a start must be a
/// cell where the robot disc fits. Throws core::InputError naming the key and its line when the
/// starts cannot be had (too few, overlapping, blocked, outside the field, impossible separation).
std::vector<core::Cell> start_cells(const core::Scenario& scenario, int count);

/// Mask (1 = reachable) of the free cells 4-connected to any start cell. Diagonal moves never
/// reach more: a diagonal that would cut an obstacle's corner is refused.
std::vector<std::uint8_t> reachable_mask(const GridMap& map, const std::vector<core::Cell>& starts);

/// Lower bounds on the joint steps needed to cover every target cell.
struct LowerBounds {
  std::int64_t counting = 0;  ///< ceil((F - N) / N): each robot covers at most one new cell a step
  std::int64_t parity = 0;    ///< checkerboard bound: each cardinal move flips the cell colour
};

/// Bounds for covering the cells of `target` (a mask over map cells) with robots starting at
/// `starts` (which must be target cells). With 8 actions diagonals keep the colour, so the parity
/// bound falls back to the counting bound.
LowerBounds lower_bounds(const GridMap& map, const std::vector<std::uint8_t>& target,
                         const std::vector<core::Cell>& starts, int actions);

}  // namespace fieldcov::discretizer
