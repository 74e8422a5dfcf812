#pragma once
// The physics world: a Box2D world built from a scenario, with disc robots driven by velocity
// actuation and cardinal moves run as motion primitives. Box2D stays behind this header.
//
// Fixed spec: the scenario, the WorldConfig, the raster, the grid frame and the static geometry
// never change after construction. Mutable state: Box2D keeps bodies and contacts inside its
// world object, so PhysicsWorld owns them; state() copies out what results depend on (poses,
// velocities, step count, totals) as a plain, copyable PhysicsState.
//
// One joint step: begin_step() gives every robot a primitive (drive from its cell's centre to the
// neighbouring cell's centre), advance() runs one fixed physics step for all robots at once,
// end_step() reports. joint_step() does all three. A primitive arrives when the robot's centre is
// within arrive_tolerance of the target centre and slow; one that stalls (no progress within
// stall_window) or times out drives back to the centre of the cell it set out from, like a
// refused move in the grid world. The joint step ends when every robot has arrived or finished
// driving back (or that too stalled or timed out), so it always ends. Robots that are done hold
// their place while the others still move; contacts stay physical throughout.
//
// Drive models (core::RobotsSpec::model, per robot). A holonomic robot is a disc pushed towards
// its goal by the approach law (physics/controller.h). A differential robot has a heading
// (starting at 0: facing +x) and two wheels wheel_base apart with speed and acceleration limits;
// each phase first turns in place until its nearer end (front, or back: a goal behind the robot
// is reached driving backwards, so no turn exceeds a quarter turn) points at the goal (within
// kTurnDone), then drives with the unicycle law v = s cos(a), w = k a' (a the bearing error, a'
// the error of the nearer end, s the approach law's speed), turning in place again when pushed
// more than kTurnAgain off course far from the goal. Wheel commands are clamped to
// max_wheel_speed and changed by at most max_wheel_accel dt per step; Box2D gets the force that
// brings the body to the wheels' velocity along the heading (no sideways slip). Arrival, stall
// (a turn progresses when the bearing error shrinks), time-out (with the turn's time added) and
// return are the holonomic rules. Turning time (steps spent turning in place, times dt) and
// turning energy (the disc's rotational work, I |dw| |w|, I = m r^2 / 2) are counted.
//
// Noise (core::NoiseSpec), each kind from its own stream seeded from WorldConfig::noise_seed:
// actuation ("noise.actuation": velocity error and slip per robot and physics step) and
// localisation ("noise.localisation": the estimate's drift and its corrections). With
// localisation noise a robot's estimate is its true position plus an offset; the controller,
// arrival, stall and the cells of a primitive (start, target, `believed`) use the estimate, the
// swept cells and `end` the truth. An estimate whose cell is not a free raster cell is corrected
// at once (a robot knows it is not inside a wall). No noise: no draw, and every result is that
// of the noise-free world bit for bit.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "discretizer/cspace.h"
#include "discretizer/grid_map.h"
#include "physics/static_geometry.h"

namespace fieldcov::physics {

/// Options of a physics world beyond the scenario (defaults suit any cell size and speed).
struct WorldConfig {
  double density = 1.0;            ///< kg/m^2 of the robot discs
  double friction = 0.1;           ///< Coulomb friction of robots against robots and walls
  double restitution = 0.0;        ///< no bounce
  double approach_gain = 4.0;      ///< 1/s, see ApproachLaw::gain
  double brake_fraction = 0.5;     ///< see ApproachLaw::brake_fraction
  double arrive_tolerance = 0.02;  ///< cells: arrived when this close to the target ...
  double arrive_speed = 0.05;      ///< ... and slower than this fraction of max_speed
  /// A primitive phase (drive, or return) times out after
  /// timeout_factor * max(distance, cell_size) / max_speed + timeout_margin seconds.
  double timeout_factor = 3.0;
  double timeout_margin = 1.0;   ///< s
  double stall_window = 0.5;     ///< s: stalled when the distance to the target shrank less ...
  double stall_progress = 0.01;  ///< cells: ... than this within stall_window
  GeometryOptions geometry;      ///< test-only wrong geometry; leave default
  /// Seed of the noise streams (noise_seed(scenario seed, episode)); unused without noise.
  std::uint64_t noise_seed = 0;
};

/// Differential drive: a turn in place ends when the bearing error is below this (radians) ...
inline constexpr double kTurnDone = 0.05;
/// ... and starts again while driving when the error exceeds this, farther than kTurnNear cells
/// from the goal.
inline constexpr double kTurnAgain = 0.6;
inline constexpr double kTurnNear = 0.25;
/// A turn makes progress when the bearing error shrinks by this much (radians; the stall rule).
inline constexpr double kTurnProgress = 0.02;

/// The seed of episode `episode`'s noise streams in a run of seed `seed` (each kind then takes
/// core::Rng(noise_seed(...), "noise.<kind>")).
std::uint64_t noise_seed(std::uint64_t seed, std::uint64_t episode);

/// A standard normal draw from `rng` (Box-Muller on two uniforms; the standard's distributions
/// are not specified bit for bit).
class Gaussian {
 public:
  double operator()(core::Rng& rng);

 private:
  double m_spare = 0.0;
  bool m_has_spare = false;
};

/// A move of one robot in cells (column right, row down), as in env's action tables.
struct Move {
  int dcol = 0;
  int drow = 0;
};

/// One robot's pose.
struct RobotPose {
  core::Point position{0.0, 0.0};  ///< metres
  core::Point velocity{0.0, 0.0};  ///< m/s
  double heading = 0.0;            ///< radians from +x (differential drive; 0 for holonomic)
  core::Point estimate{0.0, 0.0};  ///< the robot's estimate of `position` (localisation noise)
  bool operator==(const RobotPose&) const = default;
};

/// What results depend on, copied out of the world.
struct PhysicsState {
  std::vector<RobotPose> robots;           ///< one per robot, in robot order
  std::int64_t steps = 0;                  ///< physics steps since construction
  double energy_j = 0.0;                   ///< actuator energy sum |F.v| dt, joules
  std::int64_t robot_robot_contacts = 0;   ///< contact begins between two robots
  std::int64_t robot_static_contacts = 0;  ///< contact begins between a robot and the field
  double turn_time_s = 0.0;    ///< robot-seconds spent turning in place (differential drive)
  double turn_energy_j = 0.0;  ///< rotational work of turning, joules (part of energy_j)
  bool operator==(const PhysicsState&) const = default;
};

/// How one robot's primitive ended.
struct PrimitiveOutcome {
  core::Cell start;          ///< cell the primitive started from
  core::Cell target;         ///< cell it drove towards
  core::Cell end;            ///< cell of the robot's centre at the end of the joint step
  core::Cell origin;         ///< true cell of the centre at the start (= start without noise)
  core::Cell believed;       ///< cell of the robot's estimate at the end (= end without noise)
  bool arrived = false;      ///< reached the target cell's centre
  bool stalled = false;      ///< stopped making progress (then drove back)
  bool timed_out = false;    ///< a phase ran out of time
  double end_error_m = 0.0;  ///< metres from the final target (target, or the cell returned to)
  std::vector<core::Cell> swept;  ///< distinct cells the centre was in, in order of entry
};

/// What one joint step did.
struct StepReport {
  std::vector<PrimitiveOutcome> robots;  ///< one per robot, in robot order
  int robot_robot_contacts = 0;          ///< contact begins during the step
  int robot_static_contacts = 0;         ///< contact begins during the step
  double energy_j = 0.0;                 ///< actuator energy during the step, joules
  double turn_time_s = 0.0;              ///< robot-seconds spent turning in place
  double turn_energy_j = 0.0;            ///< turning's share of energy_j, joules
  std::int64_t physics_steps = 0;        ///< fixed steps the joint step took
  double sim_time_s = 0.0;               ///< seconds: physics_steps * dt
};

/// Wall-clock seconds this thread has spent inside b2World::Step, over every PhysicsWorld (timed
/// around each call with a steady clock; for benchmarks: what share of a run is the physics
/// engine's). Box2D's own b2Profile reads zero: physics/world.cpp replaces its timer.
double step_seconds_this_thread();

/// A Box2D world of one scenario and its robots.
class PhysicsWorld {
 public:
  /// Builds the field and one robot at rest at the centre of each start cell.
  PhysicsWorld(const core::Scenario& scenario, const std::vector<core::Cell>& starts,
               WorldConfig config = {});
  ~PhysicsWorld();
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Number of robots.
  int robots() const;
  /// The options the world was built with.
  const WorldConfig& config() const;
  /// Where the grid lies in the plane (metres per cell, origin).
  const discretizer::GridFrame& frame() const;
  /// The field's raster (map cells, or the C-space raster of a metric field).
  const discretizer::GridMap& raster() const;
  /// The static geometry given to Box2D.
  const StaticGeometry& geometry() const;
  double radius() const;                           ///< metres: the largest robot's radius
  double dt() const;                               ///< seconds per physics step
  double radius(int robot) const;                  ///< metres
  const core::RobotModel& model(int robot) const;  ///< the robot's body and drive
  double heading(int robot) const;                 ///< radians from +x (0 for holonomic)
  /// The robot's estimate of its position (metres; position() without localisation noise).
  core::Point estimate(int robot) const;
  /// Cell of the robot's estimate (cell_of() without localisation noise).
  core::Cell believed_cell(int robot) const;

  core::Point position(int robot) const;  ///< metres
  core::Point velocity(int robot) const;  ///< m/s
  /// Cell of the robot's centre.
  core::Cell cell_of(int robot) const;
  std::int64_t steps() const;  ///< physics steps since construction
  double time() const;         ///< seconds: steps() * dt()
  /// A copy of everything results depend on.
  PhysicsState state() const;

  /// Puts a robot at rest at p (metres), its estimate exact and its wheels still: for resets
  /// only, never inside a joint step.
  void place(int robot, const core::Point& p);
  /// Sets a differential robot's heading (radians from +x), at rest: for resets and tests only.
  void set_heading(int robot, double heading);

  /// Starts one primitive per robot (moves.size() == robots()).
  void begin_step(std::span<const Move> moves);
  /// One physics step for all robots; true while some primitive still runs.
  bool advance();
  /// Ends the joint step begun last and reports it.
  StepReport end_step();
  /// begin_step, advance until every primitive has ended, end_step.
  StepReport joint_step(std::span<const Move> moves);

  /// Whether the segment ab (metres) touches static geometry (robots ignored).
  bool segment_blocked(const core::Point& a, const core::Point& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace fieldcov::physics
