#include "baselines/frontier.h"

#include <algorithm>
#include <cstring>

namespace fieldcov::baselines {

void FrontierPolicy::begin(const Field& field, const View& view) {
  if (&field != &m_field) m_field = field;
  const std::size_t cells = m_field.free.size();
  const auto n = static_cast<std::size_t>(m_field.robots);
  m_known.assign(cells, 0);
  m_covered.assign(cells, 0);
  m_open.assign(cells, 1);
  m_loose.assign(cells, 0);
  m_clear.assign(cells, 1);
  m_uncovered = 0;
  m_unknown = static_cast<std::int64_t>(cells);
  m_claimed.assign(cells, 0);
  m_claims.clear();
  m_claimed_uncovered = m_claimed_unknown = 0;
  m_occupied.assign(cells, 0);
  m_goals.assign(n, -1);
  m_intents.assign(n, Intent{});
  m_through.assign(n, 0);
  m_failed.assign(n, 0);
  m_own.clear();
  m_mover.reset(m_field);
  observe(view);
  note_failures(view);
}

void FrontierPolicy::note_failures(const View& view) {
  if (view.failed.empty()) return;
  for (int i = 0; i < m_field.robots; ++i) {
    if (!view.failed[i] || m_failed[i]) continue;
    m_failed[i] = 1;
    // A failed robot's cell is an obstacle from now on: no search enters it, no goal is there.
    const int cell = view.robots[i];
    set_cell(cell, true, m_covered[cell] != 0);
    m_field.free[cell] = 0;
    m_field.target[cell] = 0;
    set_cell(cell, true, m_covered[cell] != 0);
  }
}

void FrontierPolicy::set_cell(int cell, bool known, bool covered) {
  const bool free = m_field.free[cell] != 0;
  const bool was_uncovered = m_known[cell] && free && !m_covered[cell];
  const bool was_unknown = !m_known[cell];
  m_known[cell] = known ? 1 : 0;
  m_covered[cell] = covered ? 1 : 0;
  m_open[cell] = known ? (free ? 1 : 0) : 1;
  m_clear[cell] = m_open[cell] && !m_occupied[cell];
  m_loose[cell] = known && free && !covered;
  m_uncovered += static_cast<int>(known && free && !covered) - static_cast<int>(was_uncovered);
  m_unknown += static_cast<int>(!known) - static_cast<int>(was_unknown);
}

void FrontierPolicy::observe(const View& view) {
  const Field& f = m_field;
  FIELDCOV_ASSERT(view.covered.size() == m_covered.size());
  // Coverage: only the cells whose flag changed since the last view (blocks compared at once).
  constexpr std::size_t kBlock = 64;
  const std::size_t cells = m_covered.size();
  for (std::size_t b = 0; b < cells; b += kBlock) {
    const std::size_t len = std::min(kBlock, cells - b);
    if (std::memcmp(&m_covered[b], &view.covered[b], len) == 0) continue;
    for (std::size_t k = b; k < b + len; ++k) {
      const bool covered = view.covered[k] != 0;
      if (covered == (m_covered[k] != 0)) continue;
      const int c = static_cast<int>(k);
      set_cell(c, m_known[c] || covered, covered);
    }
  }
  // The robots' windows.
  for (int i = 0; i < f.robots; ++i) {
    const core::Cell c = f.cell(view.robots[i]);
    const int r0 = std::max(0, c.row - f.delta), r1 = std::min(f.rows - 1, c.row + f.delta);
    const int c0 = std::max(0, c.col - f.delta), c1 = std::min(f.cols - 1, c.col + f.delta);
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) {
        const int k = r * f.cols + col;
        if (!m_known[k]) set_cell(k, true, m_covered[k] != 0);
      }
    }
  }
}

void FrontierPolicy::claim(int cell) {
  if (m_claimed[cell]) return;
  m_claimed[cell] = 1;
  m_claims.push_back(cell);
  if (m_known[cell] && m_field.free[cell] && !m_covered[cell]) ++m_claimed_uncovered;
  if (!m_known[cell]) ++m_claimed_unknown;
}

int FrontierPolicy::far_distance(const View& view, int robot, int cell) {
  const Field& f = m_field;
  const int goal = m_goals[robot];
  const int cur = view.robots[robot];
  const bool through = m_through[robot] != 0;
  auto pass = [&](int x) { return m_open[x] && (through || m_occupied[x] == (x == cur ? 1 : 0)); };
  if (cell == goal) return 0;
  if (!pass(cell)) return kUnreached;
  if (m_far_robot != robot) {
    m_far.start(f, goal);
    m_far_robot = robot;
  }
  return m_far.settle(pass, cell);
}

void FrontierPolicy::choose(const View& view, std::span<env::Action> out) {
  if (!view.know.empty()) {
    // Limited communication: each robot's own policy on its own knowledge (see the header).
    const std::size_t cells = m_field.free.size();
    const bool start = m_own.empty();
    if (start) m_own.resize(static_cast<std::size_t>(m_field.robots));
    m_own_view.robots = view.robots;
    m_own_view.step = view.step;
    m_own_view.failed = view.failed;
    m_own_view.know.clear();
    m_own_out.resize(out.size());
    for (int i = 0; i < m_field.robots; ++i) {
      const auto first = view.know.begin() + static_cast<std::ptrdiff_t>(i * cells);
      m_own_view.covered.assign(first, first + static_cast<std::ptrdiff_t>(cells));
      FrontierPolicy& own = m_own[static_cast<std::size_t>(i)];
      if (start) own.begin(m_field, m_own_view);
      own.choose(m_own_view, m_own_out);
      out[static_cast<std::size_t>(i)] = m_own_out[static_cast<std::size_t>(i)];
      m_goals[static_cast<std::size_t>(i)] = own.goals()[static_cast<std::size_t>(i)];
    }
    return;
  }
  const Field& f = m_field;
  observe(view);
  note_failures(view);
  for (int k = 0; k < f.robots; ++k) {
    ++m_occupied[view.robots[k]];
    m_clear[view.robots[k]] = 0;
  }
  m_far_robot = -1;

  auto uncovered = [&](int c) { return m_loose[c] != 0; };
  // Open neighbours that are not covered yet (uncovered or unknown): fewer means more urgent.
  auto loose_ends = [&](int c) {
    int count = 0;
    for (int a = 0; a < 4; ++a) {
      const int to = move_target(f, m_open, c, a);
      if (to != kUnreached && !m_covered[to]) ++count;
    }
    return count;
  };
  auto fresh_left = [&] { return m_uncovered - m_claimed_uncovered; };
  auto unknown_left = [&] { return m_unknown - m_claimed_unknown; };

  for (int i = 0; i < f.robots; ++i) {
    const int cur = view.robots[i];
    if (!m_failed.empty() && m_failed[i]) {
      // Failed: no goal, no claim; the others take its share as they take any unclaimed cell.
      m_goals[i] = -1;
      m_through[i] = 0;
      m_intents[i].idle = true;
      m_clear[cur] = 0;
      continue;
    }
    // Known free or unknown, other robots' cells blocked (1-2), or not (3).
    m_clear[cur] = m_open[cur] && m_occupied[cur] == 1;
    auto blocked = [&](int x) { return m_clear[x] != 0; };
    auto open = [&](int x) { return m_open[x] != 0; };
    int goal = -1;
    bool through = false;
    if (fresh_left() > 0 || unknown_left() > 0) {
      // 1-2: the nearest unclaimed uncovered cell (its whole level ranked by loose ends), else
      // the first unclaimed unknown cell in BFS order.
      int unknown = -1;
      m_search.start(f, cur);
      while (true) {
        int best = -1, best_rank = 0;
        for (int c : m_search.current()) {
          if (uncovered(c)) {
            if (m_claimed[c]) continue;
            const int r = loose_ends(c);
            if (best < 0 || r < best_rank) {
              best = c;
              best_rank = r;
            }
          } else if (unknown < 0 && !m_known[c] && !m_claimed[c]) {
            unknown = c;
          }
        }
        if (best >= 0) {
          goal = best;
          break;
        }
        if (unknown >= 0 && fresh_left() == 0) {
          goal = unknown;
          break;
        }
        if (!m_search.expand(blocked)) {
          goal = unknown;
          break;
        }
      }
    }
    if (goal < 0 && (fresh_left() > 0 || m_uncovered > 0 || m_unknown > 0)) {
      // 3: through other robots: an unclaimed uncovered cell, else any uncovered cell (each the
      // nearest, ranked by loose ends), else the first unknown cell.
      through = true;
      int any = -1, any_rank = 0;
      bool any_settled = false;  // `any` is the nearest level's best
      int unknown = -1;
      m_search.start(f, cur);
      while (true) {
        int best = -1, best_rank = 0;
        for (int c : m_search.current()) {
          if (uncovered(c)) {
            const int r = loose_ends(c);
            if (!m_claimed[c] && (best < 0 || r < best_rank)) {
              best = c;
              best_rank = r;
            }
            if (!any_settled && (any < 0 || r < any_rank)) {
              any = c;
              any_rank = r;
            }
          } else if (unknown < 0 && !m_known[c]) {
            unknown = c;
          }
        }
        if (best >= 0) {
          goal = best;
          break;
        }
        if (any >= 0) any_settled = true;
        if (fresh_left() == 0) {
          if (any >= 0) {
            goal = any;
            break;
          }
          if (unknown >= 0 && m_uncovered == 0) {
            goal = unknown;
            break;
          }
        }
        if (!m_search.expand(open)) {
          goal = any >= 0 ? any : unknown;
          break;
        }
      }
    }
    m_goals[i] = goal;
    m_through[i] = through ? 1 : 0;
    Intent& intent = m_intents[i];
    intent.idle = goal < 0;
    if (goal >= 0) {
      claim(goal);
      // The goal's distances at the robot's cell and its neighbours, by a search from the goal
      // over the same cells, aimed at the robot and stopped once they are settled.
      intent.center = cur;
      int cells[9] = {};
      int count = 0;
      for (int a = -1; a < f.actions; ++a) {
        const int x = a < 0 ? cur : move_target(f, f.free, cur, a);
        if (x != kUnreached) cells[count++] = x;
      }
      int dist[9] = {};
      const int bound = m_search.dist(goal) + 1;
      if (through) {
        near_distances(m_back, f, goal, cur, open, bound, std::span<const int>(cells, count),
                       std::span<int>(dist, count));
      } else {
        near_distances(m_back, f, goal, cur, blocked, bound, std::span<const int>(cells, count),
                       std::span<int>(dist, count));
      }
      intent.near.fill(kNotSettled);
      for (int k = 0; k < count; ++k) intent.near[intent.box_index(f, cells[k])] = dist[k];
    }
    m_clear[cur] = 0;
  }
  m_mover.resolve(
      f, view, m_intents, [&](int robot, int cell) { return far_distance(view, robot, cell); },
      out);
  for (int k = 0; k < f.robots; ++k) m_occupied[view.robots[k]] = 0;
  for (int k = 0; k < f.robots; ++k) m_clear[view.robots[k]] = m_open[view.robots[k]];
  for (int c : m_claims) m_claimed[c] = 0;
  m_claims.clear();
  m_claimed_uncovered = m_claimed_unknown = 0;
}

}  // namespace fieldcov::baselines
