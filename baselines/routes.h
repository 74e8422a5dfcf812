#pragma once
// Routes through one region, built without a distance matrix so that they scale to regions of
// thousands of cells:
//   - the region as a local graph (its cells, their moves inside the region) with, per cell, a
//     list of its kNeighbours nearest region cells (truncated BFS), so a pass of route
//     improvement costs O(n k) rather than O(n^2); a distance not in the lists is found by an A*
//     search bounded by the largest value that can still improve a move;
//   - starting orders: greedy (nearest unvisited cell by BFS; ties: fewest unvisited cardinal
//     neighbours, Warnsdorff's rule, then one of four fixed scan orders) and spanning-tree
//     coverage (baselines/stc.h: a Hamiltonian cycle around a spanning tree of the region's full
//     2 x 2 blocks, the other cells added by cheapest insertion, cut at the start cell);
//   - improvement of each by 2-opt (reversing a stretch) and or-opt (moving a stretch of 1..3
//     cells elsewhere, either way round), both restricted to moves that create an edge to one of
//     a cell's listed neighbours, driven by don't-look bits (a queue of cells whose edges changed)
//     until no move improves;
//   - the shortest result is kept (ties: the earlier start order).
#include <cstdint>
#include <span>
#include <vector>

#include "baselines/field.h"

namespace fieldcov::baselines::routes {

/// Cells in each neighbour list.
inline constexpr int kNeighbours = 16;
/// A distance no search reached.
inline constexpr int kFarRoute = 1 << 29;

/// A region as a local graph: local cell ids 0..n-1 (in the order the cells were given), moves
/// between region cells only (the field's move set, so diagonals when it has them).
class RegionGraph {
 public:
  RegionGraph(const Field& field, std::span<const int> cells);

  int size() const { return m_n; }
  int cell(int local) const { return m_cell[local]; }
  /// Local id of a map cell, or -1 when it is not in the region.
  int local(int map_cell) const {
    const int x = map_cell % m_field->cols - m_x0, y = map_cell / m_field->cols - m_y0;
    if (x < 0 || y < 0 || x >= m_bw || y >= m_bh) return -1;
    return m_local[static_cast<std::size_t>(y) * m_bw + x];
  }
  /// Neighbour `a` (action order) of local cell `u`, or -1.
  int adj(int u, int a) const { return m_adj[u * m_actions + a]; }
  int actions() const { return m_actions; }
  int x(int u) const { return m_x[u]; }
  int y(int u) const { return m_y[u]; }
  const Field& field() const { return *m_field; }
  /// The region's bounding box: first column and row, width, height.
  int box_x() const { return m_x0; }
  int box_y() const { return m_y0; }
  int box_w() const { return m_bw; }
  int box_h() const { return m_bh; }

  /// The listed neighbours of `u`, nearest first, and their distances.
  std::span<const int> neighbours(int u) const {
    return {m_nb.data() + static_cast<std::size_t>(u) * kNeighbours,
            static_cast<std::size_t>(m_nbc[u])};
  }
  std::span<const int> neighbour_dist(int u) const {
    return {m_nbd.data() + static_cast<std::size_t>(u) * kNeighbours,
            static_cast<std::size_t>(m_nbc[u])};
  }
  /// min(distance from u to v inside the region, limit).
  int dist(int u, int v, int limit);

 private:
  int heuristic(int u, int v) const;
  int bounded_search(int u, int v, int limit);

  const Field* m_field;
  int m_n = 0;
  int m_actions = 4;
  int m_x0 = 0, m_y0 = 0, m_bw = 0, m_bh = 0;  // bounding box of the region
  std::vector<std::vector<int>> m_buckets;
  std::vector<int> m_cell, m_local, m_adj, m_x, m_y;
  std::vector<int> m_nb, m_nbd, m_nbc, m_low;
  std::vector<int> m_stamp, m_bd, m_queue;
  int m_cur = 0;
};

/// A route being improved: local ids in visiting order, each leg's moves (leg[0] = 0).
struct Route {
  std::vector<int> order;
  std::vector<int> leg;
  std::int64_t length() const;
};

/// 2-opt and or-opt with neighbour lists and don't-look bits until no move improves; the first
/// element stays first.
void improve(RegionGraph& g, Route& route);

/// The greedy start order `variant` (0..3: the scan order of the last tie-break).
Route greedy(RegionGraph& g, int start, int variant);

/// The best route through the region (see the top of this file), start first.
Route best_route(RegionGraph& g, int start);

}  // namespace fieldcov::baselines::routes
