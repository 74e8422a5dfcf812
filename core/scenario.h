#pragma once
// The scenario: everything fixed about a study (field, robots, sensing, reward, learner, physics).
// A loaded Scenario never changes; all that changes during an episode lives in a world's state.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"

namespace fieldcov::core {

/// A point in metres, x right, y up.
using Point = Eigen::Vector2d;
/// A closed polygon given by its vertices (the last vertex connects to the first).
using Polygon = std::vector<Point>;

/// A grid cell, column to the right and row downward, row 0 at the top (as in the map picture).
struct Cell {
  int col = 0;
  int row = 0;
  bool operator==(const Cell&) const = default;
};

/// What a map character says of a cell.
enum class MapCell : std::uint8_t { Free, Blocked, Outside };

/// The field. Exactly one form is set: `map` (an ASCII picture) or `boundary` (metric polygons).
struct FieldSpec {
  double cell_size = 1.0;  ///< metres per grid cell

  // ASCII map form: '#' obstacle or wall, '.' free, '@' outside the field, digit k = start of robot
  // k.
  int cols = 0;                                 ///< map width in cells (0 when the field is metric)
  int rows = 0;                                 ///< map height in cells
  std::vector<MapCell> cells;                   ///< row-major, rows * cols
  std::vector<std::optional<Cell>> map_starts;  ///< index k-1 holds the start of robot k, if drawn

  // Metric form (metres, y up): parsed and validated; the physics world uses it.
  Polygon boundary;                ///< any simple polygon, stored counter-clockwise
  std::vector<Polygon> holes;      ///< stored counter-clockwise
  std::vector<Polygon> obstacles;  ///< stored counter-clockwise, concave allowed

  bool has_map() const { return cols > 0; }
  MapCell at(int col, int row) const { return cells[static_cast<std::size_t>(row) * cols + col]; }
};

/// Robot team.
struct RobotsSpec {
  int count = 1;        ///< robots in the team; defaults to the number of start digits in the map
  int actions = 4;      ///< 4 (left, up, right, down) or 8 (plus diagonals)
  double radius = 0.3;  ///< metres (physics world)
  double max_speed = 1.0;  ///< m/s
  double max_accel = 2.0;  ///< m/s^2
};

enum class SensingShape : std::uint8_t { Square, Disc };
enum class SensingMemory : std::uint8_t { Shared, None };

/// What a robot sees.
struct SensingSpec {
  int radius = 2;                             ///< delta, in cells: the window is (2 delta + 1)^2
  SensingShape shape = SensingShape::Square;  ///< "square" (the paper) or "disc"
  bool occlusion = false;                     ///< line of sight by ray casts (physics world)
  SensingMemory memory = SensingMemory::Shared;
};

/// The paper's reward, eq. (3): +new_cell for an uncovered cell, else -revisit * visit count.
struct RewardSpec {
  double new_cell = 10.0;  ///< a
  double revisit = 1.0;    ///< b
};

/// Q-learning hyperparameters (the paper's values by default).
struct LearnerSpec {
  double alpha = 0.01;
  double gamma = 0.6;
  double epsilon = 0.8;
  double decay = 0.99;  ///< epsilon is multiplied by this before each episode
  int episodes = 1000;
  std::int64_t max_steps = 100000;  ///< safety cap on joint steps per episode
};

/// Box2D settings (physics world).
struct PhysicsSpec {
  double dt = 1.0 / 60.0;  ///< seconds per physics step
  int velocity_iterations = 8;
  int position_iterations = 3;
};

/// A loaded, validated scenario.
struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1111;  ///< layout seed
  std::string source;         ///< path the scenario was loaded from ("" when built in code)
  FieldSpec field;
  RobotsSpec robots;
  SensingSpec sensing;
  RewardSpec reward;
  LearnerSpec learner;
  PhysicsSpec physics;
};

/// One `--set KEY=VALUE` override, applied by dotted path before validation.
struct Override {
  std::string key;    ///< dotted path, e.g. "learner.alpha"
  std::string value;  ///< TOML value text ("0.1", "true", "[1,2]"); bare words are taken as strings
  std::string
      origin;  ///< how the user wrote it, for messages ("--robots 9"); "" = "--set KEY=VALUE"
};

/// Parses "KEY=VALUE" as given on the command line; throws InputError when there is no '='.
Override parse_override(const std::string& text);

/// Loads a scenario from a TOML file, applies overrides, validates. Throws InputError.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

/// The same from TOML text in memory; `source_name` is used in error messages.
Scenario load_scenario_string(const std::string& toml_text, const std::string& source_name,
                              const std::vector<Override>& overrides = {});

/// Every key a scenario file may contain, dotted (for "did you mean" and documentation).
const std::vector<std::string>& known_keys();

}  // namespace fieldcov::core
