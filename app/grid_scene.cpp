#include "app/grid_scene.h"

namespace fieldcov::app {

core::Point cell_centre(const env::GridWorld& world, double cell_size, core::Cell c) {
  return {(c.col + 0.5) * cell_size, (world.map().rows - c.row - 0.5) * cell_size};
}

render::Scene raster_scene(const discretizer::GridMap& map, double cell_size, bool obstacle_rects,
                           const std::function<std::uint16_t(core::Cell)>& first_robot) {
  render::Scene s;
  s.width = map.cols * cell_size;
  s.height = map.rows * cell_size;
  s.grid.cols = map.cols;
  s.grid.rows = map.rows;
  s.grid.cell_size = cell_size;
  const std::size_t n = static_cast<std::size_t>(map.cols) * map.rows;
  s.grid.cells.resize(n);
  s.grid.first_robot.assign(n, 0);
  for (int row = 0; row < map.rows; ++row) {
    for (int col = 0; col < map.cols; ++col) {
      const std::size_t i = static_cast<std::size_t>(map.index({col, row}));
      switch (map.at(col, row)) {
        case discretizer::CellClass::Free:
          s.grid.cells[i] = render::SceneCell::Free;
          break;
        case discretizer::CellClass::Obstacle: {
          s.grid.cells[i] = render::SceneCell::Obstacle;
          if (!obstacle_rects) break;
          // One rectangle per horizontal run of obstacle cells (fewer polygons, same area).
          if (col > 0 && map.at(col - 1, row) == discretizer::CellClass::Obstacle) break;
          int end = col + 1;
          while (end < map.cols && map.at(end, row) == discretizer::CellClass::Obstacle) ++end;
          const double x0 = col * cell_size, x1 = end * cell_size;
          const double y1 = (map.rows - row) * cell_size, y0 = y1 - cell_size;
          s.obstacles.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
          break;
        }
        case discretizer::CellClass::OutOfBounds:
          s.grid.cells[i] = render::SceneCell::OutOfBounds;
          break;
      }
      if (first_robot) s.grid.first_robot[i] = first_robot({col, row});
    }
  }
  return s;
}

render::Scene grid_scene(const env::GridWorld& world, const env::GridState& state, double cell_size,
                         const GridSceneOptions& options) {
  const bool coverage = options.coverage && !state.first_robot.empty();
  render::Scene s =
      raster_scene(world.map(), cell_size, true,
                   coverage ? std::function<std::uint16_t(core::Cell)>([&](core::Cell c) {
                     return state.first_robot[static_cast<std::size_t>(world.to_padded(c))];
                   })
                            : nullptr);
  for (int r = 0; r < static_cast<int>(state.pos.size()); ++r) {
    const core::Point p = cell_centre(world, cell_size, world.cell_of(state, r));
    s.robots.push_back({p.x(), p.y(), options.robot_radius * cell_size, r + 1});
  }
  if (options.sensing) s.sensing.half_extent = (world.delta() + 0.5) * cell_size;
  apply_labels(s, options, world.robots());
  return s;
}

void apply_labels(render::Scene& s, const GridSceneOptions& options, int robots) {
  s.sensing.fill = options.sensing_fill;
  s.overlay = options.overlay;
  if (options.legend) {
    s.legend_title = "Covered first by robot";
    s.legend_robots = robots;
  }
}

void TrailRecorder::add(const env::GridWorld& world, const env::GridState& state,
                        double cell_size) {
  std::vector<core::Point> points;
  for (std::size_t r = 0; r < state.pos.size(); ++r)
    points.push_back(cell_centre(world, cell_size, world.cell_of(state, static_cast<int>(r))));
  add(points);
}

void TrailRecorder::add(const std::vector<core::Point>& points) {
  m_trails.resize(points.size());
  for (std::size_t r = 0; r < points.size(); ++r) {
    const core::Point& p = points[r];
    auto& t = m_trails[r];
    if (t.empty() || !t.back().isApprox(p)) t.push_back(p);
    if (m_limit > 0 && t.size() > m_limit) t.erase(t.begin());
  }
}

}  // namespace fieldcov::app
