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
