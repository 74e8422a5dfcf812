#pragma once
// Test fields of the physics tests and a check that a robot centre keeps clear of the geometry.
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "discretizer/cspace.h"
#include "discretizer/grid_map.h"

namespace fieldcov::physics::test {

inline core::Scenario metric_scenario(const std::string& field, const std::string& extra = "") {
  const std::string text = "name = \"physics\"\n[field]\ncell_size = 1.0\n" + field +
                           "\n[robots]\nradius = 0.3\nmax_speed = 1.0\nmax_accel = 2.0\n" + extra;
  return core::load_scenario_string(text, "physics.toml");
}

/// An L: 8 x 3 along the bottom, 3 x 8 up the left side.
inline const char* kLField = "boundary = [[0,0],[8,0],[8,3],[3,3],[3,8],[0,8]]";
/// A 9 x 7 room with a concave U-shaped obstacle opening downward.
inline const char* kConcaveField =
    "boundary = [[0,0],[9,0],[9,7],[0,7]]\n"
    "[[field.obstacle]]\n"
    "polygon = [[2,2],[3,2],[3,4],[6,4],[6,2],[7,2],[7,5],[2,5]]";
/// A 8 x 8 room with a square hole in the middle.
inline const char* kHoleField =
    "boundary = [[0,0],[8,0],[8,8],[0,8]]\nholes = [[[3,3],[5,3],[5,5],[3,5]]]";

/// Distinct random Free cells of a raster.
inline std::vector<core::Cell> random_free_cells(const discretizer::GridMap& map, int n,
                                                 core::Rng& rng) {
  std::vector<core::Cell> free;
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      if (map.at(c, r) == discretizer::CellClass::Free) free.push_back({c, r});
    }
  }
  std::vector<core::Cell> out;
  while (static_cast<int>(out.size()) < n) {
    const core::Cell c = free[rng.below(free.size())];
    bool taken = false;
    for (const core::Cell& o : out) taken = taken || o == c;
    if (!taken) out.push_back(c);
  }
  return out;
}

/// How deep (metres) a disc of `radius` at p reaches into the field's geometry: <= 0 when clear,
/// +infinity when the centre is outside the field or inside an obstacle or hole.
inline double penetration(const core::FieldSpec& field, const core::Point& p, double radius) {
  double worst = -radius;
  if (field.has_map()) {
    const discretizer::GridFrame frame = discretizer::grid_frame(field);
    const core::Cell at = frame.cell_at(p);
    if (!frame.contains(at) || field.at(at.col, at.row) != core::MapCell::Free) return INFINITY;
    const double cs = field.cell_size;
    for (int r = at.row - 1; r <= at.row + 1; ++r) {
      for (int c = at.col - 1; c <= at.col + 1; ++c) {
        const bool blocked = !frame.contains({c, r}) || field.at(c, r) != core::MapCell::Free;
        if (!blocked) continue;
        const double x0 = c * cs;
        const double y0 = (field.rows - r - 1) * cs;
        const double dx = std::max({x0 - p.x(), 0.0, p.x() - (x0 + cs)});
        const double dy = std::max({y0 - p.y(), 0.0, p.y() - (y0 + cs)});
        worst = std::max(worst, radius - std::sqrt(dx * dx + dy * dy));
      }
    }
    return worst;
  }
  if (!core::point_in_polygon(p, field.boundary)) return INFINITY;
  worst = std::max(worst, radius - discretizer::distance_to_outline(p, field.boundary));
  for (const auto* set : {&field.holes, &field.obstacles}) {
    for (const core::Polygon& poly : *set) {
      if (core::point_in_polygon(p, poly)) return INFINITY;
      worst = std::max(worst, radius - discretizer::distance_to_outline(p, poly));
    }
  }
  return worst;
}

}  // namespace fieldcov::physics::test
