#include "env/physics_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "env/sensing_noise.h"
#include "env/task.h"

namespace fieldcov::env {

using discretizer::CellClass;
using discretizer::CellType;

namespace {

// Parameter in [0, 1] at which the segment a + t (b - a) enters the axis-aligned square
// [lo, hi]; 0 when a is inside it. The segment is known to end inside the square (b is its
// centre), so it does enter.
double entry_parameter(const core::Point& a, const core::Point& b, const core::Point& lo,
                       const core::Point& hi) {
  double t_enter = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double d = b[axis] - a[axis];
    if (d == 0.0) continue;  // parallel to this slab; a lies within it since b does
    const double t0 = (lo[axis] - a[axis]) / d;
    const double t1 = (hi[axis] - a[axis]) / d;
    t_enter = std::max(t_enter, std::min(t0, t1));
  }
  return std::clamp(t_enter, 0.0, 1.0);
}

}  // namespace

PhysicsCoverageWorld::PhysicsCoverageWorld(const core::Scenario& scenario,
                                           PhysicsCoverageConfig config)
    : m_scenario(scenario), m_config(std::move(config)) {
  set_team(resolve_team(scenario, m_config.robots, m_config.delta));
  m_occlusion = scenario.sensing.occlusion;
  m_shared = scenario.sensing.memory == core::SensingMemory::Shared;
  m_all_seen = scenario.sensing.shape == core::SensingShape::Square && !m_occlusion;
  m_sensing_noise = scenario.noise.sensing.any();
  m_comm = scenario.communication.limited();
  m_detail = scenario.failures.enabled() || m_comm || scenario.metrics.detail;
  m_failure = FailureModel(scenario, m_robots);
  if (m_config.starts.empty()) {
    m_starts = discretizer::start_cells(scenario, m_robots);
  } else {
    if (static_cast<int>(m_config.starts.size()) < m_robots) {
      throw core::InputError(
          {scenario.source, 0, 0}, "robots.count",
          "at most " + std::to_string(m_config.starts.size()) + " (given start cells)",
          std::to_string(m_robots));
    }
    m_starts.assign(m_config.starts.begin(), m_config.starts.begin() + m_robots);
  }

  // The frame and raster the physics world makes of the scenario (physics::PhysicsWorld builds
  // them with the same two calls), so cells mean the same to both; no Box2D world is built for
  // them (on a 256^2 map that was a third of the construction).
  m_frame = discretizer::grid_frame(scenario.field);
  m_map = discretizer::rasterize(scenario);
  for (std::size_t i = 0; i < m_starts.size(); ++i) {
    const core::Cell s = m_starts[i];
    const bool clash = std::find(m_starts.begin(), m_starts.begin() + static_cast<long>(i), s) !=
                       m_starts.begin() + static_cast<long>(i);
    if (m_map.at(s.col, s.row) != CellClass::Free || clash) {
      throw core::InputError({scenario.source, 0, 0}, "robots.start",
                             "distinct free cells for the start of every robot",
                             "cell [" + std::to_string(s.col) + ", " + std::to_string(s.row) +
                                 "] for robot " + std::to_string(i + 1));
    }
  }
  find_targets_of_starts();

  m_stride = m_map.cols + 2 * m_delta;
  m_padded_rows = m_map.rows + 2 * m_delta;
  for (int dr = -m_delta; dr <= m_delta; ++dr) {
    for (int dc = -m_delta; dc <= m_delta; ++dc) {
      if (dr == 0 && dc == 0) continue;
      m_offsets.push_back({dc, dr});
      m_window.push_back(dr * m_stride + dc);
      const bool inside = scenario.sensing.shape == core::SensingShape::Square ||
                          dc * dc + dr * dr <= m_delta * m_delta;
      m_in_shape.push_back(inside ? 1 : 0);
    }
  }

  const std::size_t padded = static_cast<std::size_t>(m_stride) * m_padded_rows;
  m_static.assign(padded, CellType::OutOfBounds);
  m_is_target.assign(padded, 0);
  for (int r = 0; r < m_map.rows; ++r) {
    for (int c = 0; c < m_map.cols; ++c) {
      const std::int32_t p = to_padded({c, r});
      switch (m_map.at(c, r)) {
        case CellClass::Free:
          m_static[p] = CellType::Uncovered;
          break;
        case CellClass::Obstacle:
          m_static[p] = CellType::Obstacle;
          break;
        case CellClass::OutOfBounds:
          m_static[p] = CellType::OutOfBounds;
          break;
      }
      m_is_target[p] = m_target[m_map.index({c, r})];
    }
  }
}

void PhysicsCoverageWorld::reset(PhysicsCoverageState& s) const {
  // A fresh Box2D world: no contact, warm-start or broad-phase history carries over, so every
  // episode starts from the same physical state.
  physics::WorldConfig physics_config = m_config.physics;
  physics_config.noise_seed = physics::noise_seed(m_scenario.seed, s.resets);
  s.sensing_rng = core::Rng(physics_config.noise_seed, "noise.sensing");
  ++s.resets;
  s.physics = std::make_unique<physics::PhysicsWorld>(m_scenario, m_starts, physics_config);
  const std::size_t padded = m_static.size();
  s.visits.assign(padded, 0);
  s.first_robot.assign(padded, 0);
  s.occupants.assign(padded, 0);
  s.known.assign(padded, 0);
  s.seen.assign(static_cast<std::size_t>(m_robots) * m_window.size(), m_all_seen ? 1 : 0);
  s.cells = m_starts;
  s.true_cells = m_starts;
  s.misread.assign(m_sensing_noise ? static_cast<std::size_t>(m_robots) * m_window.size() : 0, 1.0);
  s.uncovered = m_target_cells;
  for (int i = 0; i < m_robots; ++i) {
    const std::int32_t p = to_padded(m_starts[i]);
    s.visits[p] = 1;
    s.first_robot[p] = static_cast<std::uint16_t>(i + 1);
    s.occupants[p] += 1;
    s.uncovered -= m_is_target[p];
  }
  s.steps = 0;
  s.done = s.uncovered == 0;
  s.metrics = {};
  s.last = {};
  if (m_detail) reset_detail(s);
  sense(s);
}

bool PhysicsCoverageWorld::step(PhysicsCoverageState& s, std::span<const Action> actions,
                                std::span<double> rewards) const {
  return step_impl(s, actions, rewards, nullptr);
}

bool PhysicsCoverageWorld::step(PhysicsCoverageState& s, std::span<const Action> actions,
                                std::span<double> rewards,
                                const PhysicsStepObserver& on_physics_step) const {
  return step_impl(s, actions, rewards, on_physics_step ? &on_physics_step : nullptr);
}

bool PhysicsCoverageWorld::step_impl(PhysicsCoverageState& s, std::span<const Action> actions,
                                     std::span<double> rewards,
                                     const PhysicsStepObserver* on_physics_step) const {
  FIELDCOV_ASSERT(s.physics != nullptr);
  FIELDCOV_ASSERT(static_cast<int>(actions.size()) == m_robots);
  FIELDCOV_ASSERT(static_cast<int>(rewards.size()) == m_robots);
  // 1. Act: every robot's primitive at once.
  std::array<physics::Move, core::limits::kMaxRobots> move_buf;
  for (int i = 0; i < m_robots; ++i) {
    const int a = static_cast<int>(actions[i]);
    move_buf[i] = {kActionDCol[a], kActionDRow[a]};
    if (m_detail && !s.failed.empty() && s.failed[i]) move_buf[i] = {0, 0};  // failed: holds
  }
  const std::span<const physics::Move> moves(move_buf.data(), m_robots);
  if (on_physics_step) {
    s.physics->begin_step(moves);
    while (s.physics->advance()) (*on_physics_step)(s);
    s.last = s.physics->end_step();
  } else {
    s.last = s.physics->joint_step(moves);
  }

  // 2. Cover and score, in robot order (see the header for the rule).
  for (int i = 0; i < m_robots; ++i) {
    const physics::PrimitiveOutcome& out = s.last.robots[i];
    if (m_detail && !s.failed.empty() && s.failed[i]) {
      rewards[i] = 0.0;  // failed: no reward, covers nothing, stays an obstacle on its cell
      continue;
    }
    const std::uint16_t tag = static_cast<std::uint16_t>(i + 1);
    auto bump = [&](core::Cell c) {
      FIELDCOV_ASSERT(m_frame.contains(c));
      const std::int32_t p = to_padded(c);
      if (s.visits[p] == 0) {
        s.first_robot[p] = tag;
        if (s.reach.empty() || s.reach[p]) {
          s.uncovered -= m_is_target[p];
        } else {
          s.lost -= m_is_target[p];  // cut off by failures, yet swept
        }
      }
      ++s.visits[p];
    };
    const std::int32_t end = to_padded(out.end);
    const std::int32_t v = s.visits[end];
    rewards[i] = v == 0 ? m_new_cell : -m_revisit * v;
    for (const core::Cell& c : out.swept) {
      if (!(c == out.origin) && !(c == out.end)) bump(c);
    }
    bump(out.end);
    s.occupants[to_padded(s.true_cells[i])] -= 1;
    s.occupants[end] += 1;
    s.true_cells[i] = out.end;
    s.cells[i] = out.believed;  // the robot's own idea of its cell (= end without noise)
    if (!out.arrived) ++s.metrics.failed_primitives;
  }

  // 3. Metrics.
  s.metrics.sim_time_s += s.last.sim_time_s;
  s.metrics.collisions += s.last.robot_robot_contacts + s.last.robot_static_contacts;
  s.metrics.energy_j += s.last.energy_j;
  s.metrics.turn_time_s += s.last.turn_time_s;
  s.metrics.turn_energy_j += s.last.turn_energy_j;
  ++s.steps;
  s.done = s.uncovered == 0;
  if (m_detail) step_detail(s);

  // 4. Sense, for the observations the learner takes next.
  sense(s);
  return s.done;
}

void PhysicsCoverageWorld::sense(PhysicsCoverageState& s) const {
  const std::size_t k_cells = m_window.size();
  if (m_sensing_noise) {
    // One draw per robot and window cell, whatever the levels (so the stream's use is fixed).
    for (double& u : s.misread) u = s.sensing_rng.uniform();
  }
  if (m_all_seen) {
    // Every window cell is seen, so the memory is never read: nothing to do.
    return;
  }
  const double cs = m_frame.cell_size;
  const double pull_back = 1e-3 * cs;  // metres: stop just short of a wall's face
  // On a map field the static geometry is exactly the blocked cells' squares (merged boxes, and
  // the frame around the array), so a segment whose bounding box, widened by a margin far above
  // float rounding, overlaps only free cells cannot touch it: the ray cast would report no hit,
  // and is skipped. Any other segment (near a blocked cell or the padding) is cast as before.
  const bool map_field = m_scenario.field.has_map();
  const double margin = 1e-2 * cs;
  auto segment_clear_of_blocked_cells = [&](const core::Point& a, const core::Point& b) {
    if (!map_field) return false;
    const core::Point lo(std::min(a.x(), b.x()) - margin, std::min(a.y(), b.y()) - margin);
    const core::Point hi(std::max(a.x(), b.x()) + margin, std::max(a.y(), b.y()) + margin);
    const core::Cell top_left = m_frame.cell_at({lo.x(), hi.y()});
    const core::Cell bottom_right = m_frame.cell_at({hi.x(), lo.y()});
    if (top_left.col < 0 || top_left.row < 0 || bottom_right.col >= m_map.cols ||
        bottom_right.row >= m_map.rows) {
      return false;
    }
    for (int r = top_left.row; r <= bottom_right.row; ++r) {
      for (int c = top_left.col; c <= bottom_right.col; ++c) {
        if (m_static[to_padded({c, r})] != CellType::Uncovered) return false;
      }
    }
    return true;
  };
  for (int i = 0; i < m_robots; ++i) {
    const core::Cell base = s.cells[i];
    const std::int32_t centre = to_padded(base);
    const core::Point at = s.physics->position(i);
    std::uint8_t* seen = s.seen.data() + static_cast<std::size_t>(i) * k_cells;
    for (std::size_t k = 0; k < k_cells; ++k) {
      bool visible = m_in_shape[k] != 0;
      if (visible && m_occlusion) {
        const core::Cell c{base.col + m_offsets[k].col, base.row + m_offsets[k].row};
        const core::Point target = m_frame.centre(c);
        core::Point end = target;
        if (m_static[centre + m_window[k]] != CellType::Uncovered) {
          // Not a free cell: seen when the ray reaches the cell's square.
          const core::Point half(0.5 * cs, 0.5 * cs);
          const double t = entry_parameter(at, target, target - half, target + half);
          const double length = (target - at).norm();
          const double back = length > 0.0 ? pull_back / length : 0.0;
          end = at + std::max(0.0, t - back) * (target - at);
        }
        visible = segment_clear_of_blocked_cells(at, end) || !s.physics->segment_blocked(at, end);
      }
      seen[k] = visible ? 1 : 0;
      if (visible && m_shared) s.known[centre + m_window[k]] = 1;
    }
  }
}

CellType PhysicsCoverageWorld::true_type(const PhysicsCoverageState& s, std::int32_t p) const {
  if (!s.wreck.empty() && s.wreck[p]) return CellType::Obstacle;  // a failed robot
  if (s.occupants[p] != 0) return CellType::Robot;
  const CellType st = m_static[p];
  if (st != CellType::Uncovered) return st;
  return s.visits[p] > 0 ? CellType::Covered : CellType::Uncovered;
}

CellType PhysicsCoverageWorld::misread(CellType t, double u) const {
  return misread_cell(m_scenario.noise.sensing, t, u);
}

void PhysicsCoverageWorld::window(const PhysicsCoverageState& s, int robot,
                                  std::span<CellType> out) const {
  const std::size_t k_cells = m_window.size();
  FIELDCOV_ASSERT(out.size() == k_cells);
  if (m_sensing_noise) {
    window_exact(s, robot, out);
    if (m_comm) apply_knowledge(s, robot, out);
    const double* u = s.misread.data() + static_cast<std::size_t>(robot) * k_cells;
    for (std::size_t k = 0; k < k_cells; ++k) out[k] = misread(out[k], u[k]);
    return;
  }
  window_exact(s, robot, out);
  if (m_comm) apply_knowledge(s, robot, out);
}

void PhysicsCoverageWorld::window_exact(const PhysicsCoverageState& s, int robot,
                                        std::span<CellType> out) const {
  const std::size_t k_cells = m_window.size();
  const std::int32_t centre = to_padded(s.cells[robot]);
  if (m_all_seen) {
    for (std::size_t k = 0; k < k_cells; ++k) out[k] = true_type(s, centre + m_window[k]);
    return;
  }
  const std::uint8_t* seen = s.seen.data() + static_cast<std::size_t>(robot) * k_cells;
  for (std::size_t k = 0; k < k_cells; ++k) {
    const std::int32_t p = centre + m_window[k];
    if (seen[k]) {
      out[k] = true_type(s, p);
    } else if (m_shared && s.known[p]) {
      const CellType st = m_static[p];
      out[k] = st != CellType::Uncovered ? st
               : s.visits[p] > 0         ? CellType::Covered
                                         : CellType::Uncovered;
    } else {
      out[k] = CellType::Unknown;
    }
  }
}

}  // namespace fieldcov::env
