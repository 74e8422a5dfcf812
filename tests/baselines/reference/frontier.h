#pragma once
// Reference copy of baselines/frontier.{h,cpp} as it was before the cost-proportional rewrite
// (issue 13), header-only, in namespace fieldcov::baselines::reference. Only the exact-match
// tests (tests/baselines/execution_*_test.cpp) and the benchmark's "before" rows use it; do not
// change its behaviour.
#include <algorithm>
#include <span>
#include <vector>

#include "baselines/reference/field.h"
#include "baselines/reference/mover.h"
#include "env/actions.h"

namespace fieldcov::baselines::reference {

/// The frontier policy. Call reset() after the world's reset, then act() before every step.
class FrontierPolicy {
 public:
  /// Starts an episode of `world` from `state` (just reset).
  template <class World>
  void reset(const World& world, const typename World::State& state) {
    m_field = make_field(world);
    reference::read_view(world, state, m_field, m_view);
    begin(m_field, m_view);
  }
  /// One action per robot for the state's joint step.
  template <class World>
  void act(const World& world, const typename World::State& state, std::span<env::Action> out) {
    FIELDCOV_ASSERT(m_field.robots == world.robots());
    reference::read_view(world, state, m_field, m_view);
    choose(m_view, out);
  }

  /// The world-free core of reset(): `field` is kept.
  void begin(const Field& field, const View& view);
  /// The world-free core of act().
  void choose(const View& view, std::span<env::Action> out);

  /// Per map cell: known to the team so far.
  const std::vector<std::uint8_t>& known() const { return m_known; }
  /// Per robot: the goal cell chosen at the last step, or -1 when it had none.
  const std::vector<int>& goals() const { return m_goals; }

 private:
  void observe(const View& view);

  Field m_field;
  View m_view;
  Mover m_mover;
  std::vector<std::uint8_t> m_known;
  std::vector<int> m_goals;
  std::vector<Intent> m_intents;
  // Scratch.
  std::vector<std::uint8_t> m_open;  // known free or unknown in-map cells
  std::vector<std::uint8_t> m_mask;
  std::vector<std::uint8_t> m_claimed;
  std::vector<int> m_dist;
  std::vector<int> m_order;
};

inline void FrontierPolicy::begin(const Field& field, const View& view) {
  if (&field != &m_field) m_field = field;
  m_known.assign(m_field.free.size(), 0);
  m_goals.assign(static_cast<std::size_t>(m_field.robots), -1);
  m_intents.assign(static_cast<std::size_t>(m_field.robots), Intent{});
  m_mover.reset(m_field);
  observe(view);
}

inline void FrontierPolicy::observe(const View& view) {
  const Field& f = m_field;
  for (int i = 0; i < f.robots; ++i) {
    const core::Cell c = f.cell(view.robots[i]);
    const int r0 = std::max(0, c.row - f.delta), r1 = std::min(f.rows - 1, c.row + f.delta);
    const int c0 = std::max(0, c.col - f.delta), c1 = std::min(f.cols - 1, c.col + f.delta);
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) m_known[r * f.cols + col] = 1;
    }
  }
  for (std::size_t k = 0; k < m_known.size(); ++k) m_known[k] |= view.covered[k];
}

inline void FrontierPolicy::choose(const View& view, std::span<env::Action> out) {
  const Field& f = m_field;
  observe(view);
  const std::size_t cells = f.free.size();
  m_open.resize(cells);
  for (std::size_t k = 0; k < cells; ++k) m_open[k] = m_known[k] ? f.free[k] : 1;
  m_claimed.assign(cells, 0);

  auto uncovered = [&](int c) { return m_known[c] && f.free[c] && !view.covered[c]; };
  // Open neighbours that are not covered yet (uncovered or unknown): fewer means more urgent.
  auto loose_ends = [&](int c) {
    int count = 0;
    for (int a = 0; a < 4; ++a) {
      const int to = reference::move_target(f, m_open, c, a);
      if (to != kUnreached && !view.covered[to]) ++count;
    }
    return count;
  };
  // The nearest cell of m_order (BFS order) passing `want`; ties by loose ends when `rank`.
  auto nearest = [&](auto want, bool rank) {
    int best = -1;
    int best_rank = 0;
    for (int c : m_order) {
      if (best >= 0 && m_dist[c] > m_dist[best]) break;
      if (!want(c)) continue;
      const int r = rank ? loose_ends(c) : 0;
      if (best < 0 || r < best_rank) {
        best = c;
        best_rank = r;
      }
    }
    return best;
  };
  auto fresh = [&](int c) { return uncovered(c) && !m_claimed[c]; };
  auto any_uncovered = [&](int c) { return uncovered(c); };
  auto unknown = [&](int c) { return !m_known[c] && !m_claimed[c]; };
  auto any_unknown = [&](int c) { return !m_known[c]; };

  for (int i = 0; i < f.robots; ++i) {
    const int cur = view.robots[i];
    const int source[1] = {cur};
    // 1-2: other robots block the way.
    m_mask = m_open;
    for (int k = 0; k < f.robots; ++k) {
      if (k != i) m_mask[view.robots[k]] = 0;
    }
    reference::bfs(f, m_mask, source, m_dist, &m_order);
    int goal = nearest(fresh, true);
    if (goal < 0) goal = nearest(unknown, false);
    if (goal < 0) {
      // 3: through other robots.
      m_mask = m_open;
      reference::bfs(f, m_mask, source, m_dist, &m_order);
      goal = nearest(fresh, true);
      if (goal < 0) goal = nearest(any_uncovered, true);
      if (goal < 0) goal = nearest(any_unknown, false);
    }
    m_goals[i] = goal;
    Intent& intent = m_intents[i];
    intent.idle = goal < 0;
    if (goal < 0) continue;
    m_claimed[goal] = 1;
    const int target[1] = {goal};
    reference::bfs(f, m_mask, target, intent.dist);
  }
  m_mover.resolve(f, view, m_intents, out);
}

}  // namespace fieldcov::baselines::reference
