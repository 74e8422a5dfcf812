#pragma once
// Reference copy of the planner's offline plan (baselines/plan.{h,cpp}) as it was before the
// full-size rewrite of issue 13 (commit 2d2c72c), header-only, in namespace
// fieldcov::baselines::reference_plan. The plan tests (tests/baselines/plan_*_test.cpp) compare
// the new plan with it; do not change its behaviour.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "baselines/field.h"

namespace fieldcov::baselines::reference_plan {

/// How the plan is made.
struct PlannerOptions {
  bool balance_routes = true;            ///< step 3 (route balancing)
  std::int64_t max_evaluations = 20000;  ///< budget of route evaluations per start of step 3
  int plateau_moves = 40;  ///< step 3 stops after this many moves in a row without a new best
  bool help = true;        ///< robots done with their route help the others
};

/// Step 3 runs on fields with at most this many target cells.
inline constexpr int kLocalSearchCells = 400;
/// Regions larger than this get the greedy route only (no distance matrix, no 2-opt).
inline constexpr int kMatrixCells = 2000;

/// The offline plan (as baselines::Plan was).
struct Plan {
  std::vector<int> owner;                 ///< per map cell: robot whose region it is, or -1
  std::vector<std::vector<int>> route;    ///< per robot: its region's cells in visiting order
  std::vector<std::vector<int>> leg;      ///< per robot: moves from route[k-1] to route[k]
  std::vector<std::int64_t> route_steps;  ///< per robot: length of its route (moves)
  std::vector<int> region_size;           ///< per robot: cells in its region
  std::int64_t evaluations = 0;           ///< route evaluations spent on route balancing
};

inline std::int64_t route_cells(const Field& field, std::span<const int> cells, int start,
                                std::vector<int>& order, std::vector<int>* legs = nullptr);

namespace detail {

inline constexpr int kFar = std::numeric_limits<int>::max() / 4;

/// The field with cardinal moves only: regions are 4-connected.
inline Field cardinal(const Field& field) {
  Field f = field;
  f.actions = 4;
  return f;
}

/// Cells of region `r` in ascending index order.
inline std::vector<int> cells_of(const std::vector<int>& owner, int r) {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(owner.size()); ++k) {
    if (owner[k] == r) out.push_back(k);
  }
  return out;
}

/// True when region `r` without cell `removed` is still 4-connected (it keeps `start`).
inline bool connected_without(const Field& f4, const std::vector<int>& owner, int r, int start,
                              int removed, int size, std::vector<std::uint8_t>& mask,
                              std::vector<int>& dist, std::vector<int>& order) {
  mask.assign(owner.size(), 0);
  for (std::size_t k = 0; k < owner.size(); ++k) mask[k] = owner[k] == r ? 1 : 0;
  mask[removed] = 0;
  const int source[1] = {start};
  bfs(f4, mask, source, dist, &order);
  return static_cast<int>(order.size()) == size - 1;
}

/// Step 1: Voronoi growth by a multi-source BFS from the starts.
inline std::vector<int> grow_regions(const Field& f4) {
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

/// Step 1, alternative starts for step 3: balanced growth. The smallest region (ties: robot
/// order) takes one unowned target cell next to it at a time: the one nearest its start
/// (`variant` 0) or the one whose distance from its start exceeds the nearest other start's by
/// the least (`variant` 1); ties by cell index. A region with no unowned neighbour stops growing.
inline std::vector<int> grow_balanced(const Field& f4, int variant) {
  const int n = f4.robots;
  std::vector<std::vector<int>> from_start(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int source[1] = {f4.starts[i]};
    bfs(f4, f4.target, source, from_start[i]);
  }
  std::vector<int> owner(f4.free.size(), -1);
  std::vector<int> size(static_cast<std::size_t>(n), 1);
  std::vector<std::uint8_t> active(static_cast<std::size_t>(n), 1);
  for (int i = 0; i < n; ++i) owner[f4.starts[i]] = i;
  for (;;) {
    int r = -1;
    for (int i = 0; i < n; ++i) {
      if (active[i] && (r < 0 || size[i] < size[r])) r = i;
    }
    if (r < 0) return owner;
    int best = -1;
    int best_key = 0;
    for (int k = 0; k < static_cast<int>(owner.size()); ++k) {
      if (!f4.target[k] || owner[k] >= 0 || from_start[r][k] == kUnreached) continue;
      bool touches = false;
      for (int a = 0; a < 4 && !touches; ++a) {
        const int to = move_target(f4, f4.target, k, a);
        touches = to != kUnreached && owner[to] == r;
      }
      if (!touches) continue;
      int key = from_start[r][k];
      if (variant == 1) {
        int nearest_other = kFar;
        for (int j = 0; j < n; ++j) {
          if (j != r && from_start[j][k] != kUnreached) {
            nearest_other = std::min(nearest_other, from_start[j][k]);
          }
        }
        if (nearest_other < kFar) key -= nearest_other;
      }
      if (best < 0 || key < best_key) {
        best = k;
        best_key = key;
      }
    }
    if (best < 0) {
      active[r] = 0;
      continue;
    }
    owner[best] = r;
    ++size[r];
  }
}

/// Step 2: cell balancing between adjacent regions.
inline void balance_cells(const Field& f4, std::vector<int>& owner) {
  const int n = f4.robots;
  std::vector<std::vector<int>> from_start(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int source[1] = {f4.starts[i]};
    bfs(f4, f4.target, source, from_start[i]);
  }
  std::vector<int> size(static_cast<std::size_t>(n), 0);
  for (int o : owner) {
    if (o >= 0) ++size[o];
  }
  std::vector<std::uint8_t> mask;
  std::vector<int> dist, order;
  for (;;) {
    // Adjacent pairs (a gives, b takes) with sizes two or more apart, largest gap first.
    std::vector<std::uint8_t> adjacent(static_cast<std::size_t>(n * n), 0);
    for (int k = 0; k < static_cast<int>(owner.size()); ++k) {
      if (owner[k] < 0) continue;
      for (int a = 0; a < 4; ++a) {
        const int to = move_target(f4, f4.target, k, a);
        if (to != kUnreached && owner[to] >= 0 && owner[to] != owner[k]) {
          adjacent[owner[k] * n + owner[to]] = 1;
        }
      }
    }
    std::vector<std::pair<int, int>> pairs;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        if (adjacent[a * n + b] && size[a] >= size[b] + 2) pairs.push_back({a, b});
      }
    }
    std::stable_sort(pairs.begin(), pairs.end(), [&](auto x, auto y) {
      return size[x.first] - size[x.second] > size[y.first] - size[y.second];
    });
    bool moved = false;
    for (auto [a, b] : pairs) {
      int best = -1;
      int best_score = 0;
      for (int k = 0; k < static_cast<int>(owner.size()); ++k) {
        if (owner[k] != a || k == f4.starts[a]) continue;
        bool touches = false;
        for (int d = 0; d < 4 && !touches; ++d) {
          const int to = move_target(f4, f4.target, k, d);
          touches = to != kUnreached && owner[to] == b;
        }
        if (!touches) continue;
        const int score = from_start[b][k] - from_start[a][k];
        if (best >= 0 && score >= best_score) continue;
        if (!connected_without(f4, owner, a, f4.starts[a], k, size[a], mask, dist, order)) continue;
        best = k;
        best_score = score;
      }
      if (best < 0) continue;
      owner[best] = b;
      --size[a];
      ++size[b];
      moved = true;
      break;
    }
    if (!moved) return;
  }
}

/// Length of `order` under the distance matrix `d` (n x n, local indices).
inline std::int64_t tour_length(const std::vector<int>& d, int n, const std::vector<int>& order) {
  std::int64_t sum = 0;
  for (std::size_t k = 1; k < order.size(); ++k) sum += d[order[k - 1] * n + order[k]];
  return sum;
}

/// 2-opt and or-opt on an open path with a fixed first element, until neither improves.
inline void improve(const std::vector<int>& d, int n, std::vector<int>& o) {
  const int m = static_cast<int>(o.size());
  auto D = [&](int a, int b) { return d[a * n + b]; };
  bool improved = true;
  std::vector<int> next;
  while (improved) {
    improved = false;
    // 2-opt: reverse o[i..j].
    for (int i = 1; i + 1 < m; ++i) {
      for (int j = i + 1; j < m; ++j) {
        int delta = D(o[i - 1], o[j]) - D(o[i - 1], o[i]);
        if (j + 1 < m) delta += D(o[i], o[j + 1]) - D(o[j], o[j + 1]);
        if (delta < 0) {
          std::reverse(o.begin() + i, o.begin() + j + 1);
          improved = true;
        }
      }
    }
    // Or-opt: move o[i..i+len-1] between o[p] and o[p+1] (or after the end), either way round.
    for (int len = 1; len <= 3; ++len) {
      for (int i = 1; i + len <= m; ++i) {
        const int s0 = o[i];
        const int s1 = o[i + len - 1];
        const int prev = o[i - 1];
        const bool has_after = i + len < m;
        const int after = has_after ? o[i + len] : -1;
        const int gain = D(prev, s0) + (has_after ? D(s1, after) - D(prev, after) : 0);
        int best_p = -2;
        bool best_rev = false;
        int best_cost = gain;
        for (int p = 0; p < m; ++p) {
          if (p >= i - 1 && p < i + len) continue;  // an edge touching the stretch
          const bool end = p + 1 >= m;
          for (int rev = 0; rev < 2; ++rev) {
            const int x = rev ? s1 : s0;
            const int y = rev ? s0 : s1;
            const int cost = end ? D(o[p], x) : D(o[p], x) + D(y, o[p + 1]) - D(o[p], o[p + 1]);
            if (cost < best_cost) {
              best_cost = cost;
              best_p = p;
              best_rev = rev != 0;
            }
          }
        }
        if (best_p == -2) continue;
        next.clear();
        std::vector<int> stretch(o.begin() + i, o.begin() + i + len);
        if (best_rev) std::reverse(stretch.begin(), stretch.end());
        for (int p = 0; p < m; ++p) {
          if (p >= i && p < i + len) continue;
          next.push_back(o[p]);
          if (p == best_p) next.insert(next.end(), stretch.begin(), stretch.end());
        }
        o.swap(next);
        improved = true;
      }
    }
  }
}

/// Route balancing objective: route lengths sorted in descending order.
inline std::vector<std::int64_t> objective(std::vector<std::int64_t> steps) {
  std::sort(steps.begin(), steps.end(), std::greater<>());
  return steps;
}

/// Step 3: local search on the route lengths. Besides improving moves it takes moves that keep
/// the objective (a plateau), a cell moved recently being tabu for kTabu iterations, so it can
/// cross to a better partition that no single move reaches; the best partition seen is kept.
inline void balance_routes(const Field& f, const Field& f4, std::vector<int>& owner,
                           std::vector<std::int64_t>& steps, const PlannerOptions& options,
                           std::int64_t& evaluations) {
  constexpr int kTabu = 12;
  const int n = f.robots;
  std::vector<int> size(static_cast<std::size_t>(n), 0);
  for (int o : owner) {
    if (o >= 0) ++size[o];
  }
  std::vector<std::uint8_t> mask;
  std::vector<int> dist, order, route;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) cells[r] = cells_of(owner, r);
  std::vector<std::int64_t> moved_at(owner.size(), -kTabu - 1);
  std::vector<int> best_owner = owner;
  std::vector<std::int64_t> best_steps = steps;
  std::vector<std::int64_t> best_ever = objective(steps);
  int plateau = 0;
  for (std::int64_t iteration = 0;
       evaluations < options.max_evaluations && plateau < options.plateau_moves; ++iteration) {
    const std::vector<std::int64_t> current = objective(steps);
    std::vector<std::int64_t> pick_objective;
    int pick_gap = 0;
    int pick_cell = -1, pick_from = -1, pick_to = -1;
    std::int64_t pick_from_steps = 0, pick_to_steps = 0;
    for (int k = 0; k < static_cast<int>(owner.size()) && evaluations < options.max_evaluations;
         ++k) {
      const int a = owner[k];
      if (a < 0 || k == f4.starts[a]) continue;
      std::vector<int> takers;
      for (int d = 0; d < 4; ++d) {
        const int to = move_target(f4, f4.target, k, d);
        if (to == kUnreached || owner[to] < 0 || owner[to] == a) continue;
        if (std::find(takers.begin(), takers.end(), owner[to]) == takers.end()) {
          takers.push_back(owner[to]);
        }
      }
      if (takers.empty()) continue;
      if (!connected_without(f4, owner, a, f4.starts[a], k, size[a], mask, dist, order)) continue;
      const bool tabu = iteration - moved_at[k] <= kTabu;
      std::vector<int> smaller;
      for (int c : cells[a]) {
        if (c != k) smaller.push_back(c);
      }
      const std::int64_t from_steps = reference_plan::route_cells(f, smaller, f.starts[a], route);
      ++evaluations;
      for (int b : takers) {
        std::vector<int> larger = cells[b];
        larger.insert(std::upper_bound(larger.begin(), larger.end(), k), k);
        const std::int64_t to_steps = reference_plan::route_cells(f, larger, f.starts[b], route);
        ++evaluations;
        std::vector<std::int64_t> trial = steps;
        trial[a] = from_steps;
        trial[b] = to_steps;
        std::vector<std::int64_t> value = objective(trial);
        // Tabu cells only for a new best; ties between moves: the larger size gap first.
        if (value > current || (tabu && !(value < best_ever))) continue;
        const int gap = size[a] - size[b];
        if (pick_cell >= 0 &&
            (value > pick_objective || (value == pick_objective && gap <= pick_gap))) {
          continue;
        }
        pick_objective = std::move(value);
        pick_gap = gap;
        pick_cell = k;
        pick_from = a;
        pick_to = b;
        pick_from_steps = from_steps;
        pick_to_steps = to_steps;
      }
    }
    if (pick_cell < 0) break;
    plateau = pick_objective < current ? 0 : plateau + 1;
    owner[pick_cell] = pick_to;
    moved_at[pick_cell] = iteration;
    --size[pick_from];
    ++size[pick_to];
    steps[pick_from] = pick_from_steps;
    steps[pick_to] = pick_to_steps;
    cells[pick_from] = cells_of(owner, pick_from);
    cells[pick_to] = cells_of(owner, pick_to);
    if (pick_objective < best_ever) {
      best_ever = pick_objective;
      best_owner = owner;
      best_steps = steps;
    }
  }
  owner = std::move(best_owner);
  steps = std::move(best_steps);
}

}  // namespace detail
using namespace detail;

inline std::int64_t route_cells(const Field& field, std::span<const int> cells, int start,
                                std::vector<int>& order, std::vector<int>* legs) {
  const int n = static_cast<int>(cells.size());
  order.clear();
  if (legs != nullptr) legs->clear();
  FIELDCOV_ASSERT(n > 0);
  std::vector<std::uint8_t> mask(field.free.size(), 0);
  std::vector<int> local(field.free.size(), -1);
  for (int k = 0; k < n; ++k) {
    mask[cells[k]] = 1;
    local[cells[k]] = k;
  }
  FIELDCOV_ASSERT(local[start] >= 0);
  // Unvisited 4-neighbours inside the set (Warnsdorff's tie-break).
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(n), 0);
  auto open_neighbours = [&](int cell) {
    int count = 0;
    for (int a = 0; a < 4; ++a) {
      const int to = move_target(field, mask, cell, a);
      if (to != kUnreached && !visited[local[to]]) ++count;
    }
    return count;
  };
  // Four fixed scan orders for the last tie-break.
  auto scan_key = [&](int variant, int cell) {
    const int col = cell % field.cols, row = cell / field.cols;
    switch (variant) {
      case 0:
        return cell;
      case 1:
        return -cell;
      case 2:
        return col * field.rows + row;
      default:
        return -(col * field.rows + row);
    }
  };
  std::vector<int> dist, bfs_order;

  if (n > kMatrixCells) {
    // Large regions: greedy only, one BFS from each visited cell.
    visited.assign(static_cast<std::size_t>(n), 0);
    int cur = start;
    visited[local[cur]] = 1;
    order.push_back(local[cur]);
    std::int64_t length = 0;
    if (legs != nullptr) legs->push_back(0);
    for (int step = 1; step < n; ++step) {
      const int source[1] = {cur};
      bfs(field, mask, source, dist, &bfs_order);
      int best = -1, best_rank = 0;
      for (int c : bfs_order) {
        if (best >= 0 && dist[c] > dist[best]) break;
        if (visited[local[c]]) continue;
        const int r = open_neighbours(c);
        if (best < 0 || r < best_rank || (r == best_rank && scan_key(0, c) < scan_key(0, best))) {
          best = c;
          best_rank = r;
        }
      }
      FIELDCOV_ASSERT(best >= 0);
      length += dist[best];
      if (legs != nullptr) legs->push_back(dist[best]);
      visited[local[best]] = 1;
      order.push_back(best);
      cur = best;
    }
    order[0] = start;
    return length;
  }

  // Distance matrix inside the set.
  std::vector<int> d(static_cast<std::size_t>(n) * n, kFar);
  for (int k = 0; k < n; ++k) {
    const int source[1] = {cells[k]};
    bfs(field, mask, source, dist, &bfs_order);
    for (int c : bfs_order) d[static_cast<std::size_t>(k) * n + local[c]] = dist[c];
  }
  std::vector<int> best_order;
  std::int64_t best_length = std::numeric_limits<std::int64_t>::max();
  std::vector<int> o;
  for (int variant = 0; variant < 4; ++variant) {
    visited.assign(static_cast<std::size_t>(n), 0);
    o.clear();
    int cur = local[start];
    visited[cur] = 1;
    o.push_back(cur);
    for (int step = 1; step < n; ++step) {
      int best = -1, best_d = 0, best_rank = 0, best_key = 0;
      for (int w = 0; w < n; ++w) {
        if (visited[w]) continue;
        const int dw = d[static_cast<std::size_t>(cur) * n + w];
        if (best >= 0 && dw > best_d) continue;
        const int r = open_neighbours(cells[w]);
        const int key = scan_key(variant, cells[w]);
        if (best < 0 || dw < best_d || r < best_rank || (r == best_rank && key < best_key)) {
          best = w;
          best_d = dw;
          best_rank = r;
          best_key = key;
        }
      }
      visited[best] = 1;
      o.push_back(best);
      cur = best;
    }
    improve(d, n, o);
    const std::int64_t length = tour_length(d, n, o);
    if (length < best_length) {
      best_length = length;
      best_order = o;
    }
  }
  for (std::size_t k = 0; k < best_order.size(); ++k) {
    order.push_back(cells[best_order[k]]);
    if (legs != nullptr) {
      legs->push_back(k == 0 ? 0
                             : d[static_cast<std::size_t>(best_order[k - 1]) * n + best_order[k]]);
    }
  }
  return best_length;
}

inline Plan make_plan(const Field& field, const PlannerOptions& options = {}) {
  const Field f4 = cardinal(field);
  const int n = field.robots;
  int targets = 0;
  for (std::uint8_t t : field.target) targets += t;
  const bool search = options.balance_routes && n >= 2 && targets <= kLocalSearchCells;
  Plan plan;
  std::vector<std::int64_t> best_objective;
  std::vector<int> order;
  // Step 3 runs from three starting partitions; the best result (ties: the earlier) is kept.
  for (int start = 0; start < (search ? 3 : 1); ++start) {
    std::vector<int> owner = start == 0 ? grow_regions(f4) : grow_balanced(f4, start - 1);
    balance_cells(f4, owner);
    std::vector<std::int64_t> steps(static_cast<std::size_t>(n), 0);
    for (int r = 0; r < n; ++r) {
      const std::vector<int> cells = cells_of(owner, r);
      steps[r] = reference_plan::route_cells(field, cells, field.starts[r], order);
    }
    if (search) {
      std::int64_t spent = 0;  // the budget is per starting partition
      balance_routes(field, f4, owner, steps, options, spent);
      plan.evaluations += spent;
    }
    std::vector<std::int64_t> value = objective(steps);
    if (start == 0 || value < best_objective) {
      best_objective = std::move(value);
      plan.owner = std::move(owner);
    }
  }
  plan.route.resize(static_cast<std::size_t>(n));
  plan.leg.resize(static_cast<std::size_t>(n));
  plan.route_steps.assign(static_cast<std::size_t>(n), 0);
  plan.region_size.assign(static_cast<std::size_t>(n), 0);
  for (int r = 0; r < n; ++r) {
    const std::vector<int> cells = cells_of(plan.owner, r);
    plan.region_size[r] = static_cast<int>(cells.size());
    plan.route_steps[r] =
        reference_plan::route_cells(field, cells, field.starts[r], plan.route[r], &plan.leg[r]);
  }
  return plan;
}

}  // namespace fieldcov::baselines::reference_plan
