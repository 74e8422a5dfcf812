#include "app/physics_scene.h"

namespace fieldcov::app {

core::Point scene_point(const env::PhysicsCoverageWorld& world, const core::Point& p) {
  return p - world.frame().origin;
}

std::vector<core::Point> robot_points(const env::PhysicsCoverageWorld& world,
                                      const env::PhysicsCoverageState& state) {
  std::vector<core::Point> out;
  if (!state.physics) return out;
  for (int r = 0; r < world.robots(); ++r)
    out.push_back(scene_point(world, state.physics->position(r)));
  return out;
}

render::Scene physics_scene(const env::PhysicsCoverageWorld& world,
                            const env::PhysicsCoverageState& state,
                            const GridSceneOptions& options) {
  const discretizer::GridFrame& frame = world.frame();
  const double cs = frame.cell_size;
  const core::FieldSpec& field = world.scenario().field;
  const bool coverage = options.coverage && !state.first_robot.empty();
  // Cells under a robot centre right now (mid-step frames): covered as soon as the step ends.
  std::vector<std::uint16_t> live;
  if (coverage && state.physics) {
    live.assign(state.first_robot.size(), 0);
    for (int r = 0; r < world.robots(); ++r) {
      const core::Cell c = frame.cell_at(state.physics->position(r));
      if (frame.contains(c)) {
        const auto p = static_cast<std::size_t>(world.to_padded(c));
        if (live[p] == 0) live[p] = static_cast<std::uint16_t>(r + 1);
      }
    }
  }
  // Map fields: obstacle cells are the geometry. Metric fields: the raster shows the cells the
  // robots can use (configuration space), and the true polygons are drawn as outlines on top.
  render::Scene s = raster_scene(
      world.map(), cs, field.has_map(),
      coverage ? std::function<std::uint16_t(core::Cell)>([&](core::Cell c) -> std::uint16_t {
        const auto p = static_cast<std::size_t>(world.to_padded(c));
        if (state.first_robot[p] != 0) return state.first_robot[p];
        return live.empty() || world.map().at(c.col, c.row) != discretizer::CellClass::Free
                   ? 0
                   : live[p];
      })
               : nullptr);
  if (!field.has_map()) {
    auto shifted = [&](const core::Polygon& poly) {
      core::Polygon out;
      for (const core::Point& p : poly) out.push_back(scene_point(world, p));
      return out;
    };
    s.outlines.push_back(shifted(field.boundary));
    for (const core::Polygon& h : field.holes) s.outlines.push_back(shifted(h));
    for (const core::Polygon& o : field.obstacles) s.outlines.push_back(shifted(o));
  }
  const std::vector<core::Point> at = robot_points(world, state);
  for (std::size_t r = 0; r < at.size(); ++r) {
    // Each robot at its own size: a [[robots.group]] fleet mixes radii.
    const int robot = static_cast<int>(r);
    render::SceneRobot drawn{at[r].x(), at[r].y(), state.physics->radius(robot), robot + 1};
    if (state.physics->model(robot).drive == core::Drive::Differential) {
      drawn.has_heading = true;  // its front, which a turn-then-drive primitive turns first
      drawn.heading = state.physics->heading(robot);
    }
    s.robots.push_back(drawn);
  }
  if (options.sensing) {
    const bool disc = world.scenario().sensing.shape == core::SensingShape::Disc;
    s.sensing.disc = disc;
    s.sensing.half_extent = disc ? world.delta() * cs : (world.delta() + 0.5) * cs;
  }
  apply_labels(s, options, world.robots());
  return s;
}

}  // namespace fieldcov::app
