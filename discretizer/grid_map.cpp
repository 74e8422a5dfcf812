#include "discretizer/grid_map.h"

#include <algorithm>
#include <deque>
#include <string>

#include "core/layout.h"
#include "discretizer/cspace.h"

namespace fieldcov::discretizer {

int GridMap::free_count() const {
  return static_cast<int>(std::count(cells.begin(), cells.end(), CellClass::Free));
}

GridMap rasterize(const core::Scenario& scenario) {
  const core::FieldSpec& field = scenario.field;
  if (!field.has_map()) return rasterize_metric(field, scenario.robots.radius);
  GridMap map;
  map.cols = field.cols;
  map.rows = field.rows;
  map.cells.resize(field.cells.size());
  for (std::size_t i = 0; i < field.cells.size(); ++i) {
    switch (field.cells[i]) {
      case core::MapCell::Free:
        map.cells[i] = CellClass::Free;
        break;
      case core::MapCell::Blocked:
        map.cells[i] = CellClass::Obstacle;
        break;
      case core::MapCell::Outside:
        map.cells[i] = CellClass::OutOfBounds;
        break;
    }
  }
  return map;
}

std::vector<core::Cell> start_cells(const core::Scenario& scenario, int count) {
  if (scenario.field.has_map())
    return core::resolve_starts(scenario, count, core::map_grid(scenario.field));
  const GridMap map = rasterize(scenario);
  const GridFrame frame = grid_frame(scenario.field);
  core::StartGrid grid;
  grid.cols = map.cols;
  grid.rows = map.rows;
  grid.cell = [&map](core::Cell c) {
    switch (map.at(c.col, c.row)) {
      case CellClass::Free:
        return core::MapCell::Free;
      case CellClass::Obstacle:
        return core::MapCell::Blocked;
      case CellClass::OutOfBounds:
        break;
    }
    return core::MapCell::Outside;
  };
  // Points beyond the frame's box give (-1, -1) before GridFrame::cell_at converts to int.
  grid.cell_at = [&frame](const core::Point& p) {
    const double w = frame.cols * frame.cell_size;
    const double h = frame.rows * frame.cell_size;
    const core::Point d = p - frame.origin;
    if (!(d.x() >= 0.0 && d.x() < w && d.y() >= 0.0 && d.y() < h)) return core::Cell{-1, -1};
    return frame.cell_at(p);
  };
  return core::resolve_starts(scenario, count, grid);
}

std::vector<std::uint8_t> reachable_mask(const GridMap& map,
                                         const std::vector<core::Cell>& starts) {
  std::vector<std::uint8_t> mask(map.cells.size(), 0);
  std::deque<core::Cell> queue;
  for (const core::Cell& s : starts) {
    if (map.at(s.col, s.row) == CellClass::Free && !mask[map.index(s)]) {
      mask[map.index(s)] = 1;
      queue.push_back(s);
    }
  }
  constexpr int kDc[4] = {-1, 0, 1, 0};
  constexpr int kDr[4] = {0, -1, 0, 1};
  while (!queue.empty()) {
    const core::Cell c = queue.front();
    queue.pop_front();
    for (int d = 0; d < 4; ++d) {
      const core::Cell n{c.col + kDc[d], c.row + kDr[d]};
      if (map.at(n.col, n.row) != CellClass::Free || mask[map.index(n)]) continue;
      mask[map.index(n)] = 1;
      queue.push_back(n);
    }
  }
  return mask;
}

LowerBounds lower_bounds(const GridMap& map, const std::vector<std::uint8_t>& target,
                         const std::vector<core::Cell>& starts, int actions) {
  const std::int64_t n = static_cast<std::int64_t>(starts.size());
  FIELDCOV_ASSERT(n > 0);
  std::int64_t free_of[2] = {0, 0};  // target cells of each checkerboard colour
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      if (target[static_cast<std::size_t>(r) * map.cols + c]) ++free_of[(c + r) & 1];
    }
  }
  std::int64_t robots_on[2] = {0, 0};
  for (const core::Cell& s : starts) ++robots_on[(s.col + s.row) & 1];

  LowerBounds b;
  const std::int64_t f = free_of[0] + free_of[1];
  b.counting = std::max<std::int64_t>(0, (f - n + n - 1) / n);
  if (actions != 4) {
    b.parity = b.counting;
    return b;
  }
  // In T steps a robot makes at most T moves, alternating colours from its start colour: at most
  // ceil(T/2) new cells of the other colour and floor(T/2) of its own.
  auto enough = [&](std::int64_t t) {
    for (int x = 0; x < 2; ++x) {
      const std::int64_t need = free_of[x] - robots_on[x];
      const std::int64_t can = robots_on[x] * (t / 2) + robots_on[1 - x] * ((t + 1) / 2);
      if (can < need) return false;
    }
    return true;
  };
  std::int64_t t = b.counting;
  while (!enough(t)) ++t;
  b.parity = t;
  return b;
}

}  // namespace fieldcov::discretizer
