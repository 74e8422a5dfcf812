#include "baselines/planner.h"

#include <algorithm>

namespace fieldcov::baselines {

void PlannerPolicy::begin(const Field& field, const View& view) {
  if (!m_planned || !(field == m_field)) {
    m_field = field;
    m_plan = make_plan(m_field, m_options);
    m_planned = true;
    const int n = m_field.robots;
    m_region.assign(static_cast<std::size_t>(n), {});
    m_position.assign(static_cast<std::size_t>(n), {});
    m_prefix.assign(static_cast<std::size_t>(n), {});
    for (int r = 0; r < n; ++r) {
      m_region[r].assign(m_field.free.size(), 0);
      m_position[r].assign(m_field.free.size(), -1);
      const std::vector<int>& route = m_plan.route[r];
      m_prefix[r].assign(route.size(), 0);
      for (std::size_t k = 0; k < route.size(); ++k) {
        m_region[r][route[k]] = 1;
        m_position[r][route[k]] = static_cast<int>(k);
        m_prefix[r][k] = (k == 0 ? 0 : m_prefix[r][k - 1]) + m_plan.leg[r][k];
      }
    }
  }
  m_view = view;
  m_next.assign(static_cast<std::size_t>(m_field.robots), 0);
  m_intents.assign(static_cast<std::size_t>(m_field.robots), Intent{});
  m_mover.reset(m_field);
}

void PlannerPolicy::choose(const View& view, std::span<env::Action> out) {
  const Field& f = m_field;
  const int n = f.robots;
  for (int i = 0; i < n; ++i) {
    const std::vector<int>& route = m_plan.route[i];
    while (m_next[i] < route.size() && view.covered[route[m_next[i]]]) ++m_next[i];
  }
  m_claimed.assign(f.free.size(), 0);
  for (int i = 0; i < n; ++i) {
    const int cur = view.robots[i];
    const int source[1] = {cur};
    Intent& intent = m_intents[i];
    // Target cells with the other robots' cells blocked.
    m_targets = f.target;
    m_targets[cur] = 1;
    for (int k = 0; k < n; ++k) {
      if (k != i) m_targets[view.robots[k]] = 0;
    }
    int goal = -1;
    if (m_next[i] < m_plan.route[i].size()) {
      goal = m_plan.route[i][m_next[i]];
    } else if (m_options.help) {
      // Help: the nearest uncovered cell this robot reaches clearly sooner than its owner.
      bfs(f, m_targets, source, m_dist, &m_order);
      for (int c : m_order) {
        if (view.covered[c] || m_claimed[c]) continue;
        const int o = m_plan.owner[c];
        if (o < 0 || o == i) continue;
        const std::int64_t owner_steps = m_prefix[o][m_position[o][c]] - m_prefix[o][m_next[o]] + 1;
        if (m_dist[c] + kHelpMargin < owner_steps) {
          goal = c;
          break;
        }
      }
    }
    intent.idle = goal < 0;
    if (goal < 0) continue;
    m_claimed[goal] = 1;
    const int target[1] = {goal};
    // Inside the own region when the robot is in it, else over all target cells; other robots
    // block the way unless there is no way around them.
    bool found = false;
    if (m_region[i][cur] && m_region[i][goal]) {
      m_mask = m_region[i];
      for (int k = 0; k < n; ++k) {
        if (k != i) m_mask[view.robots[k]] = 0;
      }
      bfs(f, m_mask, target, intent.dist);
      found = intent.dist[cur] != kUnreached;
    }
    if (!found) {
      bfs(f, m_targets, target, intent.dist);
      found = intent.dist[cur] != kUnreached;
    }
    if (!found) bfs(f, f.target, target, intent.dist);
  }
  m_mover.resolve(f, view, m_intents, out);
}

}  // namespace fieldcov::baselines
