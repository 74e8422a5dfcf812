#include "env/grid_world.h"

#include <algorithm>
#include <string>

#include "env/task.h"

namespace fieldcov::env {

using discretizer::CellClass;
using discretizer::CellType;

GridWorld::GridWorld(const core::Scenario& scenario, GridWorldConfig config)
    : m_map(discretizer::rasterize(scenario)) {
  const Team team = resolve_team(scenario, config.robots, config.delta);
  m_robots = team.robots;
  m_delta = team.delta;
  m_actions = team.actions;
  m_new_cell = team.new_cell;
  m_revisit = team.revisit;
  m_starts = discretizer::start_cells(scenario, m_robots);
  Targets targets = find_targets(m_map, m_starts, m_actions);
  m_target = std::move(targets.mask);
  m_target_cells = targets.cells;
  m_bounds = targets.bounds;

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
    s.first_robot[p] = static_cast<std::uint8_t>(i + 1);
    --s.uncovered;
  }
  s.steps = 0;
  s.done = s.uncovered == 0;
}

void GridWorld::reset(GridState& state) const { state = m_initial; }

bool GridWorld::step(GridState& state, std::span<const Action> actions,
                     std::span<double> rewards) const {
  FIELDCOV_ASSERT(static_cast<int>(actions.size()) == m_robots);
  FIELDCOV_ASSERT(static_cast<int>(rewards.size()) == m_robots);
  CellType* codes = state.codes.data();
  // 1. Moves in robot order: robots that moved already are at their new cell.
  for (int i = 0; i < m_robots; ++i) {
    const int a = static_cast<int>(actions[i]);
    const std::int32_t from = state.pos[i];
    const std::int32_t to = from + m_move[a];
    // Free cells are Uncovered or Covered; Obstacle, Robot and OutOfBounds refuse the move.
    if (codes[to] > CellType::Covered) continue;
    if (a >= 4) {
      // A diagonal may not cut an obstacle's (or the field edge's) corner.
      const CellType side_col = codes[from + kActionDCol[a]];
      const CellType side_row = codes[from + kActionDRow[a] * m_stride];
      if (side_col == CellType::Obstacle || side_col == CellType::OutOfBounds ||
          side_row == CellType::Obstacle || side_row == CellType::OutOfBounds) {
        continue;
      }
    }
    codes[from] = CellType::Covered;  // the cell a robot stood on is always covered
    codes[to] = CellType::Robot;
    state.pos[i] = to;
  }
  // 2. Rewards in robot order, each at the robot's cell after the moves; 3. coverage.
  for (int i = 0; i < m_robots; ++i) {
    const std::int32_t p = state.pos[i];
    const std::int32_t v = state.visits[p];
    if (v == 0) {
      rewards[i] = m_new_cell;
      state.first_robot[p] = static_cast<std::uint8_t>(i + 1);
      --state.uncovered;
    } else {
      rewards[i] = -m_revisit * v;
    }
    state.visits[p] = v + 1;
  }
  ++state.steps;
  state.done = state.uncovered == 0;
  return state.done;
}

}  // namespace fieldcov::env
