#include "baselines/mover.h"

#include <algorithm>
#include <limits>

namespace fieldcov::baselines {

namespace {

constexpr int kFar = std::numeric_limits<int>::max();

int dist_at(const Field& field, const Intent& intent, const FarDistance& far, int robot, int cell) {
  const int box = intent.box_index(field, cell);
  const int d = box >= 0 && intent.near[box] != kNotSettled ? intent.near[box] : far(robot, cell);
  return d == kUnreached ? kFar : d;
}

}  // namespace

void Mover::reset(const Field& field) {
  m_waits.assign(static_cast<std::size_t>(field.robots), 0);
  m_back.assign(static_cast<std::size_t>(field.robots), 0);
  m_came_from.assign(static_cast<std::size_t>(field.robots), -1);
  m_two_back.assign(static_cast<std::size_t>(field.robots), -1);
  m_team_cycle = 0;
  m_occupant.assign(field.free.size(), 0);
  m_reserved.assign(field.free.size(), 0);
  m_touched.clear();
}

void Mover::resolve(const Field& field, const View& view, std::span<const Intent> intents,
                    const FarDistance& far, std::span<env::Action> out) {
  const int n = field.robots;
  FIELDCOV_ASSERT(static_cast<int>(intents.size()) == n);
  FIELDCOV_ASSERT(static_cast<int>(out.size()) == n);
  if (static_cast<int>(m_waits.size()) != n || m_occupant.size() != field.free.size()) {
    reset(field);
  }
  const std::span<const std::uint8_t> free(field.free);
  for (int i = 0; i < n; ++i) m_occupant[view.robots[i]] = i + 1;
  m_touched.clear();
  m_next.assign(static_cast<std::size_t>(n), -1);
  m_desired.assign(static_cast<std::size_t>(n), -1);
  m_make_way.assign(static_cast<std::size_t>(n), -1);
  // The team's cells repeat with period 2 (so nobody covers anything new) since kCycle steps.
  bool period2 = true;
  for (int i = 0; i < n; ++i) {
    period2 = period2 && m_two_back[i] == view.robots[i];
    m_two_back[i] = m_came_from[i];
  }
  m_team_cycle = period2 ? m_team_cycle + 1 : 0;
  m_in_cycle.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    m_in_cycle[i] = m_team_cycle >= kCycle && m_back[i] >= kCycle ? 1 : 0;
  }

  // Robot i's steps to its goal from `cell`.
  auto dist = [&](int i, int cell) { return dist_at(field, intents[i], far, i, cell); };
  // The move each robot with a goal would make if no robot were in the way.
  for (int i = 0; i < n; ++i) {
    if (intents[i].idle) continue;
    const int cur = view.robots[i];
    FIELDCOV_ASSERT(intents[i].center == cur);
    int best = -1;
    for (int a = 0; a < field.actions; ++a) {
      const int to = move_target(field, free, cur, a);
      if (to == kUnreached || dist(i, to) >= dist(i, cur)) continue;
      if (best < 0 || dist(i, to) < dist(i, best) ||
          (dist(i, to) == dist(i, best) && !view.covered[to] && view.covered[best])) {
        best = to;
      }
    }
    m_desired[i] = best;
  }
  // Who makes way for whom: an idle robot in a robot's way, or the higher index of a head-on pair.
  for (int i = 0; i < n; ++i) {
    if (m_desired[i] < 0) continue;
    const int k = m_occupant[m_desired[i]] - 1;
    if (k < 0 || k == i) continue;
    if (has_failed(view, k)) continue;  // it cannot make way (its cell is not free anyway)
    if (intents[k].idle) {
      if (m_make_way[k] < 0) m_make_way[k] = i;
    } else if (m_desired[k] == view.robots[i] && k > i) {
      m_make_way[k] = i;
    }
  }

  auto allowed = [&](int i, int to) {
    if (m_reserved[to]) return false;
    const int k = m_occupant[to] - 1;
    if (k < 0 || k == i) return true;
    // Sequential moves: a cell an earlier robot has left is free again.
    return field.sequential && k < i && m_next[k] != view.robots[k];
  };
  auto commit = [&](int i, int to) {
    m_next[i] = to;
    m_reserved[to] = 1;
    m_touched.push_back(to);
    out[i] = action_between(field, view.robots[i], to);
  };
  // A move the world refuses, so the robot stays (see the header for the order of preference).
  // A step to an allowed covered neighbour (the first in action order), or false.
  auto shuffle = [&](int i) {
    const int cur = view.robots[i];
    for (int a = 0; a < field.actions; ++a) {
      const int to = move_target(field, free, cur, a);
      if (to != kUnreached && view.covered[to] && allowed(i, to)) {
        commit(i, to);
        return true;
      }
    }
    return false;
  };
  auto wait = [&](int i) {
    const int cur = view.robots[i];
    // All at once (physics): bumping into a wall is a contact and a failed primitive, so a
    // robot rather steps to a covered neighbour and back.
    if (!field.sequential && shuffle(i)) return;
    m_next[i] = cur;
    m_reserved[cur] = 1;
    m_touched.push_back(cur);
    for (int a = 0; a < 4; ++a) {
      if (move_target(field, free, cur, a) == kUnreached) {
        out[i] = static_cast<env::Action>(a);
        return;
      }
    }
    if (field.sequential) {
      for (int a = 0; a < 4; ++a) {
        const int to = move_target(field, free, cur, a);
        const int k = m_occupant[to] - 1;
        if (k > i || (k >= 0 && k < i && m_next[k] == view.robots[k])) {
          out[i] = static_cast<env::Action>(a);
          return;
        }
      }
    }
    // Nowhere to bump into: step to an allowed neighbour, a covered one first.
    int pick = -1;
    for (int a = 0; a < field.actions; ++a) {
      const int to = move_target(field, free, cur, a);
      if (to == kUnreached || !allowed(i, to)) continue;
      if (pick < 0 || (view.covered[to] && !view.covered[pick])) pick = to;
    }
    m_reserved[cur] = 0;
    if (pick >= 0) {
      commit(i, pick);
    } else {
      m_reserved[cur] = 1;
      out[i] = env::Action::Left;  // boxed in by robots: any move is refused or stalls
    }
  };

  // Calls `visit` with each other robot in a cycle in robot i's 3 x 3 box; stops at true.
  auto cycle_neighbours = [&](int i, auto&& visit) {
    const int col = view.robots[i] % field.cols;
    const int row = view.robots[i] / field.cols;
    for (int r = std::max(row - 1, 0); r <= std::min(row + 1, field.rows - 1); ++r) {
      for (int c = std::max(col - 1, 0); c <= std::min(col + 1, field.cols - 1); ++c) {
        const int k = m_occupant[r * field.cols + c] - 1;
        if (k >= 0 && k != i && m_in_cycle[k] && visit(k)) return;
      }
    }
  };
  // Robot i is in a cycle and the highest index of the robots in a cycle in its box.
  auto breaks_cycle = [&](int i) {
    if (!m_in_cycle[i]) return false;
    bool highest = true;
    cycle_neighbours(i, [&](int k) { return !(highest = k < i); });
    return highest;
  };

  for (int i = 0; i < n; ++i) {
    const int cur = view.robots[i];
    const int came_from = m_came_from[i];
    m_came_from[i] = cur;
    const int back = m_back[i];
    m_back[i] = 0;
    if (has_failed(view, i)) {
      out[i] = env::Action::Left;  // the world ignores a failed robot's action
      continue;
    }
    if (m_make_way[i] >= 0) {
      // Step off the requester's way: prefer cells not nearer its goal than this one.
      const int r = m_make_way[i];
      int pick = -1;
      bool pick_off = false;
      for (int a = 0; a < field.actions; ++a) {
        const int to = move_target(field, free, cur, a);
        if (to == kUnreached || to == view.robots[r] || !allowed(i, to)) continue;
        const bool off = dist(r, to) >= dist(r, cur);
        if (pick < 0 || (off && !pick_off)) {
          pick = to;
          pick_off = off;
        }
      }
      if (pick >= 0) {
        commit(i, pick);
        m_waits[i] = 0;
        continue;
      }
    }
    if (intents[i].idle) {
      m_waits[i] = 0;
      wait(i);
      continue;
    }
    int best = -1;
    for (int a = 0; a < field.actions; ++a) {
      const int to = move_target(field, free, cur, a);
      if (to == kUnreached || !allowed(i, to) || dist(i, to) >= dist(i, cur)) continue;
      if (best < 0 || dist(i, to) < dist(i, best) ||
          (dist(i, to) == dist(i, best) && !view.covered[to] && view.covered[best])) {
        best = to;
      }
    }
    if (best >= 0 && breaks_cycle(i)) {
      // Livelock: it has gone back to the cell it came from kCycle steps in a row, as two robots
      // do that try to pass each other and each step aside to the same side, and so has the
      // team. It waits one step (the higher index of such robots side by side), so the other can
      // go round it.
      wait(i);
      continue;
    }
    if (best >= 0) {
      if (best == came_from) m_back[i] = back + 1;
      commit(i, best);
      m_waits[i] = 0;
      continue;
    }
    if (++m_waits[i] >= kPatience) {
      // Side-step: the allowed neighbour nearest the goal, ties in a rotating order.
      const int rot = static_cast<int>((view.step + i) % field.actions);
      int pick = -1;
      for (int j = 0; j < field.actions; ++j) {
        const int to = move_target(field, free, cur, (j + rot) % field.actions);
        if (to == kUnreached || !allowed(i, to)) continue;
        if (pick < 0 || dist(i, to) < dist(i, pick)) pick = to;
      }
      if (pick >= 0) {
        commit(i, pick);
        m_waits[i] = 0;
        continue;
      }
    }
    wait(i);
  }
  for (int i = 0; i < n; ++i) m_occupant[view.robots[i]] = 0;
  for (int c : m_touched) m_reserved[c] = 0;
}

}  // namespace fieldcov::baselines
