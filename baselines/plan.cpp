#include "baselines/plan.h"

#include <algorithm>
#include <functional>
#include <limits>

#include "baselines/regions.h"
#include "baselines/routes.h"

namespace fieldcov::baselines {

namespace {

/// Rounds of the weighted Voronoi growth.
constexpr int kWeightRounds = 40;

/// The field with cardinal moves only: regions are 4-connected.
Field cardinal(const Field& field) {
  Field f = field;
  f.actions = 4;
  return f;
}

/// Cells of region `r` in ascending index order.
std::vector<int> cells_of(const std::vector<int>& owner, int r) {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(owner.size()); ++k) {
    if (owner[k] == r) out.push_back(k);
  }
  return out;
}

/// Route lengths of regions, counting what was spent.
struct Evaluator {
  explicit Evaluator(const Field& f) : field(f) {}
  const Field& field;
  std::int64_t evaluations = 0;
  std::int64_t cells = 0;
  std::vector<int> order;

  std::int64_t steps(std::span<const int> region, int start) {
    ++evaluations;
    cells += static_cast<std::int64_t>(region.size());
    return route_cells(field, region, start, order);
  }
};

/// Route balancing objective: route lengths sorted in descending order.
std::vector<std::int64_t> objective(std::vector<std::int64_t> steps) {
  std::sort(steps.begin(), steps.end(), std::greater<>());
  return steps;
}

/// Step 3: quotas from route-length estimates, rebalanced and routed again, a few rounds.
void balance_estimates(const Field& f4, std::vector<int>& owner, std::vector<std::int64_t>& steps,
                       const std::vector<std::vector<int>>& from_start, int rounds,
                       Evaluator& eval) {
  const int n = f4.robots;
  std::vector<int> best_owner = owner;
  std::vector<std::int64_t> best_steps = steps;
  std::vector<std::int64_t> best_value = objective(steps);
  int stale = 0;
  for (int round = 0; round < rounds && stale < 2; ++round) {
    const std::vector<int> size = regions::sizes(owner, n);
    std::int64_t cells = 0, detours = 0;
    for (int r = 0; r < n; ++r) {
      cells += size[r];
      detours += steps[r] - (size[r] - 1);
    }
    // Equal estimated lengths L: quota_r - 1 + detour_r = L, the quotas summing to the cells.
    std::vector<int> quota(static_cast<std::size_t>(n));
    std::vector<std::pair<std::int64_t, int>> rest;  // (-remainder, robot)
    std::int64_t given = 0;
    for (int r = 0; r < n; ++r) {
      const std::int64_t detour = steps[r] - (size[r] - 1);
      // quota_r = (cells + detours) / n - detour_r, in units of 1 / n.
      const std::int64_t scaled = cells + detours - n * detour;
      const std::int64_t q = scaled >= 0 ? scaled / n : -((-scaled + n - 1) / n);
      quota[r] = static_cast<int>(q);
      given += q;
      rest.push_back({-(scaled - q * n), r});
    }
    std::sort(rest.begin(), rest.end());
    for (std::int64_t k = 0; k < cells - given; ++k) ++quota[rest[k % n].second];
    for (int& q : quota) q = std::max(q, 1);
    std::vector<int> next = owner;
    regions::balance_quota(f4, next, quota, from_start);
    if (next == owner) break;
    std::vector<std::uint8_t> changed(static_cast<std::size_t>(n), 0);
    for (std::size_t k = 0; k < owner.size(); ++k) {
      if (owner[k] != next[k]) {
        changed[owner[k]] = 1;
        changed[next[k]] = 1;
      }
    }
    owner = std::move(next);
    for (int r = 0; r < n; ++r) {
      if (changed[r]) steps[r] = eval.steps(cells_of(owner, r), f4.starts[r]);
    }
    std::vector<std::int64_t> value = objective(steps);
    if (value < best_value) {
      best_value = std::move(value);
      best_owner = owner;
      best_steps = steps;
      stale = 0;
    } else {
      ++stale;
    }
  }
  owner = std::move(best_owner);
  steps = std::move(best_steps);
}

/// Step 4: local search on the route lengths. Besides improving moves it takes moves that keep
/// the objective (a plateau), a cell moved recently being tabu for kTabu iterations, so it can
/// cross to a better partition that no single move reaches; the best partition seen is kept.
void balance_routes(const Field& f4, std::vector<int>& owner, std::vector<std::int64_t>& steps,
                    const PlannerOptions& options, Evaluator& eval) {
  constexpr int kTabu = 12;
  const int n = f4.robots;
  std::vector<int> size = regions::sizes(owner, n);
  regions::CutCells cut(f4, n);
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) cells[r] = cells_of(owner, r);
  std::vector<std::int64_t> moved_at(owner.size(), -kTabu - 1);
  std::vector<int> best_owner = owner;
  std::vector<std::int64_t> best_steps = steps;
  std::vector<std::int64_t> best_ever = objective(steps);
  const std::int64_t eval0 = eval.evaluations, cells0 = eval.cells;
  auto spent = [&] {
    return eval.evaluations - eval0 >= options.max_evaluations ||
           eval.cells - cells0 >= options.max_route_cells;
  };
  int plateau = 0;
  std::vector<int> givers(static_cast<std::size_t>(n));
  for (std::int64_t iteration = 0; !spent() && plateau < options.plateau_moves; ++iteration) {
    const std::vector<std::int64_t> current = objective(steps);
    std::vector<std::int64_t> pick_objective;
    int pick_gap = 0;
    int pick_cell = -1, pick_from = -1, pick_to = -1;
    std::int64_t pick_from_steps = 0, pick_to_steps = 0;
    // The longest routes first, so a budget running out leaves the moves that matter most.
    for (int r = 0; r < n; ++r) givers[r] = r;
    std::stable_sort(givers.begin(), givers.end(),
                     [&](int x, int y) { return steps[x] > steps[y]; });
    for (int a : givers) {
      for (std::size_t ki = 0; ki < cells[a].size() && !spent(); ++ki) {
        const int k = cells[a][ki];
        if (k == f4.starts[a]) continue;
        int takers[4];
        int count = 0;
        for (int d = 0; d < 4; ++d) {
          const int to = move_target(f4, f4.target, k, d);
          if (to == kUnreached || owner[to] < 0 || owner[to] == a) continue;
          if (std::find(takers, takers + count, owner[to]) == takers + count) {
            takers[count++] = owner[to];
          }
        }
        if (count == 0) continue;
        if (!cut.removable(owner, a, f4.starts[a], cells[a], k)) continue;
        const bool tabu = iteration - moved_at[k] <= kTabu;
        std::vector<int> smaller;
        smaller.reserve(cells[a].size());
        for (int c : cells[a]) {
          if (c != k) smaller.push_back(c);
        }
        const std::int64_t from_steps = eval.steps(smaller, f4.starts[a]);
        for (int t = 0; t < count; ++t) {
          const int b = takers[t];
          std::vector<int> larger = cells[b];
          larger.insert(std::upper_bound(larger.begin(), larger.end(), k), k);
          const std::int64_t to_steps = eval.steps(larger, f4.starts[b]);
          std::vector<std::int64_t> trial = steps;
          trial[a] = from_steps;
          trial[b] = to_steps;
          std::vector<std::int64_t> value = objective(trial);
          // Tabu cells only for a new best; ties between moves: the larger size gap, then the
          // lower cell index (then the earlier taker).
          if (value > current || (tabu && !(value < best_ever))) continue;
          const int gap = size[a] - size[b];
          if (pick_cell >= 0) {
            if (value > pick_objective) continue;
            if (value == pick_objective &&
                (gap < pick_gap || (gap == pick_gap && k >= pick_cell))) {
              continue;
            }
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
    }
    if (pick_cell < 0) break;
    plateau = pick_objective < current ? 0 : plateau + 1;
    owner[pick_cell] = pick_to;
    cut.touch(pick_from);
    cut.touch(pick_to);
    moved_at[pick_cell] = iteration;
    --size[pick_from];
    ++size[pick_to];
    steps[pick_from] = pick_from_steps;
    steps[pick_to] = pick_to_steps;
    auto& from_cells = cells[pick_from];
    from_cells.erase(std::lower_bound(from_cells.begin(), from_cells.end(), pick_cell));
    auto& to_cells = cells[pick_to];
    to_cells.insert(std::upper_bound(to_cells.begin(), to_cells.end(), pick_cell), pick_cell);
    if (pick_objective < best_ever) {
      best_ever = pick_objective;
      best_owner = owner;
      best_steps = steps;
    }
  }
  owner = std::move(best_owner);
  steps = std::move(best_steps);
}

}  // namespace

std::int64_t route_cells(const Field& field, std::span<const int> cells, int start,
                         std::vector<int>& order, std::vector<int>* legs) {
  FIELDCOV_ASSERT(!cells.empty());
  routes::RegionGraph g(field, cells);
  FIELDCOV_ASSERT(g.local(start) >= 0);
  const routes::Route r = routes::best_route(g, g.local(start));
  order.clear();
  for (int u : r.order) order.push_back(g.cell(u));
  if (legs != nullptr) *legs = r.leg;
  return r.length();
}

Plan make_plan(const Field& field, const PlannerOptions& options) {
  const Field f4 = cardinal(field);
  const int n = field.robots;
  int targets = 0;
  for (std::uint8_t t : field.target) targets += t;
  const bool search = options.balance_routes && n >= 2;
  const std::vector<std::vector<int>> from_start = regions::start_distances(f4);
  // Step 2 balances cell counts: equal quotas (only their differences matter).
  const std::vector<int> equal(static_cast<std::size_t>(n), targets / std::max(n, 1));
  Plan plan;
  std::vector<std::int64_t> best_objective;
  Evaluator eval(field);
  // Three starting partitions; the best result (ties: the earlier) is kept.
  for (int start = 0; start < (search ? 3 : 1); ++start) {
    std::vector<int> owner = start == 0 ? regions::grow_weighted(f4, kWeightRounds)
                                        : regions::grow_balanced(f4, start - 1, from_start);
    regions::balance_quota(f4, owner, equal, from_start);
    std::vector<std::int64_t> steps(static_cast<std::size_t>(n), 0);
    for (int r = 0; r < n; ++r) {
      const std::vector<int> cells = cells_of(owner, r);
      steps[r] = route_cells(field, cells, field.starts[r], eval.order);
    }
    if (!search) {
      best_objective = objective(steps);
      plan.owner = std::move(owner);
      continue;
    }
    // Step 4 from the partition of step 2 and from that of step 3 (when it differs).
    std::vector<int> owner3 = owner;
    std::vector<std::int64_t> steps3 = steps;
    Evaluator spent(field);
    balance_estimates(f4, owner3, steps3, from_start, options.estimate_rounds, spent);
    for (int from = 0; from < 2; ++from) {
      if (from == 1 && owner3 == owner) break;
      std::vector<int> o = from == 0 ? owner : owner3;
      std::vector<std::int64_t> st = from == 0 ? steps : steps3;
      balance_routes(f4, o, st, options, spent);
      std::vector<std::int64_t> value = objective(st);
      if (plan.owner.empty() || value < best_objective) {
        best_objective = std::move(value);
        plan.owner = std::move(o);
      }
    }
    plan.evaluations += spent.evaluations;
    plan.route_cells += spent.cells;
  }
  plan.route.resize(static_cast<std::size_t>(n));
  plan.leg.resize(static_cast<std::size_t>(n));
  plan.route_steps.assign(static_cast<std::size_t>(n), 0);
  plan.region_size.assign(static_cast<std::size_t>(n), 0);
  for (int r = 0; r < n; ++r) {
    const std::vector<int> cells = cells_of(plan.owner, r);
    plan.region_size[r] = static_cast<int>(cells.size());
    plan.route_steps[r] = route_cells(field, cells, field.starts[r], plan.route[r], &plan.leg[r]);
  }
  return plan;
}

}  // namespace fieldcov::baselines
