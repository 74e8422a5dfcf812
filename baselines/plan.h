#pragma once
// The planner's offline plan: regions and routes, built in time about linear in the target cells
// (times small factors), so it runs on 256 x 256 fields with 64 robots; no part of it is turned
// off by the field's size, only the evaluation budget of step 4 limits how far it searches.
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
//      routed, whichever comes first; a move half evaluated when it runs out is decided on what
//      was evaluated), and keeps the best partition seen. Step 4 runs from the partition of
//      step 2 and from that of step 3, and the better result is kept.
// The best of the three starting partitions' results (ties: the earlier) is kept.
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
#include <cstdint>
#include <span>
#include <vector>

#include "baselines/field.h"

namespace fieldcov::baselines {

/// How the plan is made.
struct PlannerOptions {
  bool balance_routes = true;             ///< steps 3 and 4 (route balancing)
  std::int64_t max_evaluations = 20000;   ///< step 4's budget: routes per search
  std::int64_t max_route_cells = 200000;  ///< step 4's budget: cells routed per search
  int estimate_rounds = 8;                ///< step 3's rounds at most
  int plateau_moves = 40;  ///< step 4 stops after this many moves in a row without a new best
  bool help = true;        ///< robots done with their route help the others
};
/// A helper takes a cell only when it is this many steps sooner than its owner.
inline constexpr int kHelpMargin = 2;

/// The offline plan.
struct Plan {
  std::vector<int> owner;                 ///< per map cell: robot whose region it is, or -1
  std::vector<std::vector<int>> route;    ///< per robot: its region's cells in visiting order
  std::vector<std::vector<int>> leg;      ///< per robot: moves from route[k-1] to route[k]
  std::vector<std::int64_t> route_steps;  ///< per robot: length of its route (moves)
  std::vector<int> region_size;           ///< per robot: cells in its region
  std::int64_t evaluations = 0;           ///< route evaluations spent on route balancing
  std::int64_t route_cells = 0;           ///< cells routed by those evaluations
};

/// Splits the field's target cells among its robots and routes each region (see above).
Plan make_plan(const Field& field, const PlannerOptions& options = {});

/// The best route through `cells` (a connected set containing `start`; see Routes above), start
/// first; returns its length. `legs`, when given, gets the moves of each leg (0 first).
std::int64_t route_cells(const Field& field, std::span<const int> cells, int start,
                         std::vector<int>& order, std::vector<int>* legs = nullptr);

}  // namespace fieldcov::baselines
