#include "env/task.h"

#include <string>

#include "discretizer/observation.h"

namespace fieldcov::env {

Team resolve_team(const core::Scenario& scenario, int robots, int delta) {
  Team team;
  team.robots = robots > 0 ? robots : scenario.robots.count;
  team.delta = delta > 0 ? delta : scenario.sensing.radius;
  team.actions = scenario.robots.actions;
  team.new_cell = scenario.reward.new_cell;
  team.revisit = scenario.reward.revisit;
  if (team.delta < 1 || team.delta > discretizer::kMaxDelta) {
    throw core::InputError({scenario.source, 0, 0}, "sensing.radius",
                           "an integer in 1.." + std::to_string(discretizer::kMaxDelta),
                           std::to_string(team.delta));
  }
  if (team.robots < 1 || team.robots > core::limits::kMaxRobots) {
    throw core::InputError({scenario.source, 0, 0}, "robots.count",
                           "an integer in 1.." + std::to_string(core::limits::kMaxRobots),
                           std::to_string(team.robots));
  }
  return team;
}

Targets find_targets(const discretizer::GridMap& map, const std::vector<core::Cell>& starts,
                     int actions) {
  Targets t;
  t.mask = discretizer::reachable_mask(map, starts);
  for (std::uint8_t m : t.mask) t.cells += m;
  t.bounds = discretizer::lower_bounds(map, t.mask, starts, actions);
  return t;
}

Recount CoverageTask::recount_after_failure(VisitView view, std::span<const core::Cell> cells,
                                            std::span<const std::uint8_t> failed,
                                            std::vector<std::uint8_t>* reach) const {
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(m_map.cols) * m_map.rows, 0);
  std::vector<core::Cell> from;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (failed[i] != 0) {
      blocked[static_cast<std::size_t>(m_map.index(cells[i]))] = 1;
    } else {
      from.push_back(cells[i]);
    }
  }
  const std::vector<std::uint8_t> reachable =
      reachable_targets(m_map, m_target, blocked, from, m_actions);
  if (reach != nullptr) reach->assign(view.visits.size(), 0);
  Recount out;
  for (int r = 0; r < m_map.rows; ++r) {
    for (int c = 0; c < m_map.cols; ++c) {
      const std::size_t k = static_cast<std::size_t>(m_map.index({c, r}));
      const std::size_t p = static_cast<std::size_t>(r + m_delta) * view.stride + (c + m_delta);
      if (reach != nullptr) (*reach)[p] = reachable[k];
      if (!m_target[k] || view.visits[p] > 0) continue;
      if (reachable[k]) {
        ++out.uncovered;
      } else {
        ++out.lost;
      }
    }
  }
  return out;
}

void CoverageTask::set_team(const Team& team) {
  m_robots = team.robots;
  m_delta = team.delta;
  m_actions = team.actions;
  m_new_cell = team.new_cell;
  m_revisit = team.revisit;
}

void CoverageTask::find_targets_of_starts() {
  Targets targets = find_targets(m_map, m_starts, m_actions);
  m_target = std::move(targets.mask);
  m_target_cells = targets.cells;
  m_bounds = targets.bounds;
}

}  // namespace fieldcov::env
