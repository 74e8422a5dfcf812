#pragma once
// Reference copy of the baselines' grid helpers as they were before the cost-proportional
// rewrite (issue 13): read_view, move_target, action_between and the full-field bfs. Only the
// exact-match tests (tests/baselines/execution_*_test.cpp) and the benchmark's "before" rows use
// it. Header-only, so the test binaries need no extra sources.
#include <cstdint>
#include <span>
#include <vector>

#include "baselines/field.h"
#include "env/actions.h"

namespace fieldcov::baselines::reference {

using baselines::Field;
using baselines::kUnreached;
using baselines::make_field;
using baselines::View;

template <class World>
void read_view(const World& world, const typename World::State& state, const Field& field,
               View& view) {
  view.robots.resize(static_cast<std::size_t>(field.robots));
  for (int i = 0; i < field.robots; ++i) view.robots[i] = field.index(world.cell_of(state, i));
  view.covered.assign(field.free.size(), 0);
  for (int r = 0; r < field.rows; ++r) {
    for (int c = 0; c < field.cols; ++c) {
      const int k = r * field.cols + c;
      if (field.free[k]) view.covered[k] = state.visits[world.to_padded({c, r})] > 0 ? 1 : 0;
    }
  }
  view.step = state.steps;
}

inline int move_target(const Field& field, std::span<const std::uint8_t> passable, int from,
                       int a) {
  const int col = from % field.cols;
  const int row = from / field.cols;
  const int dc = env::kActionDCol[a];
  const int dr = env::kActionDRow[a];
  const int c = col + dc;
  const int r = row + dr;
  if (c < 0 || r < 0 || c >= field.cols || r >= field.rows) return kUnreached;
  const int to = r * field.cols + c;
  if (!passable[to]) return kUnreached;
  if (dc != 0 && dr != 0) {
    if (!passable[row * field.cols + c] || !passable[r * field.cols + col]) return kUnreached;
  }
  return to;
}

inline env::Action action_between(const Field& field, int from, int to) {
  const int dc = to % field.cols - from % field.cols;
  const int dr = to / field.cols - from / field.cols;
  for (int a = 0; a < env::kMaxActions; ++a) {
    if (env::kActionDCol[a] == dc && env::kActionDRow[a] == dr) return static_cast<env::Action>(a);
  }
  FIELDCOV_ASSERT(false);
  return env::Action::Left;
}

inline void bfs(const Field& field, std::span<const std::uint8_t> passable,
                std::span<const int> sources, std::vector<int>& dist,
                std::vector<int>* order = nullptr) {
  dist.assign(passable.size(), kUnreached);
  std::vector<int> local;
  std::vector<int>& queue = order != nullptr ? *order : local;
  queue.clear();
  for (int s : sources) {
    if (dist[s] != kUnreached) continue;
    dist[s] = 0;
    queue.push_back(s);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int from = queue[head];
    for (int a = 0; a < field.actions; ++a) {
      const int to = reference::move_target(field, passable, from, a);
      if (to == kUnreached || dist[to] != kUnreached) continue;
      dist[to] = dist[from] + 1;
      queue.push_back(to);
    }
  }
}

}  // namespace fieldcov::baselines::reference
