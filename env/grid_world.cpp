#include "env/grid_world.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "env/task.h"
#include "physics/world.h"

namespace fieldcov::env {

using discretizer::CellClass;
using discretizer::CellType;

GridWorld::GridWorld(const core::Scenario& scenario, GridWorldConfig config)
    : CoverageTask(discretizer::rasterize(scenario)) {
  // Localisation noise has no grid-world meaning yet: refused rather than silently ignored.
  if (scenario.noise.localisation.any()) {
    throw core::InputError(
        {scenario.source, 0, 0}, "noise.localisation.drift",
        "0 in the grid world (localisation noise applies in --world physics only)",
        std::to_string(scenario.noise.localisation.drift));
  }
  set_team(resolve_team(scenario, config.robots, config.delta));
  m_starts = discretizer::start_cells(scenario, m_robots);
  find_targets_of_starts();

  m_stride = m_map.cols + 2 * m_delta;
  const int padded_rows = m_map.rows + 2 * m_delta;
  for (int dr = -m_delta; dr <= m_delta; ++dr) {
    for (int dc = -m_delta; dc <= m_delta; ++dc) {
      if (dr != 0 || dc != 0) m_window.push_back(dr * m_stride + dc);
    }
  }
  // Word j holds cells [24 j, 24 j + 24), the first most significant (as discretizer::pack).
  const int n = static_cast<int>(m_window.size());
  m_weight.resize(m_window.size());
  for (int first = 0; first < n; first += discretizer::kCellsPerWord) {
    const int last = std::min(n, first + discretizer::kCellsPerWord);
    std::uint64_t w = 1;
    for (int i = last - 1; i >= first; --i, w *= discretizer::kCellTypes) m_weight[i] = w;
  }
  for (int a = 0; a < kMaxActions; ++a) m_move[a] = kActionDRow[a] * m_stride + kActionDCol[a];
  m_strips = m_delta <= 2;
  if (m_strips) {
    for (int c = -kMaxChange; c <= kMaxChange; ++c) {
      Lanes& lanes = m_strip_change[c + kMaxChange];
      int weight = 1;
      for (int j = 0; j <= 2 * m_delta; ++j, weight *= discretizer::kCellTypes) {
        lanes[j] = static_cast<std::uint16_t>(c * weight);
      }
    }
  }

  // The initial state, copied by every reset.
  GridState& s = m_initial;
  const std::size_t cells = static_cast<std::size_t>(m_stride) * padded_rows;
  // 8 slack bytes: a row of the observation window is read as one 8-byte load.
  s.codes.assign(cells + 8, CellType::OutOfBounds);
  s.visits.assign(cells, 0);
  s.first_robot.assign(cells, 0);
  for (int r = 0; r < m_map.rows; ++r) {
    for (int c = 0; c < m_map.cols; ++c) {
      const std::int32_t p = to_padded({c, r});
      switch (m_map.at(c, r)) {
        case CellClass::Free:
          s.codes[p] = CellType::Uncovered;
          break;
        case CellClass::Obstacle:
          s.codes[p] = CellType::Obstacle;
          break;
        case CellClass::OutOfBounds:
          s.codes[p] = CellType::OutOfBounds;
          break;
      }
    }
  }
  s.pos.resize(m_robots);
  s.uncovered = m_target_cells;
  for (int i = 0; i < m_robots; ++i) {
    const std::int32_t p = to_padded(m_starts[i]);
    s.pos[i] = p;
    s.codes[p] = CellType::Robot;
    s.visits[p] = 1;
    s.first_robot[p] = static_cast<std::uint16_t>(i + 1);
    --s.uncovered;
  }
  s.steps = 0;
  s.done = s.uncovered == 0;
  build_strips(s);

  // Issue 15: failures, limited communication, study metrics (env/realism.h).
  m_failure = FailureModel(scenario, m_robots);
  m_comm = scenario.communication.limited();
  m_range = scenario.communication.range;
  m_line_of_sight = scenario.communication.line_of_sight;
  m_full_merge = config.full_merge;
  m_detail = m_failure.enabled() || m_comm || scenario.metrics.detail;
  // Noise (noise.actuation.velocity has no grid meaning: no effect).
  m_sensing = scenario.noise.sensing;
  m_sensing_noise = m_sensing.any();
  m_slip = scenario.noise.actuation.slip;
  m_noisy = m_sensing_noise || m_slip > 0.0;
  m_seed = scenario.seed;
  m_window_detail = m_comm || m_sensing_noise;
  m_slow = m_detail || m_noisy;
}

void GridWorld::build_strips(GridState& state) const {
  if (!m_strips) return;
  const std::size_t cells = state.visits.size();
  constexpr std::size_t kSlack = GridState::kStripSlack;
  state.strips.assign(kSlack + cells + kSlack, 0);
  const int side = 2 * m_delta + 1;
  for (std::size_t p = 0; p + side <= cells; ++p) {
    // A strip is the observation's own base-6 packing of side consecutive cells.
    const std::span<const CellType> row(state.codes.data() + p, static_cast<std::size_t>(side));
    state.strips[kSlack + p] = static_cast<std::uint16_t>(discretizer::pack<1>(row).w[0]);
  }
}

void GridWorld::reset(GridState& state) const {
  if (m_slow) [[unlikely]] {
    const std::uint64_t resets = state.resets;
    state = m_initial;
    reset_detail(state, resets);
    return;
  }
  state = m_initial;
}

void GridWorld::reset_detail(GridState& s, std::uint64_t resets) const {
  s.resets = resets + 1;
  if (m_noisy) {
    // Seeded as the physics world's streams: the scenario's seed and the resets before this one.
    const std::uint64_t seed = physics::noise_seed(m_seed, resets);
    s.noise_rng = {core::Rng(seed, "noise.sensing"), core::Rng(seed, "noise.actuation")};
  }
  const auto n = static_cast<std::size_t>(m_robots);
  s.study.path.assign(n, 0.0);
  s.study.idle.assign(n, 0);
  s.study.trace.clear();
  s.failed.assign(n, 0);
  s.failures = 0;
  s.lost = 0;
  if (m_failure.enabled()) {
    // The same failure times in every episode (a replay of any episode from a fresh state, as
    // train's figures make, must give the same run); failures.seed draws others.
    m_failure.schedule(0, s.fail_at);
  } else {
    s.fail_at.assign(n, kNeverFails);
  }
  if (m_comm) {
    // Each robot knows its own start covered; the others' only once they are in range.
    s.know.assign(n * s.visits.size(), 0);
    s.know_log.reset(m_robots);
    for (int i = 0; i < m_robots; ++i) learn_own(s.know, s.visits.size(), s.know_log, i, s.pos[i]);
    communicate(s);
  }
  apply_failures(s);
  s.study.trace.push_back({s.steps, 0.0, covered(s)});
  if (m_sensing_noise) {
    s.misread.assign(n * m_window.size(), 1.0);
    sense(s);
  }
}

void GridWorld::sense(GridState& s) const {
  // One draw per robot and window cell, whatever the levels (so the stream's use is fixed).
  core::Rng& rng = s.noise_rng[GridState::kSensing];
  for (double& u : s.misread) u = rng.uniform();
}

void GridWorld::apply_failures(GridState& s) const {
  if (!m_failure.enabled()) return;
  bool any = false;
  for (int i = 0; i < m_robots; ++i) {
    if (s.failed[i] || s.fail_at[i] != s.steps) continue;
    // The robot stops for good; its cell becomes an obstacle (the strips follow the code).
    s.failed[i] = 1;
    ++s.failures;
    const std::int32_t p = s.pos[i];
    if (m_strips) {
      constexpr int kChange =
          static_cast<int>(CellType::Obstacle) - static_cast<int>(CellType::Robot);
      add_lanes(s.strips.data() + GridState::kStripSlack - 2 * m_delta + p,
                m_strip_change[kMaxChange + kChange]);
    }
    s.codes[p] = CellType::Obstacle;
    any = true;
  }
  if (!any) return;
  // The targets the survivors can still reach: over free cells, failed robots' cells blocked.
  std::vector<core::Cell> cells(static_cast<std::size_t>(m_robots));
  for (int i = 0; i < m_robots; ++i) cells[static_cast<std::size_t>(i)] = to_cell(s.pos[i]);
  const Recount left = recount_after_failure({s.visits, m_stride}, cells, s.failed);
  s.uncovered = left.uncovered;
  s.lost = left.lost;
  s.done = s.uncovered == 0;
}

void GridWorld::communicate(GridState& s) const {
  const std::size_t cells = s.visits.size();
  const int n = m_robots;
  // Each robot knows what it covered itself: its cell (its window's coverage is not sensed).
  for (int i = 0; i < n; ++i) learn_own(s.know, cells, s.know_log, i, s.pos[i]);
  // The robots' map cells, once (the pairs below would divide by the stride again and again).
  std::vector<core::Cell> at(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) at[static_cast<std::size_t>(i)] = to_cell(s.pos[i]);
  auto in_range = [&](int i, int j) {
    const core::Cell a = at[static_cast<std::size_t>(i)], b = at[static_cast<std::size_t>(j)];
    const double dc = a.col - b.col, dr = a.row - b.row;
    if (dc * dc + dr * dr > m_range * m_range) return false;
    if (!m_line_of_sight) return true;
    // A wall between them: any obstacle or outside cell on the supercover of the segment between
    // their cell centres (sampled at quarter cells).
    const int samples = 4 * static_cast<int>(std::ceil(std::max(std::abs(dc), std::abs(dr)))) + 1;
    for (int k = 1; k < samples; ++k) {
      const double t = static_cast<double>(k) / samples;
      const int c = static_cast<int>(std::lround(a.col + t * (b.col - a.col)));
      const int r = static_cast<int>(std::lround(a.row + t * (b.row - a.row)));
      if (m_map.at(c, r) != CellClass::Free) return false;
    }
    return true;
  };
  std::vector<int> group;
  link_team(s.failed, in_range, group, s.study);
  if (m_full_merge) {
    std::vector<std::uint8_t> scratch;
    merge_knowledge(n, cells, group, s.know, scratch, s.study.bytes);
    return;
  }
  std::vector<std::uint32_t> top;
  merge_knowledge_logged(n, cells, group, s.know, s.know_log, top, s.study.bytes);
}

bool GridWorld::step_detail(GridState& s, std::span<const Action> actions,
                            std::span<double> rewards) const {
  CellType* const codes = s.codes.data();
  std::uint16_t* const strips =
      m_strips ? s.strips.data() + GridState::kStripSlack - 2 * m_delta : nullptr;
  const bool failures = !s.failed.empty();
  // 1. Moves in robot order, as step(); a failed robot does not move.
  for (int i = 0; i < m_robots; ++i) {
    if (failures && s.failed[i]) continue;
    if (m_slip > 0.0 && s.noise_rng[GridState::kActuation].uniform() < m_slip) {
      ++s.study.idle[i];  // slipped: the move does not happen
      continue;
    }
    const int a = static_cast<int>(actions[i]);
    const std::int32_t from = s.pos[i];
    const std::int32_t to = from + m_move[a];
    const CellType entered = codes[to];
    bool moves = entered <= CellType::Covered;
    bool corner = false;
    if (moves && a >= 4) {
      const CellType side_col = codes[from + kActionDCol[a]];
      const CellType side_row = codes[from + kActionDRow[a] * m_stride];
      corner = side_col == CellType::Obstacle || side_col == CellType::OutOfBounds ||
               side_row == CellType::Obstacle || side_row == CellType::OutOfBounds;
      moves = !corner;
    }
    if (!moves) {
      ++s.study.idle[i];
      if (corner) {
        ++s.study.failures.corner;
      } else if (entered == CellType::Robot) {
        ++s.study.failures.robot;
      } else {
        ++s.study.failures.blocked;
      }
      continue;
    }
    if (strips != nullptr) {
      add_lanes(strips + from, m_strip_change[kLeave]);
      add_lanes(strips + to, m_strip_change[kEnter - static_cast<int>(entered)]);
    }
    codes[from] = CellType::Covered;
    codes[to] = CellType::Robot;
    s.pos[i] = to;
    s.study.path[i] += a >= 4 ? std::sqrt(2.0) : 1.0;
  }
  // 2. Rewards and coverage in robot order, as step(); a failed robot gets 0 and covers nothing.
  const std::size_t cells = s.visits.size();
  for (int i = 0; i < m_robots; ++i) {
    if (failures && s.failed[i]) {
      rewards[i] = 0.0;
      continue;
    }
    const std::int32_t p = s.pos[i];
    const std::int32_t v = s.visits[p];
    const int fresh = v == 0;
    rewards[i] = m_new_cell * fresh - m_revisit * v;
    s.first_robot[p] = static_cast<std::uint16_t>(s.first_robot[p] + (i + 1) * fresh);
    s.uncovered -= fresh;
    s.visits[p] = v + 1;
    if (m_comm) learn_own(s.know, cells, s.know_log, i, p);
  }
  ++s.steps;
  s.done = s.uncovered == 0;
  // 3. Failures due after this step, 4. communication, 5. the coverage curve.
  apply_failures(s);
  if (m_comm) communicate(s);
  s.study.trace.push_back({s.steps, 0.0, covered(s)});
  if (m_sensing_noise) sense(s);
  return s.done;
}

}  // namespace fieldcov::env
