#pragma once
// The planner's offline plan: regions and routes (see baselines/planner.h for the whole planner:
// how the regions are split, how routes are built, and how the plan is executed).
#include <cstdint>
#include <span>
#include <vector>

#include "baselines/field.h"

namespace fieldcov::baselines {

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
};

/// Splits the field's target cells among its robots and routes each region (see above).
Plan make_plan(const Field& field, const PlannerOptions& options = {});

/// The greedy + 2-opt + or-opt route through `cells` (a connected set containing `start`),
/// start first; returns its length. `legs`, when given, gets the moves of each leg (0 first).
std::int64_t route_cells(const Field& field, std::span<const int> cells, int start,
                         std::vector<int>& order, std::vector<int>* legs = nullptr);

}  // namespace fieldcov::baselines
