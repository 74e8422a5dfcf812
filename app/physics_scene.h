#pragma once
// The adapter from the physics world to render's Scene, beside app/grid_scene.h: the raster the
// robots learn on, coverage by first robot, the field's true geometry as outlines (metric
// fields), and the robot discs at their continuous poses.
#include <vector>

#include "app/grid_scene.h"
#include "env/physics_world.h"
#include "render/scene.h"

namespace fieldcov::app {

/// Scene coordinates (metres from the raster's lower-left corner) of a world point.
core::Point scene_point(const env::PhysicsCoverageWorld& world, const core::Point& p);

/// The robots' centres in scene coordinates.
std::vector<core::Point> robot_points(const env::PhysicsCoverageWorld& world,
                                      const env::PhysicsCoverageState& state);

/// A Scene of `world` in `state`. Mid-way through a joint step (videos), the cells under the
/// robots' centres are drawn covered already: coverage is swept, so they will be once the joint
/// step ends. options.robot_radius is ignored: each disc is drawn at its robot's own radius (a
/// [[robots.group]] fleet mixes sizes), and a differential robot's disc shows its heading.
render::Scene physics_scene(const env::PhysicsCoverageWorld& world,
                            const env::PhysicsCoverageState& state,
                            const GridSceneOptions& options = {});

/// The same for both worlds, so templated code picks the right adapter.
/// `cell_size` is the scenario's (the grid world does not keep it; the physics world has its
/// frame).
inline render::Scene scene_of(const env::GridWorld& world, const env::GridState& state,
                              double cell_size, const GridSceneOptions& options) {
  return grid_scene(world, state, cell_size, options);
}
inline render::Scene scene_of(const env::PhysicsCoverageWorld& world,
                              const env::PhysicsCoverageState& state, double /*cell_size*/,
                              const GridSceneOptions& options) {
  return physics_scene(world, state, options);
}

}  // namespace fieldcov::app
