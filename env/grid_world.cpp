#include "env/grid_world.h"

#include <algorithm>
#include <string>

#include "env/task.h"

namespace fieldcov::env {

using discretizer::CellClass;
using discretizer::CellType;

GridWorld::GridWorld(const core::Scenario& scenario, GridWorldConfig config)
    : CoverageTask(discretizer::rasterize(scenario)) {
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

void GridWorld::reset(GridState& state) const { state = m_initial; }

}  // namespace fieldcov::env
