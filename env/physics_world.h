#pragma once
// The coverage task on the physics world: the same reset / joint step / observe interface as
// GridWorld, with each action run as a motion primitive of a Box2D disc robot
// (physics/world.h) and the outcome mapped back onto the grid.
//
// One joint step, written once in PhysicsCoverageWorld::step():
//   1. act:      actions -> physics::Move per robot, one PhysicsWorld::joint_step (all at once);
//   2. cover:    in robot order, score the cell the robot ends in, then count the swept cells;
//   3. sense:    every robot's window is sensed (shape, occlusion) and, with shared memory, what
//                it sees of the static field is remembered for all;
//   4. metrics:  simulated time, contact begins, actuator energy, failed primitives.
//
// Coverage and visit counts (the swept rule). For robot i, in robot order:
//   - reward: +new_cell when the cell its centre ends in has visit count 0 (uncovered before this
//     step, also by robots earlier in order), else -revisit * that visit count;
//   - then every cell its centre entered during the primitive other than the start cell gets
//     visit count + 1 (it becomes covered), and so does the end cell when it is the start cell
//     (a failed primitive: the robot is scored on, and stays in, its own cell, as in the grid
//     world). A successful move thus adds 1 to the new cell exactly as in the grid world; a
//     primitive that entered the neighbour and came back also covers the neighbour.
// Start cells begin covered with visit count 1. The episode ends when no reachable free cell
// (GridWorld's target cells) is uncovered.
//
// Sensing. The window is the (2 delta + 1)^2 cells around the cell of the robot's centre, in key
// order (discretizer::pack: row-major from the top-left, centre skipped), so a Q-table trained
// in one world runs in the other. A window cell is seen when
//   - shape "square": always; "disc": its centre lies within delta * cell_size of the centre of
//     the robot's cell (col^2 + row^2 <= delta^2 in cell offsets);
//   - and, with occlusion, the segment from the robot's centre to the cell touches no static
//     geometry: to the cell's centre for a free cell, to the point where the segment enters the
//     cell's square for any other cell (so the face of a wall is seen, not what lies behind it).
// A seen cell reads its true type: Robot when another robot's centre is in it, else Obstacle,
// OutOfBounds (beyond the raster or an outside cell), Covered or Uncovered from the shared
// coverage. An unseen cell reads Unknown, unless memory = "shared" and some robot has seen it
// before (or in this step): then it reads its static type, with Covered / Uncovered for free
// cells (coverage is always shared); robots are not remembered. With shape "square" and no
// occlusion every cell is seen and the observation equals GridWorld's for the same cells.
//
// Drive models, mixed fleets and noise (issue 15; physics/world.h has the drive and the actuation
// and localisation noise). With localisation noise the robot's cell (cell_of, the window's centre,
// where its next move starts) is the cell of its estimate, while coverage, rewards and the Robot
// reading of other robots count true cells (PrimitiveOutcome::origin / end / swept). Sensing
// noise ([noise.sensing], stream "noise.sensing"): at every sensing, one uniform u per robot and
// window cell (key order, robot order); a cell that reads Obstacle or OutOfBounds reads Uncovered
// when u < missed_obstacle; one that reads Uncovered or Covered reads Obstacle when
// u < phantom_obstacle, else a Covered one reads Uncovered when u < phantom_obstacle +
// stale_coverage. Unknown and Robot cells are never misread. The noise streams are seeded at each
// reset from the scenario's seed and the number of resets of the state so far
// (physics::noise_seed), so every episode of a run has its own noise and the same run the same.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/scenario.h"
#include "discretizer/cspace.h"
#include "discretizer/grid_map.h"
#include "discretizer/observation.h"
#include "env/actions.h"
#include "env/realism.h"
#include "env/task.h"
#include "env/world.h"
#include "physics/world.h"

namespace fieldcov::env {

/// Physics metrics of an episode so far.
struct PhysicsMetrics {
  double sim_time_s = 0.0;             ///< simulated seconds since reset
  std::int64_t collisions = 0;         ///< robot-robot and robot-field contact begins
  double energy_j = 0.0;               ///< actuator work sum |F.v| dt, joules
  std::int64_t failed_primitives = 0;  ///< primitives that did not arrive (stalled, timed out)
  double turn_time_s = 0.0;    ///< robot-seconds spent turning in place (differential drive)
  double turn_energy_j = 0.0;  ///< turning's share of energy_j, joules (differential drive)
  bool operator==(const PhysicsMetrics&) const = default;
};

/// Everything that changes during a physics-world episode. Move-only: the Box2D world it owns
/// cannot be copied (physics::PhysicsWorld::state() copies out poses and totals for snapshots).
/// Cell arrays are padded by delta cells on every side, indexed as PhysicsCoverageWorld::to_padded.
struct PhysicsCoverageState {
  std::unique_ptr<physics::PhysicsWorld> physics;  ///< built by reset()
  std::vector<std::int32_t> visits;                ///< per padded cell; covered <=> visits > 0
  std::vector<std::uint16_t> first_robot;  ///< per padded cell: 1 + robot that covered it, or 0
  std::vector<std::uint8_t> occupants;     ///< per padded cell: robot centres in it
  std::vector<std::uint8_t> known;         ///< per padded cell: static type seen (shared memory)
  std::vector<std::uint8_t> seen;          ///< per robot, per window cell (key order): seen now
  std::vector<core::Cell> cells;           ///< per robot: cell of its centre
  std::int64_t steps = 0;                  ///< joint steps taken
  std::int32_t uncovered = 0;              ///< reachable free cells not yet covered
  bool done = false;                       ///< every target cell covered
  PhysicsMetrics metrics;                  ///< since reset
  physics::StepReport last;                ///< what the last joint step did
  // Drive & noise (issue 15).
  std::vector<core::Cell> true_cells;  ///< per robot: true cell of its centre (= cells without
                                       ///< localisation noise)
  std::uint64_t resets = 0;            ///< reset() calls on this state (the noise streams' episode)
  core::Rng sensing_rng{0, "noise.sensing"};  ///< [noise.sensing]'s stream
  std::vector<double> misread;  ///< per robot, per window cell: this sensing's draw (sensing noise)
  // Failures, communication, study metrics (issue 15, env/realism.h): empty or zero unless
  // [failures], [communication] with a finite range or [metrics] detail is on.
  std::vector<std::int64_t> fail_at;  ///< per robot: joint step after which it fails
  std::vector<std::uint8_t> failed;   ///< per robot: 1 once failed (empty: failures off)
  std::int32_t failures = 0;          ///< robots failed
  std::int32_t lost = 0;              ///< uncovered target cells the survivors cannot reach
  std::vector<std::uint8_t> wreck;    ///< per padded cell: a failed robot stands there
  std::vector<std::uint8_t> reach;    ///< per padded cell: reachable by survivors (after a failure)
  std::vector<std::uint8_t> know;     ///< per robot, per padded cell: known covered (finite range)
  std::vector<core::Point> study_pos;  ///< per robot: position after the last joint step
  StudyMetrics study;                  ///< study metrics
};

/// Options of a physics coverage world beyond the scenario.
struct PhysicsCoverageConfig {
  int robots = 0;  ///< 0: take robots.count from the scenario
  int delta = 0;   ///< 0: take sensing.radius from the scenario
  /// Start cells (at least `robots`); empty: the map's start digits (discretizer::start_cells).
  /// Needed for metric fields, which have no start digits.
  std::vector<core::Cell> starts;
  physics::WorldConfig physics;  ///< controller and primitive settings
};

/// The fixed part of a physics coverage world.
class PhysicsCoverageWorld : public CoverageTask {
 public:
  using State = PhysicsCoverageState;

  /// Builds the world; throws core::InputError when the scenario cannot be run here.
  explicit PhysicsCoverageWorld(const core::Scenario& scenario, PhysicsCoverageConfig config = {});

  /// The scenario the world was built from.
  const core::Scenario& scenario() const { return m_scenario; }
  /// Where the grid lies in the plane (metres per cell, origin).
  const discretizer::GridFrame& frame() const { return m_frame; }
  /// Puts `state` at the start of an episode: a fresh Box2D world with every robot at rest on
  /// its start cell's centre, start cells covered with visit count 1, nothing else covered or
  /// remembered, metrics zero, and the first sensing done.
  void reset(PhysicsCoverageState& state) const;

  /// One joint step with one action per robot; writes one reward per robot. Returns done.
  bool step(PhysicsCoverageState& state, std::span<const Action> actions,
            std::span<double> rewards) const;

  /// Called after every fixed physics step inside a joint step (videos draw from it). The
  /// state's cells, coverage and metrics are those of the joint step's start; the robots'
  /// poses are current (state.physics).
  using PhysicsStepObserver = std::function<void(const PhysicsCoverageState&)>;
  /// The same joint step, calling `on_physics_step` after each physics step. Same outcome as
  /// step(): observing changes nothing.
  bool step(PhysicsCoverageState& state, std::span<const Action> actions, std::span<double> rewards,
            const PhysicsStepObserver& on_physics_step) const;

  /// True when every target cell is covered.
  bool is_done(const PhysicsCoverageState& state) const { return state.done; }
  /// Target cells covered so far.
  int covered(const PhysicsCoverageState& state) const {
    return m_target_cells - state.uncovered - state.lost;
  }
  /// Whether failures, limited communication or detailed metrics are on (env/realism.h).
  bool detailed() const { return m_detail; }
  /// Physics metrics of the episode so far (the learner's optional stats hook).
  const PhysicsMetrics& metrics(const PhysicsCoverageState& state) const { return state.metrics; }

  /// The window of robot `robot` (key cells, key order) as cell types.
  void window(const PhysicsCoverageState& state, int robot,
              std::span<discretizer::CellType> out) const;

  /// The packed observation of robot `robot`, same packing as GridWorld::observe. `Cells` is
  /// accepted for the learner's interface; the window size comes from delta().
  template <int W, int Cells = 0>
  discretizer::ObsKey<W> observe(const PhysicsCoverageState& state, int robot) const {
    std::array<discretizer::CellType, discretizer::key_cells(discretizer::kMaxDelta)> cells;
    const std::span<discretizer::CellType> used(cells.data(), m_offsets.size());
    window(state, robot, used);
    return discretizer::pack<W>(std::span<const discretizer::CellType>(used));
  }

  /// The cell of the robot's centre.
  core::Cell cell_of(const PhysicsCoverageState& state, int robot) const {
    return state.cells[robot];
  }
  /// Map cell -> padded index.
  std::int32_t to_padded(core::Cell c) const {
    return (c.row + m_delta) * m_stride + (c.col + m_delta);
  }
  /// Width of the padded arrays.
  int stride() const { return m_stride; }

 private:
  bool step_impl(PhysicsCoverageState& state, std::span<const Action> actions,
                 std::span<double> rewards, const PhysicsStepObserver* on_physics_step) const;
  /// Senses every robot's window and updates the shared memory.
  void sense(PhysicsCoverageState& state) const;
  /// window() without sensing noise.
  void window_exact(const PhysicsCoverageState& state, int robot,
                    std::span<discretizer::CellType> out) const;
  /// The true type of a padded cell now.
  discretizer::CellType true_type(const PhysicsCoverageState& state, std::int32_t p) const;

  core::Scenario m_scenario;
  PhysicsCoverageConfig m_config;
  discretizer::GridFrame m_frame;
  int m_stride = 0;
  int m_padded_rows = 0;
  bool m_all_seen = true;  ///< square without occlusion: every window cell is seen
  bool m_occlusion = false;
  bool m_shared = true;
  bool m_sensing_noise = false;  ///< [noise.sensing] on
  // Failures, communication, study metrics (issue 15, env/realism.h).
  bool m_detail = false;   ///< any of them on
  bool m_comm = false;     ///< finite communication range
  FailureModel m_failure;  ///< the failure schedule
  /// reset()'s part for them.
  void reset_detail(PhysicsCoverageState& state) const;
  /// After a joint step: metrics, failures due, communication, the coverage curve.
  void step_detail(PhysicsCoverageState& state) const;
  /// Fails the robots due after the state's joint step; recomputes the reachable targets.
  void apply_failures(PhysicsCoverageState& state) const;
  /// Merges the knowledge of robots within range (metres); counts messages and bytes.
  void communicate(PhysicsCoverageState& state) const;
  /// Covered / Uncovered window cells from the robot's own knowledge (finite range).
  void apply_knowledge(const PhysicsCoverageState& state, int robot,
                       std::span<discretizer::CellType> out) const;
  /// Misreads a cell type with draw u (sensing noise, see the header).
  discretizer::CellType misread(discretizer::CellType t, double u) const;
  std::vector<core::Cell> m_offsets;     ///< (dcol, drow) of each key cell, key order
  std::vector<std::int32_t> m_window;    ///< padded offset of each key cell
  std::vector<std::uint8_t> m_in_shape;  ///< per key cell: inside the sensing shape
  std::vector<discretizer::CellType>
      m_static;                           ///< per padded cell: Uncovered (free), Obstacle, OOB
  std::vector<std::uint8_t> m_is_target;  ///< per padded cell: a target cell
};

}  // namespace fieldcov::env

namespace fieldcov::env {
// The world the learner and baselines are written against (env/world.h).
static_assert(CoverageWorld<PhysicsCoverageWorld>);
static_assert(MetricWorld<PhysicsCoverageWorld>);
}  // namespace fieldcov::env
