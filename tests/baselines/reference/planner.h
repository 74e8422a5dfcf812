#pragma once
// Reference copy of baselines/planner.{h,cpp} (the execution; the plan is baselines::make_plan's)
// as it was before the cost-proportional rewrite (issue 13), header-only, in namespace
// fieldcov::baselines::reference. Only the exact-match tests (tests/baselines/execution_*_test.cpp)
// and the benchmark's "before" rows use it; do not change its behaviour.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "baselines/plan.h"
#include "baselines/reference/field.h"
#include "baselines/reference/mover.h"
#include "env/actions.h"

namespace fieldcov::baselines::reference {

using baselines::kHelpMargin;
using baselines::make_plan;
using baselines::Plan;
using baselines::PlannerOptions;

/// The planner policy. Call reset() after the world's reset, then act() before every step.
class PlannerPolicy {
 public:
  explicit PlannerPolicy(PlannerOptions options = {}) : m_options(options) {}

  /// Starts an episode of `world` from `state` (just reset); plans unless the field is the one
  /// planned last.
  template <class World>
  void reset(const World& world, const typename World::State& state) {
    Field field = make_field(world);
    View view;
    reference::read_view(world, state, field, view);
    begin(field, view);
  }
  /// One action per robot for the state's joint step.
  template <class World>
  void act(const World& world, const typename World::State& state, std::span<env::Action> out) {
    FIELDCOV_ASSERT(m_field.robots == world.robots());
    reference::read_view(world, state, m_field, m_view);
    choose(m_view, out);
  }

  /// The world-free core of reset().
  void begin(const Field& field, const View& view);
  /// begin() with `plan` (made for `field`) instead of its own (the exact-match tests feed both
  /// executions one plan).
  void begin(const Field& field, const View& view, const Plan& plan) {
    m_field = field;
    m_plan = plan;
    m_planned = true;
    index_plan();
    begin(field, view);
  }
  /// The world-free core of act().
  void choose(const View& view, std::span<env::Action> out);

  /// The plan of the current field.
  const Plan& plan() const { return m_plan; }

 private:
  void index_plan();

  PlannerOptions m_options;
  Field m_field;
  bool m_planned = false;
  Plan m_plan;
  std::vector<std::vector<std::uint8_t>> m_region;  // per robot: mask of its region
  std::vector<std::vector<int>> m_position;         // per robot, per map cell: index in route
  std::vector<std::vector<std::int64_t>> m_prefix;  // per robot: route length up to each index
  std::vector<std::uint8_t> m_targets;              // the target mask, minus other robots
  View m_view;
  Mover m_mover;
  std::vector<std::size_t> m_next;  // per robot: first route index not known to be covered
  std::vector<Intent> m_intents;
  std::vector<std::uint8_t> m_mask;
  std::vector<std::uint8_t> m_claimed;
  std::vector<int> m_dist;
  std::vector<int> m_order;
};

inline void PlannerPolicy::begin(const Field& field, const View& view) {
  if (!m_planned || !(field == m_field)) {
    m_field = field;
    m_plan = make_plan(m_field, m_options);
    m_planned = true;
    index_plan();
  }
  m_view = view;
  m_next.assign(static_cast<std::size_t>(m_field.robots), 0);
  m_intents.assign(static_cast<std::size_t>(m_field.robots), Intent{});
  m_mover.reset(m_field);
}

inline void PlannerPolicy::index_plan() {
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

inline void PlannerPolicy::choose(const View& view, std::span<env::Action> out) {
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
      reference::bfs(f, m_targets, source, m_dist, &m_order);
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
      reference::bfs(f, m_mask, target, intent.dist);
      found = intent.dist[cur] != kUnreached;
    }
    if (!found) {
      reference::bfs(f, m_targets, target, intent.dist);
      found = intent.dist[cur] != kUnreached;
    }
    if (!found) reference::bfs(f, f.target, target, intent.dist);
  }
  m_mover.resolve(f, view, m_intents, out);
}

}  // namespace fieldcov::baselines::reference
