#pragma once
// Reference copy of baselines/mover.{h,cpp} as it was before the cost-proportional rewrite
// (issue 13), header-only, in namespace fieldcov::baselines::reference. Only the exact-match
// tests (tests/baselines/execution_*_test.cpp) and the benchmark's "before" rows use it; do not
// change its behaviour.
#include <limits>
#include <span>
#include <vector>

#include "baselines/reference/field.h"
#include "env/actions.h"

namespace fieldcov::baselines::reference {

/// What one robot wants this step.
struct Intent {
  bool idle = true;       ///< no goal: it waits, unless it stands in another robot's way
  std::vector<int> dist;  ///< with a goal: steps to it from every cell (kUnreached: no way)
};

/// Move resolution with per-robot wait counters (state across the steps of one episode).
class Mover {
 public:
  /// Consecutive waits after which a robot with a goal side-steps.
  static constexpr int kPatience = 3;

  /// Starts an episode.
  void reset(const Field& field);
  /// Writes one action per robot for `intents` (one per robot) in the team's `view`.
  void resolve(const Field& field, const View& view, std::span<const Intent> intents,
               std::span<env::Action> out);

 private:
  std::vector<int> m_waits;
  // Per-step scratch.
  std::vector<int> m_occupant;  // per cell: 1 + robot standing on it, or 0
  std::vector<std::uint8_t> m_reserved;
  std::vector<int> m_next;
  std::vector<int> m_desired;
  std::vector<int> m_make_way;  // per robot: the robot it makes way for, or -1
};

namespace {

constexpr int kFar = std::numeric_limits<int>::max();

int dist_at(const std::vector<int>& dist, int cell) {
  const int d = dist[cell];
  return d == kUnreached ? kFar : d;
}

}  // namespace

inline void Mover::reset(const Field& field) {
  m_waits.assign(static_cast<std::size_t>(field.robots), 0);
}

inline void Mover::resolve(const Field& field, const View& view, std::span<const Intent> intents,
                           std::span<env::Action> out) {
  const int n = field.robots;
  FIELDCOV_ASSERT(static_cast<int>(intents.size()) == n);
  FIELDCOV_ASSERT(static_cast<int>(out.size()) == n);
  if (static_cast<int>(m_waits.size()) != n) reset(field);
  const std::span<const std::uint8_t> free(field.free);
  m_occupant.assign(field.free.size(), 0);
  for (int i = 0; i < n; ++i) m_occupant[view.robots[i]] = i + 1;
  m_reserved.assign(field.free.size(), 0);
  m_next.assign(static_cast<std::size_t>(n), -1);
  m_desired.assign(static_cast<std::size_t>(n), -1);
  m_make_way.assign(static_cast<std::size_t>(n), -1);

  // The move each robot with a goal would make if no robot were in the way.
  for (int i = 0; i < n; ++i) {
    if (intents[i].idle) continue;
    const std::vector<int>& dist = intents[i].dist;
    const int cur = view.robots[i];
    int best = -1;
    for (int a = 0; a < field.actions; ++a) {
      const int to = reference::move_target(field, free, cur, a);
      if (to == kUnreached || dist_at(dist, to) >= dist_at(dist, cur)) continue;
      if (best < 0 || dist_at(dist, to) < dist_at(dist, best) ||
          (dist_at(dist, to) == dist_at(dist, best) && !view.covered[to] && view.covered[best])) {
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
    out[i] = reference::action_between(field, view.robots[i], to);
  };
  // A move the world refuses, so the robot stays (see the header for the order of preference).
  // A step to an allowed covered neighbour (the first in action order), or false.
  auto shuffle = [&](int i) {
    const int cur = view.robots[i];
    for (int a = 0; a < field.actions; ++a) {
      const int to = reference::move_target(field, free, cur, a);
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
    for (int a = 0; a < 4; ++a) {
      if (reference::move_target(field, free, cur, a) == kUnreached) {
        out[i] = static_cast<env::Action>(a);
        return;
      }
    }
    if (field.sequential) {
      for (int a = 0; a < 4; ++a) {
        const int to = reference::move_target(field, free, cur, a);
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
      const int to = reference::move_target(field, free, cur, a);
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

  for (int i = 0; i < n; ++i) {
    const int cur = view.robots[i];
    if (m_make_way[i] >= 0) {
      // Step off the requester's way: prefer cells not nearer its goal than this one.
      const int r = m_make_way[i];
      const std::vector<int>& rd = intents[r].dist;
      int pick = -1;
      bool pick_off = false;
      for (int a = 0; a < field.actions; ++a) {
        const int to = reference::move_target(field, free, cur, a);
        if (to == kUnreached || to == view.robots[r] || !allowed(i, to)) continue;
        const bool off = dist_at(rd, to) >= dist_at(rd, cur);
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
    const std::vector<int>& dist = intents[i].dist;
    int best = -1;
    for (int a = 0; a < field.actions; ++a) {
      const int to = reference::move_target(field, free, cur, a);
      if (to == kUnreached || !allowed(i, to) || dist_at(dist, to) >= dist_at(dist, cur)) continue;
      if (best < 0 || dist_at(dist, to) < dist_at(dist, best) ||
          (dist_at(dist, to) == dist_at(dist, best) && !view.covered[to] && view.covered[best])) {
        best = to;
      }
    }
    if (best >= 0) {
      commit(i, best);
      m_waits[i] = 0;
      continue;
    }
    if (++m_waits[i] >= kPatience) {
      // Side-step: the allowed neighbour nearest the goal, ties in a rotating order.
      const int rot = static_cast<int>((view.step + i) % field.actions);
      int pick = -1;
      for (int j = 0; j < field.actions; ++j) {
        const int to = reference::move_target(field, free, cur, (j + rot) % field.actions);
        if (to == kUnreached || !allowed(i, to)) continue;
        if (pick < 0 || dist_at(dist, to) < dist_at(dist, pick)) pick = to;
      }
      if (pick >= 0) {
        commit(i, pick);
        m_waits[i] = 0;
        continue;
      }
    }
    wait(i);
  }
}

}  // namespace fieldcov::baselines::reference
