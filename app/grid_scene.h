#pragma once
// The adapter from the grid world to render's Scene. It lives in app/ because it is the one
// place that knows both sides: render/ reads only Scene (and core), env/ knows nothing of
// drawing. A physics-world adapter would sit next to it and fill in continuous poses.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "env/grid_world.h"
#include "render/scene.h"

namespace fieldcov::app {

/// What to draw of a grid-world state.
struct GridSceneOptions {
  bool sensing = true;               ///< each robot's (2 delta + 1)^2 observation window
  bool sensing_fill = true;          ///< tint the windows (off in videos: fill rate)
  bool coverage = true;              ///< colour covered cells by the robot that covered them first
  double robot_radius = 0.38;        ///< disc radius in cells
  std::vector<std::string> overlay;  ///< text lines above the field
  bool legend = false;               ///< robot-colour legend below the field
};

/// The raster part of a scene: cells, and with `obstacle_rects` one rectangle per run of
/// obstacle cells. `first_robot(cell)` gives 1 + the robot that covered a cell first (0: not
/// covered); pass nullptr to leave coverage out.
render::Scene raster_scene(const discretizer::GridMap& map, double cell_size, bool obstacle_rects,
                           const std::function<std::uint16_t(core::Cell)>& first_robot);

/// The parts of a scene both worlds' adapters take from the options alone: the sensing fill, the
/// overlay lines and the robot-colour legend (for `robots` robots).
void apply_labels(render::Scene& scene, const GridSceneOptions& options, int robots);

/// Centre of a map cell in metres (x right, y up; row 0 at the top).
core::Point cell_centre(const env::GridWorld& world, double cell_size, core::Cell c);

/// A Scene of `world` in `state`: raster, obstacles (a rectangle per run of cells), coverage by
/// first robot, robot discs and windows.
render::Scene grid_scene(const env::GridWorld& world, const env::GridState& state, double cell_size,
                         const GridSceneOptions& options = {});

/// Records each robot's path (cell centres, metres) over an episode, for trails.
class TrailRecorder {
 public:
  /// Appends the robots' current cells; repeats of the last point are skipped.
  void add(const env::GridWorld& world, const env::GridState& state, double cell_size);
  /// Appends one point per robot (metres); repeats of the last point are skipped.
  void add(const std::vector<core::Point>& points);
  /// Keeps at most `n` points per robot (the most recent).
  void limit(std::size_t n) { m_limit = n; }
  /// Per robot paths.
  const std::vector<std::vector<core::Point>>& trails() const { return m_trails; }
  /// Forgets all paths.
  void clear() { m_trails.clear(); }

 private:
  std::vector<std::vector<core::Point>> m_trails;
  std::size_t m_limit = 0;
};

}  // namespace fieldcov::app
