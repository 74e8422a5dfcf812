#pragma once
// Region splitting for the planner: the target cells are split among the robots into regions
// that are 4-connected and contain their robot's start. All of it runs in time about linear in
// the cells (times a small factor) so it scales to 256 x 256 fields with 64 robots:
//   - Voronoi growth: a multi-source BFS (4-connected, over target cells) from all starts at
//     once; a cell joins the region of the cell that reached it (ties: robot order); and its
//     weighted form (each start at a distance of its own, tuned a few rounds towards equal
//     sizes, DARP-like), so the cell balancing after it has few cells to move.
//   - Balanced growth: the smallest region (ties: robot order) takes one unowned target cell
//     next to it at a time, the one nearest its start (variant 0) or the one whose distance from
//     its start exceeds the nearest other start's by the least (variant 1), ties by cell index;
//     a region with no unowned neighbour stops growing. (Per-region heaps of candidate cells.)
//   - Quota balancing: each region has a quota (a cell count; equal quotas split the cells
//     evenly); while two adjacent regions' excesses (size minus quota) differ by two or more, the
//     one with the larger excess gives the other a boundary cell (not its start, and only if it
//     stays connected): the one nearest the taker's start relative to its own start (ties: cell
//     index), the pairs with the largest difference first. Every move lowers the sum of squared
//     excesses, so this ends. Connectivity is decided by the regions' cut vertices (CutCells),
//     kept per region and refreshed only when a region changed.
#include <cstdint>
#include <span>
#include <vector>

#include "baselines/field.h"

namespace fieldcov::baselines::regions {

/// BFS distances (4-connected, over target cells) from each robot's start: [robot][cell].
std::vector<std::vector<int>> start_distances(const Field& f4);

/// Voronoi growth (see above); owner per map cell, -1 off the targets.
std::vector<int> grow_voronoi(const Field& f4);

/// Weighted Voronoi growth (DARP-like): Voronoi growth where each start begins at a distance of
/// its own (a bias), one multi-source Dijkstra per round; after each round the regions larger
/// than their share of the cells get a larger bias, by their excess over their boundary length,
/// halved. At most `rounds` rounds; the partition nearest equal sizes is returned.
std::vector<int> grow_weighted(const Field& f4, int rounds);

/// Balanced growth `variant` 0 or 1 (see above).
std::vector<int> grow_balanced(const Field& f4, int variant,
                               const std::vector<std::vector<int>>& from_start);

/// Region sizes of `owner`.
std::vector<int> sizes(const std::vector<int>& owner, int robots);

/// Quota balancing of `owner` (see above); `quota` has one entry per robot.
void balance_quota(const Field& f4, std::vector<int>& owner, std::span<const int> quota,
                   const std::vector<std::vector<int>>& from_start);

/// Which cells each region can give away and stay 4-connected: the cut vertices of each region
/// (Tarjan's algorithm from its start), computed when a region is first asked about after it
/// changed, so a test costs O(1) and a region's refresh O(its cells).
class CutCells {
 public:
  CutCells(const Field& f4, int robots);
  /// Region `r` changed (a cell left or joined it).
  void touch(int r) { m_fresh[r] = 0; }
  /// True when region `r` (whose cells are `cells`, holding `start`) without its cell `k`
  /// (not `start`) is still 4-connected.
  bool removable(const std::vector<int>& owner, int r, int start, std::span<const int> cells,
                 int k);

 private:
  void refresh(const std::vector<int>& owner, int r, int start, std::span<const int> cells);

  const Field* m_f4;
  std::vector<std::uint8_t> m_fresh;  // per region
  std::vector<std::uint8_t> m_cut;    // per map cell: a cut vertex of its region
  std::vector<int> m_disc, m_low, m_parent;
  std::vector<std::pair<int, int>> m_stack;
};

}  // namespace fieldcov::baselines::regions
