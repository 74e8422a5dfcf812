#pragma once
// The planner baseline: an offline plan with full knowledge of the field, the reference of what
// coordinated robots can do.
//
// Regions (baselines/regions.h). The target cells are split among the robots into regions that
// are 4-connected and contain their robot's start. Three starting partitions (step 1): weighted
// Voronoi growth (DARP-like: a multi-source Dijkstra from all starts, each start at a distance
// of its own, tuned for up to 40 rounds towards equal sizes) and two balanced growths (the
// smallest region takes the unowned neighbour cell nearest its start, or relatively farthest
// from the other starts). Each is then
//   2. balanced by cell counts: while two adjacent regions differ by two cells or more, the
//      larger gives the smaller one boundary cell (not its start, and only if it stays
//      connected): the one nearest the smaller region's start relative to its own start;
// and, when route balancing is on and there are two robots or more:
//   3. balanced by route-length estimates: a region's route is about its cell count plus a
//      detour (its route length minus cells minus one, from its current route); every region
//      gets the quota of cells that gives all regions the same estimated route length, step 2
//      runs with those quotas (excess over quota in place of size), the changed regions are
//      routed again, and this repeats (estimate_rounds at most, stopping after two rounds
//      without a new best), the best partition kept;
//   4. local search on the route lengths themselves: a move gives one boundary cell of a region
//      to an adjacent region (same conditions); all moves are evaluated by routing both regions
//      again, the regions with the longest routes first, and the best move by the route lengths
//      sorted in descending order, compared lexicographically (the longest route first, then the
//      next...), is applied (ties: the larger size gap, then the lower cell index). Moves that
//      keep the objective are taken too, a moved cell being tabu for a few iterations, so the
//      search can cross plateaus; it stops after plateau_moves such moves without a new best or
//      when the evaluation budget is spent (max_evaluations routes or max_route_cells cells
//      routed, whichever comes first), and keeps the best partition seen. Step 4 runs from the
//      partition of step 2 and from that of step 3, and the better result is kept.
// The best of the three starting partitions' results (ties: the earlier) is kept. No part of
// this is turned off by the field's size; only step 4's budget limits how far it searches.
// Routes (baselines/routes.h, baselines/stc.h). Each robot's region is visited in an order
// starting at its start cell, where the cost of going from one cell to the next is the shortest
// path inside the region. Five start orders: greedy (nearest unvisited cell by BFS; ties: the
// cell with the fewest unvisited region neighbours, Warnsdorff's rule, then one of four fixed
// scan orders) and spanning-tree coverage (a Hamiltonian cycle around a spanning tree of the
// region's full 2 x 2 blocks, the other cells added by cheapest insertion, cut at the start).
// Each is improved by 2-opt (reversing a stretch) and or-opt (moving a stretch of 1..3 cells
// elsewhere, either way round), restricted to moves that create an edge to one of a cell's 16
// nearest region cells and driven by don't-look bits, until no move improves; the shortest is
// kept (ties: the earlier). A route's length is the sum of its legs, an upper bound on the moves
// its robot makes.
// Execution. Each robot heads for the first cell of its route that is not covered yet, along a
// shortest path inside its region (or over all target cells when it has been pushed out of it,
// or another robot blocks the way), with the moves resolved by baselines::Mover as the frontier
// baseline's. Regions are disjoint, so robots on their own routes never meet. A robot whose
// route is done helps: it takes the uncovered cell it can reach in fewer steps than that cell's
// owner would by its route, with a margin (kHelpMargin), claimed so no two helpers take one
// cell; with no such cell it waits.
// Cost of the execution: the searches stop where their answer is settled (the helper's search
// also once no cell can be sooner than its owner's remaining route), the mover's distances come
// from a search from the goal that stops at the robot's cell and neighbours, and the per-cell
// state is one array for all robots (a cell's route and index in it) and cleared where set, as in
// the frontier baseline (frontier.h). The moves are exactly those of full-field searches.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "baselines/field.h"
#include "baselines/mover.h"
#include "baselines/plan.h"
#include "env/actions.h"

namespace fieldcov::baselines {

/// A unique_ptr that copies what it points at (so a policy holding one stays copyable).
template <class T>
class DeepPtr {
 public:
  DeepPtr() = default;
  DeepPtr(const DeepPtr& o) : m_p(o.m_p ? std::make_unique<T>(*o.m_p) : nullptr) {}
  DeepPtr& operator=(const DeepPtr& o) {
    if (this != &o) m_p = o.m_p ? std::make_unique<T>(*o.m_p) : nullptr;
    return *this;
  }
  DeepPtr(DeepPtr&&) noexcept = default;
  DeepPtr& operator=(DeepPtr&&) noexcept = default;
  ~DeepPtr() = default;
  void reset(std::unique_ptr<T> p = nullptr) { m_p = std::move(p); }
  T* get() const { return m_p.get(); }
  T* operator->() const { return m_p.get(); }
  explicit operator bool() const { return m_p != nullptr; }

 private:
  std::unique_ptr<T> m_p;
};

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
    read_view(world, state, field, view);
    begin(field, view);
  }
  /// One action per robot for the state's joint step.
  template <class World>
  void act(const World& world, const typename World::State& state, std::span<env::Action> out) {
    FIELDCOV_ASSERT(m_field.robots == world.robots());
    read_view(world, state, m_field, m_view);
    choose(m_view, out);
  }

  /// The world-free core of reset().
  void begin(const Field& field, const View& view);
  /// begin() with `plan` (made for `field`, e.g. by make_plan) instead of planning.
  void begin(const Field& field, const View& view, Plan plan);
  /// The world-free core of act().
  void choose(const View& view, std::span<env::Action> out);

  /// The plan of the current field.
  const Plan& plan() const { return m_plan; }
  /// Failures ([failures], env/realism.h): the plan the survivors follow since the last failure
  /// (made when a view first shows it: the target cells they can still reach, without the failed
  /// robots' cells, split among the survivors from where they stand), or nullptr before any.
  const Plan* survivors_plan() const { return m_replan ? &m_replan->plan() : nullptr; }
  /// Replans made in this episode (one per joint step at which new failures were seen).
  int replans() const { return m_replans; }

 private:
  /// Indexes m_plan: each cell's route and position, the routes' prefix lengths.
  void index_plan();
  /// Plans again for the robots that have not failed in `view` (see survivors_plan()).
  void replan(const View& view);
  /// Steps from `cell` to robot `robot`'s goal over the cells its search used this step.
  int far_distance(const View& view, int robot, int cell);

  /// The cells a robot's way to its goal may use.
  enum class Way : std::uint8_t {
    Region,   // its own region, other robots blocked
    Targets,  // all target cells, other robots blocked (its own cell open)
    All,      // all target cells
  };

  PlannerOptions m_options;
  Field m_field;
  bool m_planned = false;
  Plan m_plan;
  std::vector<int> m_route_of;                      // per map cell: robot whose route has it, or -1
  std::vector<int> m_position;                      // per map cell: its index in that route
  std::vector<std::vector<std::int64_t>> m_prefix;  // per robot: route length up to each index
  std::vector<std::vector<std::int64_t>> m_prefix_max;  // per robot: max of m_prefix up to there
  View m_view;
  Mover m_mover;
  std::vector<std::size_t> m_next;  // per robot: first route index not known to be covered
  std::vector<std::size_t> m_last;  // per robot: last route index not known to be covered
  std::vector<Intent> m_intents;
  std::vector<int> m_goals;
  std::vector<Way> m_way;
  // Per step; the per-cell arrays are cleared where they were set.
  std::vector<std::uint8_t> m_claimed;
  std::vector<int> m_claims;
  std::vector<int> m_occupied;  // per cell: robots standing on it
  LevelSearch m_search;         // from a helper: the cell it helps with
  LevelSearch m_back;           // from a goal: distances around its robot
  LevelSearch m_far;            // from robot m_far_robot's goal: what the mover asks farther out
  int m_far_robot = -1;
  // Failures: the survivors' own planner on the field without the failed robots' cells.
  int m_failed_seen = 0;  // failed robots when it was made
  int m_replans = 0;
  std::vector<int> m_survivors;  // its robot k is robot m_survivors[k]
  DeepPtr<PlannerPolicy> m_replan;
  View m_sub_view;
  std::vector<env::Action> m_sub_out;
};

}  // namespace fieldcov::baselines
