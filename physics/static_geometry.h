#pragma once
// The static geometry of a field as plain data (no Box2D types): what the physics world turns
// into fixtures. Built once from a scenario; never changes.
#include <vector>

#include "core/scenario.h"
#include "discretizer/cspace.h"

namespace fieldcov::physics {

/// A rectangle of whole cells: columns [col, col + cols), rows [row, row + rows).
struct CellRect {
  int col = 0;
  int row = 0;
  int cols = 0;  ///< width in cells
  int rows = 0;  ///< height in cells
  bool operator==(const CellRect&) const = default;
};

/// Covers the set cells of a row-major mask (cols x rows) with disjoint rectangles: each still
/// uncovered cell, in row-major order, starts a rectangle that grows right as far as the run
/// goes, then down while the whole run below is set and uncovered.
std::vector<CellRect> merge_cells(const std::vector<std::uint8_t>& mask, int cols, int rows);

/// An axis-aligned box, metres.
struct Box {
  core::Point lo;  ///< lower-left corner, metres
  core::Point hi;  ///< upper-right corner, metres
};

/// A closed polyline of one-sided edges: a robot is held back on the right-hand side of each edge
/// (for a counter-clockwise loop that is the outside, for a clockwise loop the inside).
struct Loop {
  core::Polygon vertices;  ///< metres, in the winding given to Box2D
};

/// All static geometry of a field.
struct StaticGeometry {
  std::vector<Box> boxes;       ///< solid boxes (map fields: merged blocked cells and the frame)
  std::vector<Loop> loops;      ///< chains (metric fields: boundary, holes, obstacles)
  std::vector<CellRect> rects;  ///< map fields: the merged blocked and outside cells
};

/// Test-only choices that build deliberately wrong geometry.
struct GeometryOptions {
  /// Wind the boundary chain counter-clockwise, which lets robots out (tests show this).
  bool counter_clockwise_boundary = false;
};

/// Static geometry of a field. Map fields: blocked and outside cells as merged boxes, plus a
/// one-cell frame of boxes around the array. Metric fields: the boundary as a clockwise loop,
/// holes and obstacles as counter-clockwise loops.
StaticGeometry build_static_geometry(const core::FieldSpec& field, GeometryOptions options = {});

}  // namespace fieldcov::physics
