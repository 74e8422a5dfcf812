#include "baselines/planner.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace fieldcov::baselines {

void PlannerPolicy::begin(const Field& field, const View& view) {
  if (!m_planned || !(field == m_field)) {
    m_field = field;
    m_plan = make_plan(m_field, m_options);
    m_planned = true;
    index_plan();
  }
  const auto n = static_cast<std::size_t>(m_field.robots);
  const std::size_t cells = m_field.free.size();
  m_view = view;
  m_next.assign(n, 0);
  m_last.resize(n);
  for (std::size_t r = 0; r < n; ++r) m_last[r] = m_plan.route[r].size();
  m_intents.assign(n, Intent{});
  m_goals.assign(n, -1);
  m_way.assign(n, Way::All);
  m_claimed.assign(cells, 0);
  m_claims.clear();
  m_occupied.assign(cells, 0);
  m_mover.reset(m_field);
  m_failed_seen = 0;
  m_replans = 0;
  m_survivors.clear();
  m_replan.reset();
}

void PlannerPolicy::replan(const View& view) {
  Field f = m_field;
  m_survivors.clear();
  std::vector<int> sources;
  for (int i = 0; i < m_field.robots; ++i) {
    const int cell = view.robots[i];
    if (has_failed(view, i)) {
      f.free[cell] = 0;
      f.target[cell] = 0;
    } else {
      m_survivors.push_back(i);
      sources.push_back(cell);
    }
  }
  // The target cells the survivors can still reach, split among them from where they stand.
  std::vector<int> dist;
  bfs(f, f.target, sources, dist);
  for (std::size_t c = 0; c < f.target.size(); ++c) f.target[c] = f.target[c] && dist[c] >= 0;
  for (const int cell : sources) f.target[cell] = 1;
  f.starts = sources;
  f.robots = static_cast<int>(m_survivors.size());
  m_sub_view.robots = sources;
  m_sub_view.covered = view.covered;
  m_sub_view.step = view.step;
  m_sub_view.failed.clear();
  m_replan.reset(std::make_unique<PlannerPolicy>(m_options));
  m_replan->begin(f, m_sub_view);
  ++m_replans;
}

void PlannerPolicy::begin(const Field& field, const View& view, Plan plan) {
  m_field = field;
  m_plan = std::move(plan);
  m_planned = true;
  index_plan();
  begin(m_field, view);
}

void PlannerPolicy::index_plan() {
  const int n = m_field.robots;
  FIELDCOV_ASSERT(static_cast<int>(m_plan.route.size()) == n);
  m_route_of.assign(m_field.free.size(), -1);
  m_position.assign(m_field.free.size(), -1);
  m_prefix.assign(static_cast<std::size_t>(n), {});
  m_prefix_max.assign(static_cast<std::size_t>(n), {});
  for (int r = 0; r < n; ++r) {
    const std::vector<int>& route = m_plan.route[r];
    m_prefix[r].assign(route.size(), 0);
    m_prefix_max[r].assign(route.size(), 0);
    for (std::size_t k = 0; k < route.size(); ++k) {
      // One array for all robots: the routes are disjoint (they partition the target cells).
      FIELDCOV_ASSERT(m_route_of[route[k]] < 0);
      m_route_of[route[k]] = r;
      m_position[route[k]] = static_cast<int>(k);
      m_prefix[r][k] = (k == 0 ? 0 : m_prefix[r][k - 1]) + m_plan.leg[r][k];
      m_prefix_max[r][k] =
          k == 0 ? m_prefix[r][k] : std::max(m_prefix_max[r][k - 1], m_prefix[r][k]);
    }
  }
}

int PlannerPolicy::far_distance(const View& view, int robot, int cell) {
  const Field& f = m_field;
  const int goal = m_goals[robot];
  const int cur = view.robots[robot];
  auto alone = [&](int x) { return m_occupied[x] == (x == cur ? 1 : 0); };
  auto pass = [&](int x) {
    switch (m_way[robot]) {
      case Way::Region:
        return m_route_of[x] == robot && alone(x);
      case Way::Targets:
        return (x == cur || f.target[x]) && alone(x);
      case Way::All:
        break;
    }
    return f.target[x] != 0;
  };
  if (cell == goal) return 0;
  if (!pass(cell)) return kUnreached;
  if (m_far_robot != robot) {
    m_far.start(f, goal);
    m_far_robot = robot;
  }
  return m_far.settle(pass, cell);
}

void PlannerPolicy::choose(const View& view, std::span<env::Action> out) {
  if (!view.failed.empty()) {
    int failed = 0;
    for (int i = 0; i < m_field.robots; ++i) failed += has_failed(view, i) ? 1 : 0;
    if (failed > 0) {
      // The world ignores failed robots' actions; the survivors follow their own plan, made
      // again whenever more robots have failed.
      std::fill(out.begin(), out.end(), env::Action::Left);
      if (failed == m_field.robots) return;
      if (failed != m_failed_seen) {
        replan(view);
        m_failed_seen = failed;
      }
      for (std::size_t k = 0; k < m_survivors.size(); ++k) {
        m_sub_view.robots[k] = view.robots[static_cast<std::size_t>(m_survivors[k])];
      }
      m_sub_view.covered = view.covered;
      m_sub_view.step = view.step;
      m_sub_out.resize(m_survivors.size());
      m_replan->choose(m_sub_view, m_sub_out);
      for (std::size_t k = 0; k < m_survivors.size(); ++k) {
        out[static_cast<std::size_t>(m_survivors[k])] = m_sub_out[k];
      }
      return;
    }
  }
  const Field& f = m_field;
  const int n = f.robots;
  for (int i = 0; i < n; ++i) {
    const std::vector<int>& route = m_plan.route[i];
    while (m_next[i] < route.size() && view.covered[route[m_next[i]]]) ++m_next[i];
    while (m_last[i] > m_next[i] && view.covered[route[m_last[i] - 1]]) --m_last[i];
  }
  // The most steps an owner still needs to any of its uncovered cells (its remaining route up to
  // the last uncovered cell), the largest two over the robots: no helper beats an owner to a
  // cell at or beyond that many steps (minus the margin).
  constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::min();
  std::int64_t top[2] = {kNone, kNone};
  int top_robot = -1;
  for (int o = 0; o < n; ++o) {
    if (m_next[o] >= m_plan.route[o].size()) continue;
    const std::int64_t most = m_prefix_max[o][m_last[o] - 1] - m_prefix[o][m_next[o]] + 1;
    if (most > top[0]) {
      top[1] = top[0];
      top[0] = most;
      top_robot = o;
    } else if (most > top[1]) {
      top[1] = most;
    }
  }
  for (int k = 0; k < n; ++k) ++m_occupied[view.robots[k]];
  m_far_robot = -1;
  for (int i = 0; i < n; ++i) {
    const int cur = view.robots[i];
    auto alone = [&](int x) { return m_occupied[x] == (x == cur ? 1 : 0); };
    auto region = [&](int x) { return m_route_of[x] == i && alone(x); };
    // Target cells with the other robots' cells blocked (its own cell open).
    auto targets = [&](int x) { return (x == cur || f.target[x]) && alone(x); };
    auto all = [&](int x) { return f.target[x] != 0; };
    Intent& intent = m_intents[i];
    int goal = -1;
    if (m_next[i] < m_plan.route[i].size()) {
      goal = m_plan.route[i][m_next[i]];
    } else if (m_options.help) {
      // Help: the first uncovered cell in BFS order this robot reaches clearly sooner than its
      // owner; none at a distance d where d + kHelpMargin >= the owners' most steps.
      const std::int64_t most = i == top_robot ? top[1] : top[0];
      m_search.start(f, cur);
      while (goal < 0 && m_search.level() + kHelpMargin < most) {
        for (int c : m_search.current()) {
          if (view.covered[c] || m_claimed[c]) continue;
          const int o = m_plan.owner[c];
          if (o < 0 || o == i) continue;
          FIELDCOV_ASSERT(m_route_of[c] == o);
          const std::int64_t owner_steps = m_prefix[o][m_position[c]] - m_prefix[o][m_next[o]] + 1;
          if (m_search.level() + kHelpMargin < owner_steps) {
            goal = c;
            break;
          }
        }
        if (goal >= 0 || !m_search.expand(targets)) break;
      }
    }
    m_goals[i] = goal;
    intent.idle = goal < 0;
    if (goal < 0) continue;
    if (!m_claimed[goal]) {
      m_claimed[goal] = 1;
      m_claims.push_back(goal);
    }
    // Inside the own region when the robot is in it, else over all target cells; other robots
    // block the way unless there is no way around them. A search from the goal aimed at the
    // robot, stopped once the robot's cell and neighbours are settled (or the search is
    // exhausted: no way).
    int cells[9] = {};
    int count = 0;
    for (int a = -1; a < f.actions; ++a) {
      const int x = a < 0 ? cur : move_target(f, f.free, cur, a);
      if (x != kUnreached) cells[count++] = x;
    }
    int dist[9] = {};
    const std::span<const int> near_cells(cells, count);
    const std::span<int> near_dist(dist, count);
    const int dc = std::abs(goal % f.cols - cur % f.cols);
    const int dr = std::abs(goal / f.cols - cur / f.cols);
    const int bound = (f.actions == 4 ? dc + dr : std::max(dc, dr)) + 2;
    Way way = Way::All;
    if (m_route_of[cur] == i && m_route_of[goal] == i) {
      near_distances(m_back, f, goal, cur, region, bound, near_cells, near_dist);
      if (dist[0] != kUnreached) way = Way::Region;
    }
    if (way == Way::All) {
      near_distances(m_back, f, goal, cur, targets, bound, near_cells, near_dist);
      if (dist[0] != kUnreached) way = Way::Targets;
    }
    if (way == Way::All) near_distances(m_back, f, goal, cur, all, bound, near_cells, near_dist);
    m_way[i] = way;
    intent.center = cur;
    intent.near.fill(kNotSettled);
    for (int k = 0; k < count; ++k) intent.near[intent.box_index(f, cells[k])] = dist[k];
  }
  m_mover.resolve(
      f, view, m_intents, [&](int robot, int cell) { return far_distance(view, robot, cell); },
      out);
  for (int k = 0; k < n; ++k) m_occupied[view.robots[k]] = 0;
  for (int c : m_claims) m_claimed[c] = 0;
  m_claims.clear();
}

}  // namespace fieldcov::baselines
