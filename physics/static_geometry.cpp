#include "physics/static_geometry.h"

#include <algorithm>

#include "core/geometry.h"

namespace fieldcov::physics {

std::vector<CellRect> merge_cells(const std::vector<std::uint8_t>& mask, int cols, int rows) {
  FIELDCOV_ASSERT(mask.size() == static_cast<std::size_t>(cols) * rows);
  std::vector<std::uint8_t> todo = mask;
  auto at = [&](int c, int r) -> std::uint8_t& {
    return todo[static_cast<std::size_t>(r) * cols + c];
  };
  std::vector<CellRect> rects;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (!at(c, r)) continue;
      int w = 1;
      while (c + w < cols && at(c + w, r)) ++w;
      int h = 1;
      while (r + h < rows) {
        bool full = true;
        for (int k = 0; k < w && full; ++k) full = at(c + k, r + h) != 0;
        if (!full) break;
        ++h;
      }
      for (int rr = r; rr < r + h; ++rr) {
        for (int k = 0; k < w; ++k) at(c + k, rr) = 0;
      }
      rects.push_back({c, r, w, h});
    }
  }
  return rects;
}

StaticGeometry build_static_geometry(const core::FieldSpec& field, GeometryOptions options) {
  StaticGeometry g;
  if (field.has_map()) {
    std::vector<std::uint8_t> mask(field.cells.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = field.cells[i] != core::MapCell::Free;
    g.rects = merge_cells(mask, field.cols, field.rows);
    const double cs = field.cell_size;
    for (const CellRect& r : g.rects) {
      // Rows count down from the top; y counts up from the bottom.
      g.boxes.push_back({{r.col * cs, (field.rows - r.row - r.rows) * cs},
                         {(r.col + r.cols) * cs, (field.rows - r.row) * cs}});
    }
    // A frame one cell thick around the array, so a free edge cell does not open onto nothing.
    const double w = field.cols * cs;
    const double h = field.rows * cs;
    g.boxes.push_back({{-cs, -cs}, {w + cs, 0.0}});
    g.boxes.push_back({{-cs, h}, {w + cs, h + cs}});
    g.boxes.push_back({{-cs, 0.0}, {0.0, h}});
    g.boxes.push_back({{w, 0.0}, {w + cs, h}});
    return g;
  }
  core::Polygon boundary = core::counter_clockwise(field.boundary);
  if (!options.counter_clockwise_boundary) std::reverse(boundary.begin(), boundary.end());
  g.loops.push_back({boundary});
  for (const auto* set : {&field.holes, &field.obstacles}) {
    for (const core::Polygon& p : *set) g.loops.push_back({core::counter_clockwise(p)});
  }
  return g;
}

}  // namespace fieldcov::physics
