#pragma once
// The grid frame of a field (which square of the plane each cell covers) and the configuration-
// space raster of a metric field: a cell is Free when a robot disc centred in it fits.
#include "core/scenario.h"
#include "discretizer/grid_map.h"

namespace fieldcov::discretizer {

/// Where the grid lies in the plane. Cell (col, row) spans x in [ox + col cs, ox + (col + 1) cs]
/// and y in [oy + (rows - row - 1) cs, oy + (rows - row) cs]: y up, row 0 at the top.
struct GridFrame {
  core::Point origin{0.0, 0.0};  ///< metres: lower-left corner of the bottom-left cell
  double cell_size = 1.0;        ///< metres per cell
  int cols = 0;                  ///< cells
  int rows = 0;                  ///< cells

  /// Centre of a cell, in metres (also for cells beyond the array).
  core::Point centre(core::Cell c) const {
    return {origin.x() + (c.col + 0.5) * cell_size, origin.y() + (rows - c.row - 0.5) * cell_size};
  }
  /// The cell whose square holds p (metres); may lie beyond the array.
  core::Cell cell_at(const core::Point& p) const;
  /// Whether a cell lies inside the array.
  bool contains(core::Cell c) const {
    return c.col >= 0 && c.row >= 0 && c.col < cols && c.row < rows;
  }
};

/// The frame of a field: a map's own array at the origin, or the metric field's bounding box
/// (lower-left corner at the origin of the frame) covered by whole cells.
GridFrame grid_frame(const core::FieldSpec& field);

/// Distance in metres from p to the closest point of the polygon's edges (its outline).
double distance_to_outline(const core::Point& p, const core::Polygon& polygon);

/// Raster of a metric field for discs of `radius` metres. A cell is OutOfBounds when its centre
/// lies outside the boundary or inside a hole; Free when the disc at its centre lies within the
/// boundary and touches no hole or obstacle (distance >= radius from every outline, centre inside
/// none); Obstacle otherwise.
GridMap rasterize_metric(const core::FieldSpec& field, double radius);

}  // namespace fieldcov::discretizer
