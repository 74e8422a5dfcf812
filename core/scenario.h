#pragma once
// The scenario: everything fixed about a study (field, robots, sensing, reward, learner, physics).
// A loaded Scenario never changes; all that changes during an episode lives in a world's state.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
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

/// Limits on what a scenario may ask for, so that a hostile or mistaken file fails fast instead of
/// exhausting memory or time. Every limit is reported as an InputError naming the key.
namespace limits {
inline constexpr std::size_t kMaxFileBytes = 16u << 20;  ///< scenario and .map files: 16 MiB
inline constexpr int kMaxKeyDepth = 64;            ///< dotted key parts and nesting of [ and {
inline constexpr int kMaxGridSide = 4096;          ///< cells per side of a map or metric raster
inline constexpr std::size_t kMaxVertices = 4096;  ///< vertices of one polygon
inline constexpr std::size_t kMaxTotalVertices = 16384;  ///< vertices of all polygons together
inline constexpr int kCircleSides = 32;          ///< sides of a circle obstacle unless given
inline constexpr int kMaxSeparation = 64;        ///< robots.min_separation, cells
inline constexpr std::size_t kMaxStarts = 1024;  ///< entries of robots.starts
inline constexpr int kMaxRobots = 1024;          ///< robots.count (as many as robots.starts holds)
inline constexpr int kMaxSensingRadius = 6;      ///< sensing.radius (discretizer::kMaxDelta)
/// learner.max_states: 2^40 states (49 TiB of Q-table at 49 bytes a state, beyond any machine)
inline constexpr std::int64_t kMaxQStates = std::int64_t{1} << 40;
}  // namespace limits

/// `field.random.kind`: what [field.random] generates. Scatter is the paper's generator (single
/// cells and blobs); the others draw a whole floor plan on the field's array (core/field_kinds.h),
/// then keep one connected free region.
enum class LayoutKind : std::uint8_t { Scatter, Rooms, Maze, Warehouse, Cave };

/// The `field.random.kind` names, in LayoutKind order.
inline constexpr std::array<std::string_view, 5> kLayoutKindNames{"scatter", "rooms", "maze",
                                                                  "warehouse", "cave"};

/// `[field.random.rooms]`: an office floor. The interior is split recursively (binary space
/// partition) by one-cell walls until no room is wider or taller than `max_size`, no room
/// narrower than `min_size`; each split wall gets one door of `door_width` cells, so every room
/// is reachable from every other.
struct RoomsSpec {
  int min_size = 5;    ///< smallest room side, cells (inside its walls)
  int max_size = 12;   ///< largest room side, cells; at least 2 * min_size + 1
  int door_width = 1;  ///< cells per door, at most min_size
};

/// `[field.random.maze]`: a maze of corridors `corridor_width` cells wide between walls
/// `wall_thickness` cells thick (also the outer wall), carved by a randomized depth-first search
/// (a perfect maze: one path between any two corridors); `loops` opens each remaining inner wall
/// with that probability.
struct MazeSpec {
  int corridor_width = 1;
  int wall_thickness = 1;
  double loops = 0.0;
};

/// `[field.random.warehouse]`: rows of shelves `shelf_depth` cells deep with aisles `aisle_width`
/// wide between rows and around them; along a row, shelves of random lengths in
/// [min_shelf_length, max_shelf_length] separated by cross aisles `cross_aisle_width` wide (the
/// same lengths in every row, so cross aisles line up).
struct WarehouseSpec {
  int min_shelf_length = 6;
  int max_shelf_length = 12;
  int shelf_depth = 2;
  int aisle_width = 2;
  int cross_aisle_width = 2;
};

/// `[field.random.cave]`: a cellular automaton. Each interior cell starts as rock with
/// probability `fill`; then `iterations` times, a rock cell stays rock with at least `survival`
/// rock cells among its 8 neighbours and a free cell turns to rock with at least `birth` (cells
/// beyond the array count as rock). The largest free region is kept, the rest filled.
struct CaveSpec {
  double fill = 0.45;
  int iterations = 5;
  int birth = 5;
  int survival = 4;
};

/// `[field.random]`: obstacles generated from a seed on top of a map (or of a walled empty field
/// of `cols` x `rows` cells including the wall ring). The paper's generator: `obstacles` single
/// cells, each uniformly random among the free cells at least `margin` cells from the array's
/// edge (margin 1 keeps the wall ring of the paper's field clear) that are not start cells; before
/// them, `blobs` clusters of up to `blob_size` 4-connected cells grown cell by cell from a random
/// free cell. With `connected` (the default) an obstacle is only put where it does not split the
/// free cells around it into parts, so a connected field stays connected. Each candidate cell is
/// tried once, in random order; the exact (whole-field) part of that test has a budget of
/// 2^20 + 64 per field cell, at most 2^26, cell visits per layout, after which cells needing it
/// are passed over.
struct RandomLayoutSpec {
  /// What is generated; the kinds besides Scatter draw their floor plan first (on the field's
  /// array, keeping the base's blocked and outside cells), then `obstacles` and `blobs` go on top.
  LayoutKind kind = LayoutKind::Scatter;
  RoomsSpec rooms;          ///< kind Rooms
  MazeSpec maze;            ///< kind Maze
  WarehouseSpec warehouse;  ///< kind Warehouse
  CaveSpec cave;            ///< kind Cave
  /// Free cells a generated floor plan must keep (robots.count), else InputError naming `culprit`.
  int min_free = 1;
  std::string culprit;           ///< the key blamed when a floor plan keeps too few free cells
  std::string culprit_value;     ///< its value as written, for that message
  SourceLocation culprit_where;  ///< its location
  int obstacles = 0;             ///< single-cell obstacles
  int blobs = 0;                 ///< clustered blobs
  int blob_size = 4;             ///< cells per blob (fewer when it runs out of room)
  int margin = 1;                ///< cells from the array edge kept clear
  bool connected = true;         ///< never split the free space
  std::vector<MapCell> base;     ///< the field's cells before generation, rows * cols
  std::vector<Cell> keep_free;   ///< cells no obstacle may take (map digits, robots.starts cells)
  SourceLocation where;          ///< of the [field.random] table, for errors when regenerating
};

/// The field. Exactly one form is set: `map` (an ASCII picture) or `boundary` (metric polygons).
struct FieldSpec {
  double cell_size = 1.0;  ///< metres per grid cell

  // ASCII map form: '#' obstacle or wall, '.' free, '@' outside the field, digit k = start of robot
  // k.
  int cols = 0;                                 ///< map width in cells (0 when the field is metric)
  int rows = 0;                                 ///< map height in cells
  std::vector<MapCell> cells;                   ///< row-major, rows * cols
  std::vector<std::optional<Cell>> map_starts;  ///< index k-1 holds the start of robot k, if drawn
  std::string map_file;  ///< the MovingAI .map file the cells came from (as resolved), or ""
  std::optional<RandomLayoutSpec> random;  ///< set when the layout is generated (field.random)

  // Metric form (metres, y up): parsed and validated; the physics world uses it.
  Polygon boundary;                ///< any simple polygon, stored counter-clockwise
  std::vector<Polygon> holes;      ///< stored counter-clockwise
  std::vector<Polygon> obstacles;  ///< stored counter-clockwise, concave allowed

  SourceLocation where;  ///< of field.map, field.boundary or field.map_file (for errors)

  bool has_map() const { return cols > 0; }
  /// Whether obstacles are generated from a seed ([field.random]); see core/layout.h.
  bool has_random_layout() const { return random.has_value(); }
  MapCell at(int col, int row) const { return cells[static_cast<std::size_t>(row) * cols + col]; }
};

/// How the robots' start cells are chosen (`robots.placement`).
enum class Placement : std::uint8_t {
  Map,     ///< "map": the start digits drawn in field.map, robot k at digit k
  Given,   ///< "given": robots.starts, robot k at entry k
  Random,  ///< "random": distinct free cells of the raster, seeded, `min_separation` apart
};

/// One entry of `robots.starts` as written. `robots.starts_unit` says how all entries read:
/// "cell" (the default): `[col, row]` integers, row 0 at the top as in the map picture;
/// "metre": `[x, y]` numbers in metres, y up, in the frame of discretizer/cspace.h (a map's
/// lower-left corner is (0, 0); a metric field's frame starts at its bounding box's lower-left
/// corner, so metres are the boundary's own coordinates). A metric start takes the cell that holds
/// the point.
struct StartSpec {
  bool metric = false;    ///< true: `point` holds metres; false: `cell` holds the cell
  Cell cell;              ///< when !metric
  Point point{0.0, 0.0};  ///< when metric
  SourceLocation where;   ///< of the entry, for errors found against the raster
};

/// `robots.drive`: how a robot moves in the physics world (the grid world moves every robot one
/// cell per joint step whatever its drive).
enum class Drive : std::uint8_t {
  Holonomic,     ///< "holonomic": a disc pushed in any direction (the default)
  Differential,  ///< "differential": two wheels and a heading; turns in place, then drives
};

/// The `robots.drive` names, in Drive order.
inline constexpr std::array<std::string_view, 2> kDriveNames{"holonomic", "differential"};

/// One robot's body and drive, resolved (RobotsSpec::model): lengths in metres, speeds in m/s,
/// accelerations in m/s^2.
struct RobotModel {
  Drive drive = Drive::Holonomic;
  double radius = 0.3;
  double max_speed = 1.0;        ///< holonomic: speed limit; differential: forward speed limit
  double max_accel = 2.0;        ///< holonomic: acceleration limit
  double wheel_base = 0.6;       ///< differential: distance between the wheels
  double max_wheel_speed = 1.0;  ///< differential: speed limit of each wheel
  double max_wheel_accel = 2.0;  ///< differential: acceleration limit of each wheel
  bool operator==(const RobotModel&) const = default;
};

/// One `[[robots.group]]` entry: `count` robots of one model. Keys a group leaves out take the
/// value of the same key in [robots].
struct RobotGroup {
  int count = 1;
  Drive drive = Drive::Holonomic;
  double radius = 0.3;
  double max_speed = 1.0;
  double max_accel = 2.0;
  double wheel_base = 0.0;       ///< 0: 2 * radius
  double max_wheel_speed = 0.0;  ///< 0: max_speed
  double max_wheel_accel = 0.0;  ///< 0: max_accel
  SourceLocation where;          ///< of the entry
};

/// Robot team.
struct RobotsSpec {
  int count = 1;        ///< robots in the team; defaults to the number of start digits in the map
  int actions = 4;      ///< 4 (left, up, right, down) or 8 (plus diagonals)
  double radius = 0.3;  ///< metres (physics world)
  double max_speed = 1.0;  ///< m/s
  double max_accel = 2.0;  ///< m/s^2
  /// From robots.placement; by default "given" when robots.starts is set, else "map" when the
  /// map has start digits, else "random".
  Placement placement = Placement::Random;
  std::vector<StartSpec> starts;  ///< robots.starts (placement Given)
  /// Random placement only: any two starts are at least this many cells apart in Chebyshev
  /// distance (max(|dcol|, |drow|)); 1 = distinct cells, 2 = not even diagonal neighbours.
  int min_separation = 1;
  SourceLocation count_where;       ///< of robots.count (line 0 when defaulted)
  SourceLocation placement_where;   ///< of robots.placement or robots.starts
  SourceLocation separation_where;  ///< of robots.min_separation

  // Drive models and mixed fleets (physics world; drive & noise).
  Drive drive = Drive::Holonomic;  ///< robots.drive
  double wheel_base = 0.0;         ///< metres between the wheels; 0: 2 * radius
  double max_wheel_speed = 0.0;    ///< m/s per wheel; 0: max_speed
  double max_wheel_accel = 0.0;    ///< m/s^2 per wheel; 0: max_accel
  /// [[robots.group]]: robot k (from 0) belongs to the first group whose running count exceeds
  /// k; the counts add up to robots.count. Empty: every robot is the [robots] model. With
  /// groups, `radius` is the largest group radius (the raster is built for the largest robot).
  std::vector<RobotGroup> groups;

  /// The body and drive of robot `robot` (from 0), derived values filled in. A robot beyond the
  /// groups' total (a run with more robots than robots.count) takes the last group's model.
  RobotModel model(int robot) const;
  /// True when every robot is the holonomic disc of [robots] (no drive or group key set).
  bool uniform_holonomic() const { return drive == Drive::Holonomic && groups.empty(); }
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

/// What a robot's Q-learning state is (`learner.state`); the learner calls it StateDesign and
/// stores its value in qtable.bin's header. learner/designs.h has the key maker of each.
enum class LearnerState : std::uint8_t {
  Observation,           ///< "observation": the (2 delta + 1)^2 window (the paper)
  Location,              ///< "location": the robot's cell (the authors' location-based variant)
  ObservationDirection,  ///< "observation+direction": the window plus a coarse direction to the
                         ///< nearest uncovered cell beyond it
  ObservationClaimed,    ///< "observation+claimed": the window plus the direction to the nearest
                         ///< uncovered cell the robot claims (the tuned learner's state)
  ObservationClaimedIncremental,  ///< "observation+claimed-incremental": the same with claims
                                  ///< redone every few joint steps (large fields)
};

/// The `learner.state` names, in LearnerState order.
inline constexpr std::array<std::string_view, 5> kLearnerStateNames{
    "observation", "location", "observation+direction", "observation+claimed",
    "observation+claimed-incremental"};

/// The `learner.state` name of `state` (null-terminated).
constexpr const char* learner_state_name(LearnerState state) {
  return kLearnerStateNames[static_cast<std::size_t>(state)].data();
}

/// Q-learning hyperparameters (the paper's values by default).
struct LearnerSpec {
  double alpha = 0.01;
  double gamma = 0.6;
  double epsilon = 0.8;
  double decay = 0.99;  ///< epsilon is multiplied by this before each episode
  int episodes = 1000;
  std::int64_t max_steps = 100000;  ///< safety cap on joint steps per episode
  LearnerState state = LearnerState::Observation;
  /// Cap on the Q-table's states in training (0: none). Once the table holds this many, a state
  /// not in it is treated as unseen: read as its first row, its updates discarded.
  std::int64_t max_states = 0;
};

/// Box2D settings (physics world).
struct PhysicsSpec {
  double dt = 1.0 / 60.0;  ///< seconds per physics step
  int velocity_iterations = 8;
  int position_iterations = 3;
};

// ---- [noise] (issue 15: drive & noise)

/// `[noise.actuation]`: what the actuators do beyond what they are told.
struct ActuationNoise {
  /// Standard deviation of the velocity error relative to the commanded velocity (Gaussian, per
  /// robot and physics step): holonomic, along and across the command; differential, per wheel.
  double velocity = 0.0;
  /// Probability of slip: per robot and physics step the actuator's force is lost (the grid
  /// world does not apply [noise] yet).
  double slip = 0.0;
  bool any() const { return velocity > 0.0 || slip > 0.0; }
};

/// `[noise.sensing]`: each window cell a robot senses is misread with these probabilities (one
/// draw per robot, window cell and joint step).
struct SensingNoise {
  double missed_obstacle = 0.0;   ///< an obstacle or out-of-field cell reads as uncovered
  double phantom_obstacle = 0.0;  ///< a free cell reads as an obstacle
  double stale_coverage = 0.0;    ///< a covered cell reads as uncovered
  bool any() const {
    return missed_obstacle > 0.0 || phantom_obstacle > 0.0 || stale_coverage > 0.0;
  }
};

/// `[noise.localisation]` (physics world): the robot's estimate of its position drifts from the
/// truth as it moves and is corrected (set to the truth) at a rate. The robot acts and observes
/// from the estimate (the discretizer maps the estimate); coverage counts the truth.
struct LocalisationNoise {
  /// m per sqrt(m): after travelling L metres the error's standard deviation per axis is
  /// drift * sqrt(L) (a random walk in the distance travelled).
  double drift = 0.0;
  double correction_rate = 0.0;  ///< 1/s: corrections per simulated second (Poisson); 0: never
  bool any() const { return drift > 0.0; }
};

/// `[noise]`: one interface for actuation, sensing and localisation noise. Each kind draws from
/// its own core::Rng stream ("noise.actuation", "noise.sensing", "noise.localisation"), so
/// turning one on does not change the draws of another. All zero (the default): no draw at all.
struct NoiseSpec {
  ActuationNoise actuation;
  SensingNoise sensing;
  LocalisationNoise localisation;
  bool any() const { return actuation.any() || sensing.any() || localisation.any(); }
};

// ---- [failures], [communication], [metrics] (issue 15: failures, communication, study metrics)

/// `[failures]`: robots that stop for good and become obstacles where they stand. Given robots
/// fail after given joint steps (`robots[k]` after joint step `at[k]`), and every robot fails
/// after each joint step with probability `rate` (drawn once per robot per episode from its own
/// stream, "failures", seeded from `seed`), the last surviving robot excepted. Off by default.
struct FailureSpec {
  std::vector<int> robots;       ///< failures.robots: 1-based robot numbers
  std::vector<std::int64_t> at;  ///< failures.at: the joint step after which each fails (0: at once)
  double rate = 0.0;             ///< failures.rate: per robot per joint step, in [0, 1)
  std::uint64_t seed = 0;        ///< failures.seed: the stream's seed (default: the scenario's)
  bool enabled() const { return !robots.empty() || rate > 0.0; }
};

/// `[communication]`: each robot keeps its own coverage (and map) knowledge, merged with every
/// robot within `range` (cells in the grid world, metres in the physics world; centre to centre)
/// after each joint step, through walls unless `line_of_sight`. Infinite range (the default) is
/// the team's one shared map of today.
struct CommunicationSpec {
  double range = std::numeric_limits<double>::infinity();  ///< communication.range
  bool line_of_sight = false;                              ///< communication.line_of_sight
  bool limited() const { return range < std::numeric_limits<double>::infinity(); }
};

/// `[metrics]`: the per-step metrics of studies (coverage against time, redundant coverage, path
/// length and idle time per robot, refused or failed moves by cause, messages). Off by default:
/// the grid world's fast step keeps none of them.
struct MetricsSpec {
  bool detail = false;  ///< metrics.detail
};

/// A loaded, validated scenario.
struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1111;  ///< the scenario's seed
  /// Seed of the generated layout and of random placement: `seed` as loaded, another one after
  /// core::with_layout_seed (core/layout.h).
  std::uint64_t layout_seed = 1111;
  std::string source;  ///< path the scenario was loaded from ("" when built in code)
  FieldSpec field;
  RobotsSpec robots;
  SensingSpec sensing;
  RewardSpec reward;
  LearnerSpec learner;
  PhysicsSpec physics;
  FailureSpec failures;            ///< [failures] (off by default)
  CommunicationSpec communication;  ///< [communication] (infinite range by default)
  MetricsSpec metrics;             ///< [metrics] (off by default)
  NoiseSpec noise;                 ///< [noise] (off by default)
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

/// Loads a scenario from a TOML file, applies overrides, validates. Throws InputError. A MovingAI
/// `.map` file (by its extension, or text starting with "type") is a scenario too: the field is
/// the map, every other key has its default (name = the file's stem, robots placed at random),
/// and overrides apply as to any scenario. `field.map_file` paths are relative to the folder of
/// `path`.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

/// The same from TOML (or MovingAI) text in memory; `source_name` is used in error messages and
/// its folder is where relative `field.map_file` paths are looked up.
Scenario load_scenario_string(const std::string& toml_text, const std::string& source_name,
                              const std::vector<Override>& overrides = {});

/// Every key a scenario file may contain, dotted (for "did you mean" and documentation).
const std::vector<std::string>& known_keys();

}  // namespace fieldcov::core
