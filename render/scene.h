#pragma once
// A Scene is a plain snapshot of what to draw, in metres (x right, y up), built from any world's
// state by an adapter outside render/ (see app/grid_scene.h). The renderer reads nothing else,
// so a world whose robots move continuously only has to fill in poses.
#include <cstdint>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace fieldcov::render {

/// Class of one raster cell, as drawn.
enum class SceneCell : std::uint8_t { Free, Obstacle, OutOfBounds };

/// The field's grid raster. Cell (col, row) spans x in [col, col + 1) * cell_size and, row 0
/// being the top row, y in [rows - row - 1, rows - row) * cell_size.
struct SceneGrid {
  int cols = 0;
  int rows = 0;
  double cell_size = 1.0;                  ///< metres per cell
  std::vector<SceneCell> cells;            ///< row-major, rows * cols
  std::vector<std::uint16_t> first_robot;  ///< row-major: 1 + robot that covered it first, 0 = not
  bool draw_lines = true;                  ///< thin grid lines between cells
};

/// One robot, as drawn.
struct SceneRobot {
  double x = 0.0;            ///< centre, metres
  double y = 0.0;            ///< centre, metres
  double radius = 0.3;       ///< metres
  int id = 1;                ///< 1-based; picks the palette colour and is written on the disc
  bool has_heading = false;  ///< draw `heading` as a line from the centre to the rim
  double heading = 0.0;      ///< radians from +x (differential-drive robots)
};

/// What a robot senses: a square window (the paper) or a disc, around its centre.
struct SceneSensing {
  bool disc = false;       ///< false: square window of half side `half_extent`
  double half_extent = 0;  ///< metres: half side of the window, or the disc radius
  bool fill = true;        ///< tint the window (blending costs fill rate; outlines are cheap)
};

/// A snapshot to draw. Everything is optional except the field size.
struct Scene {
  double width = 0.0;   ///< field extent in metres (x from 0)
  double height = 0.0;  ///< field extent in metres (y from 0)
  SceneGrid grid;       ///< raster and coverage (cols = 0: none)
  std::vector<core::Polygon>
      obstacles;                        ///< metres; when given, Obstacle cells are drawn from these
  std::vector<core::Polygon> outlines;  ///< field boundary and holes, metres
  std::vector<SceneRobot> robots;       ///< drawn in order
  SceneSensing sensing;                 ///< half_extent 0: no sensing window
  std::vector<std::vector<core::Point>> trails;  ///< per robot (index = id - 1), metres
  bool show_ids = true;                          ///< write each robot's id on its disc
  std::vector<std::string> overlay;              ///< text lines in a band above the field (UTF-8)
  std::string legend_title;                      ///< non-empty: draw a robot-colour legend
  int legend_robots = 0;                         ///< robots listed in the legend
};

}  // namespace fieldcov::render
