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
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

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
  bool operator==(const RobotPose&) const = default;
};

/// What results depend on, copied out of the world.
struct PhysicsState {
  std::vector<RobotPose> robots;           ///< one per robot, in robot order
  std::int64_t steps = 0;                  ///< physics steps since construction
  double energy_j = 0.0;                   ///< actuator energy sum |F.v| dt, joules
  std::int64_t robot_robot_contacts = 0;   ///< contact begins between two robots
  std::int64_t robot_static_contacts = 0;  ///< contact begins between a robot and the field
  bool operator==(const PhysicsState&) const = default;
};

/// How one robot's primitive ended.
struct PrimitiveOutcome {
  core::Cell start;          ///< cell the primitive started from
  core::Cell target;         ///< cell it drove towards
  core::Cell end;            ///< cell of the robot's centre at the end of the joint step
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
  double radius() const;  ///< metres
  double dt() const;      ///< seconds per physics step

  core::Point position(int robot) const;  ///< metres
  core::Point velocity(int robot) const;  ///< m/s
  /// Cell of the robot's centre.
  core::Cell cell_of(int robot) const;
  std::int64_t steps() const;  ///< physics steps since construction
  double time() const;         ///< seconds: steps() * dt()
  /// A copy of everything results depend on.
  PhysicsState state() const;

  /// Puts a robot at rest at p (metres): for resets only, never inside a joint step.
  void place(int robot, const core::Point& p);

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
