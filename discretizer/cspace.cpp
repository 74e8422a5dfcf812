#include "discretizer/cspace.h"

#include <algorithm>
#include <cmath>

#include "core/geometry.h"

namespace fieldcov::discretizer {

namespace {
double distance_to_segment(const core::Point& p, const core::Point& a, const core::Point& b) {
  const core::Point ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}
}  // namespace

core::Cell GridFrame::cell_at(const core::Point& p) const {
  const int col = static_cast<int>(std::floor((p.x() - origin.x()) / cell_size));
  const int from_bottom = static_cast<int>(std::floor((p.y() - origin.y()) / cell_size));
  return {col, rows - 1 - from_bottom};
}

GridFrame grid_frame(const core::FieldSpec& field) {
  GridFrame frame;
  frame.cell_size = field.cell_size;
  if (field.has_map()) {
    frame.cols = field.cols;
    frame.rows = field.rows;
    return frame;
  }
  FIELDCOV_ASSERT(!field.boundary.empty());
  core::Point lo = field.boundary.front();
  core::Point hi = lo;
  for (const core::Point& p : field.boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  frame.origin = lo;
  frame.cols = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / field.cell_size)));
  frame.rows = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / field.cell_size)));
  return frame;
}

double distance_to_outline(const core::Point& p, const core::Polygon& polygon) {
  double best = INFINITY;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best, distance_to_segment(p, polygon[i], polygon[(i + 1) % n]));
  }
  return best;
}

GridMap rasterize_metric(const core::FieldSpec& field, double radius) {
  FIELDCOV_ASSERT(!field.has_map());
  const GridFrame frame = grid_frame(field);
  GridMap map;
  map.cols = frame.cols;
  map.rows = frame.rows;
  map.cells.assign(static_cast<std::size_t>(frame.cols) * frame.rows, CellClass::Obstacle);
  for (int row = 0; row < frame.rows; ++row) {
    for (int col = 0; col < frame.cols; ++col) {
      const core::Point c = frame.centre({col, row});
      CellClass& cell = map.cells[static_cast<std::size_t>(row) * frame.cols + col];
      bool in_hole = false;
      for (const core::Polygon& hole : field.holes) {
        // A centre on a hole's outline is still in the field (and then touches the hole).
        if (core::point_in_polygon(c, hole) && distance_to_outline(c, hole) > 0.0) in_hole = true;
      }
      if (!core::point_in_polygon(c, field.boundary) || in_hole) {
        cell = CellClass::OutOfBounds;
        continue;
      }
      bool fits = distance_to_outline(c, field.boundary) >= radius;
      for (const auto* set : {&field.holes, &field.obstacles}) {
        for (const core::Polygon& p : *set) {
          if (!fits) break;
          fits = distance_to_outline(c, p) >= radius && !core::point_in_polygon(c, p);
        }
      }
      cell = fits ? CellClass::Free : CellClass::Obstacle;
    }
  }
  return map;
}

}  // namespace fieldcov::discretizer
