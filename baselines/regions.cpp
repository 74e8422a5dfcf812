#include "baselines/regions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace fieldcov::baselines::regions {

namespace {

constexpr int kFar = std::numeric_limits<int>::max() / 4;

/// The 4-neighbours of `k` on the grid (row-major), -1 outside.
std::array<int, 4> neighbours4(const Field& f, int k) {
  const int col = k % f.cols, row = k / f.cols;
  return {col > 0 ? k - 1 : -1, row > 0 ? k - f.cols : -1, col + 1 < f.cols ? k + 1 : -1,
          row + 1 < f.rows ? k + f.cols : -1};
}

}  // namespace

std::vector<std::vector<int>> start_distances(const Field& f4) {
  std::vector<std::vector<int>> out(static_cast<std::size_t>(f4.robots));
  for (int i = 0; i < f4.robots; ++i) {
    const int source[1] = {f4.starts[i]};
    bfs(f4, f4.target, source, out[i]);
  }
  return out;
}

std::vector<int> grow_voronoi(const Field& f4) {
  std::vector<int> owner(f4.free.size(), -1);
  std::vector<int> queue;
  for (int i = 0; i < f4.robots; ++i) {
    owner[f4.starts[i]] = i;
    queue.push_back(f4.starts[i]);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int from = queue[head];
    for (int a = 0; a < 4; ++a) {
      const int to = move_target(f4, f4.target, from, a);
      if (to == kUnreached || owner[to] >= 0) continue;
      owner[to] = owner[from];
      queue.push_back(to);
    }
  }
  return owner;
}

std::vector<int> grow_weighted(const Field& f4, int rounds) {
  const int n = f4.robots;
  const std::size_t cells = f4.free.size();
  int targets = 0;
  for (std::uint8_t t : f4.target) targets += t;
  const double quota = static_cast<double>(targets) / n;
  std::vector<int> start_of(cells, -1);
  for (int i = 0; i < n; ++i) start_of[f4.starts[i]] = i;
  std::vector<double> bias(static_cast<std::size_t>(n), 0.0);
  std::vector<double> dist(cells);
  std::vector<int> owner(cells, -1), best;
  std::int64_t best_error = -1;
  using Item = std::pair<double, std::pair<int, int>>;  // (distance, (robot, cell))
  for (int round = 0; round < rounds; ++round) {
    // Multi-source Dijkstra from all starts at once, start i at distance bias[i]; a cell joins
    // the region of the cell it was reached from (ties: the lower distance, then robot, then
    // cell), so each region is connected through its search tree; a start is only ever its own
    // robot's.
    std::fill(owner.begin(), owner.end(), -1);
    std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    for (int i = 0; i < n; ++i) {
      dist[f4.starts[i]] = bias[i];
      heap.push({bias[i], {i, f4.starts[i]}});
    }
    while (!heap.empty()) {
      const auto [d, rc] = heap.top();
      heap.pop();
      const auto [r, k] = rc;
      if (owner[k] >= 0 || d > dist[k]) continue;
      owner[k] = r;
      for (int a = 0; a < 4; ++a) {
        const int to = move_target(f4, f4.target, k, a);
        if (to == kUnreached || owner[to] >= 0) continue;
        if (start_of[to] >= 0 && start_of[to] != r) continue;
        if (d + 1.0 < dist[to]) {
          dist[to] = d + 1.0;
          heap.push({d + 1.0, {r, to}});
        }
      }
    }
    // Sizes against the quota; regions with too many cells get a larger bias, in proportion to
    // the excess over their boundary (about the cells a unit of bias moves).
    std::vector<int> size(static_cast<std::size_t>(n), 0), boundary(static_cast<std::size_t>(n), 0);
    for (std::size_t k = 0; k < cells; ++k) {
      const int o = owner[k];
      if (o < 0) continue;
      ++size[o];
      for (int to : neighbours4(f4, static_cast<int>(k))) {
        if (to >= 0 && owner[to] >= 0 && owner[to] != o) {
          ++boundary[o];
          break;
        }
      }
    }
    std::int64_t error = 0;
    for (int r = 0; r < n; ++r) error += std::llabs(static_cast<long long>(size[r] * n - targets));
    if (best_error < 0 || error < best_error) {
      best_error = error;
      best = owner;
    }
    if (error <= n * n) break;  // every region within a cell of the quota
    for (int r = 0; r < n; ++r) {
      bias[r] += 0.5 * (size[r] - quota) / std::max(boundary[r], 1);
    }
  }
  return best;
}

std::vector<int> grow_balanced(const Field& f4, int variant,
                               const std::vector<std::vector<int>>& from_start) {
  const int n = f4.robots;
  const std::size_t cells = f4.free.size();
  // Nearest and second nearest start of each cell, for variant 1.
  std::vector<int> first_d(cells, kFar), first_r(cells, -1), second_d(cells, kFar);
  if (variant == 1) {
    for (int j = 0; j < n; ++j) {
      for (std::size_t k = 0; k < cells; ++k) {
        const int d = from_start[j][k];
        if (d == kUnreached) continue;
        if (d < first_d[k]) {
          second_d[k] = first_d[k];
          first_d[k] = d;
          first_r[k] = j;
        } else if (d < second_d[k]) {
          second_d[k] = d;
        }
      }
    }
  }
  auto key_of = [&](int r, int k) {
    int key = from_start[r][k];
    if (variant == 1) {
      const int other = first_r[k] == r ? second_d[k] : first_d[k];
      if (other < kFar) key -= other;
    }
    return key;
  };
  using Item = std::pair<int, int>;  // (key, cell)
  std::vector<std::priority_queue<Item, std::vector<Item>, std::greater<>>> heap(
      static_cast<std::size_t>(n));
  std::vector<int> owner(cells, -1);
  std::vector<int> size(static_cast<std::size_t>(n), 1);
  std::vector<std::uint8_t> active(static_cast<std::size_t>(n), 1);
  for (int i = 0; i < n; ++i) owner[f4.starts[i]] = i;
  auto push_around = [&](int r, int from) {
    for (int a = 0; a < 4; ++a) {
      const int to = move_target(f4, f4.target, from, a);
      if (to == kUnreached || owner[to] >= 0 || from_start[r][to] == kUnreached) continue;
      heap[r].push({key_of(r, to), to});
    }
  };
  for (int i = 0; i < n; ++i) push_around(i, f4.starts[i]);
  for (;;) {
    int r = -1;
    for (int i = 0; i < n; ++i) {
      if (active[i] && (r < 0 || size[i] < size[r])) r = i;
    }
    if (r < 0) return owner;
    while (!heap[r].empty() && owner[heap[r].top().second] >= 0) heap[r].pop();
    if (heap[r].empty()) {
      active[r] = 0;
      continue;
    }
    const int best = heap[r].top().second;
    heap[r].pop();
    owner[best] = r;
    ++size[r];
    push_around(r, best);
  }
}

std::vector<int> sizes(const std::vector<int>& owner, int robots) {
  std::vector<int> out(static_cast<std::size_t>(robots), 0);
  for (int o : owner) {
    if (o >= 0) ++out[o];
  }
  return out;
}

CutCells::CutCells(const Field& f4, int robots)
    : m_f4(&f4),
      m_fresh(static_cast<std::size_t>(robots), 0),
      m_cut(f4.free.size(), 0),
      m_disc(f4.free.size(), -1),
      m_low(f4.free.size(), 0),
      m_parent(f4.free.size(), -1) {}

bool CutCells::removable(const std::vector<int>& owner, int r, int start,
                         std::span<const int> cells, int k) {
  if (!m_fresh[r]) refresh(owner, r, start, cells);
  return k != start && !m_cut[k];
}

void CutCells::refresh(const std::vector<int>& owner, int r, int start,
                       std::span<const int> cells) {
  for (int k : cells) {
    m_disc[k] = -1;
    m_cut[k] = 0;
  }
  // Iterative DFS from the start; a non-root cell v is a cut vertex when a DFS child c has
  // low[c] >= disc[v].
  int time = 0;
  m_stack.clear();
  m_stack.push_back({start, 0});
  m_disc[start] = m_low[start] = time++;
  m_parent[start] = -1;
  while (!m_stack.empty()) {
    auto& [v, i] = m_stack.back();
    if (i < 4) {
      const int to = neighbours4(*m_f4, v)[i++];
      if (to < 0 || owner[to] != r) continue;
      if (m_disc[to] < 0) {
        m_parent[to] = v;
        m_disc[to] = m_low[to] = time++;
        m_stack.push_back({to, 0});
      } else if (to != m_parent[v]) {
        m_low[v] = std::min(m_low[v], m_disc[to]);
      }
      continue;
    }
    const int done = v;
    m_stack.pop_back();
    const int p = m_parent[done];
    if (p < 0) continue;
    m_low[p] = std::min(m_low[p], m_low[done]);
    if (m_parent[p] >= 0 && m_low[done] >= m_disc[p]) m_cut[p] = 1;
  }
  m_fresh[r] = 1;
}

void balance_quota(const Field& f4, std::vector<int>& owner, std::span<const int> quota,
                   const std::vector<std::vector<int>>& from_start) {
  const int n = f4.robots;
  std::vector<int> size = sizes(owner, n);
  std::vector<int> ex(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) ex[r] = size[r] - quota[r];
  // Region cell lists (unordered) and the count of 4-adjacent cell pairs between regions.
  std::vector<std::vector<int>> list(static_cast<std::size_t>(n));
  std::vector<int> where(owner.size(), -1);
  std::vector<int> adjc(static_cast<std::size_t>(n) * n, 0);
  for (int k = 0; k < static_cast<int>(owner.size()); ++k) {
    const int a = owner[k];
    if (a < 0) continue;
    where[k] = static_cast<int>(list[a].size());
    list[a].push_back(k);
    for (int to : neighbours4(f4, k)) {
      if (to >= 0 && owner[to] >= 0 && owner[to] != a) ++adjc[a * n + owner[to]];
    }
  }
  CutCells cut(f4, n);
  std::vector<std::pair<int, int>> pairs;
  std::vector<std::pair<int, int>> candidates;  // (score, cell)
  for (;;) {
    pairs.clear();
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        if (adjc[a * n + b] > 0 && ex[a] >= ex[b] + 2) pairs.push_back({a, b});
      }
    }
    std::stable_sort(pairs.begin(), pairs.end(), [&](auto x, auto y) {
      return ex[x.first] - ex[x.second] > ex[y.first] - ex[y.second];
    });
    bool moved = false;
    for (auto [a, b] : pairs) {
      candidates.clear();
      for (int k : list[a]) {
        if (k == f4.starts[a]) continue;
        bool touches = false;
        for (int to : neighbours4(f4, k)) touches = touches || (to >= 0 && owner[to] == b);
        if (touches) candidates.push_back({from_start[b][k] - from_start[a][k], k});
      }
      std::sort(candidates.begin(), candidates.end());
      int pick = -1;
      for (auto [score, k] : candidates) {
        if (cut.removable(owner, a, f4.starts[a], list[a], k)) {
          pick = k;
          break;
        }
      }
      if (pick < 0) continue;
      // Move `pick` from a to b.
      for (int to : neighbours4(f4, pick)) {
        if (to < 0 || owner[to] < 0) continue;
        const int o = owner[to];
        if (o != a) {
          --adjc[a * n + o];
          --adjc[o * n + a];
        }
        if (o != b) {
          ++adjc[b * n + o];
          ++adjc[o * n + b];
        }
      }
      const int w = where[pick];
      list[a][w] = list[a].back();
      where[list[a][w]] = w;
      list[a].pop_back();
      where[pick] = static_cast<int>(list[b].size());
      list[b].push_back(pick);
      owner[pick] = b;
      cut.touch(a);
      cut.touch(b);
      --size[a];
      ++size[b];
      --ex[a];
      ++ex[b];
      moved = true;
      break;
    }
    if (!moved) return;
  }
}

}  // namespace fieldcov::baselines::regions
