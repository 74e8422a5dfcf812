#include "baselines/stc.h"

#include <array>
#include <vector>

namespace fieldcov::baselines::routes {

namespace {

/// The region's 2 x 2 blocks for one alignment (ox, oy): block (bx, by) holds the cells with
/// columns 2 bx - ox + {0, 1} and rows 2 by - oy + {0, 1}.
struct Blocks {
  int ox = 0, oy = 0, bcols = 0, brows = 0;
  std::vector<std::array<int, 4>> cell;  // per block: local cell of TL, TR, BL, BR, or -1
  std::vector<std::uint8_t> full;

  int of(const RegionGraph& g, int u) const {
    return ((g.y(u) - g.box_y() + oy) >> 1) * bcols + ((g.x(u) - g.box_x() + ox) >> 1);
  }
};

Blocks make_blocks(const RegionGraph& g, int ox, int oy, int& in_full) {
  Blocks b;
  b.ox = ox;
  b.oy = oy;
  b.bcols = g.box_w() / 2 + 2;
  b.brows = g.box_h() / 2 + 2;
  b.cell.assign(static_cast<std::size_t>(b.bcols) * b.brows, {-1, -1, -1, -1});
  for (int u = 0; u < g.size(); ++u) {
    const int sub = ((g.y(u) - g.box_y() + oy) & 1) * 2 + ((g.x(u) - g.box_x() + ox) & 1);
    b.cell[b.of(g, u)][sub] = u;
  }
  b.full.assign(b.cell.size(), 0);
  in_full = 0;
  for (std::size_t k = 0; k < b.cell.size(); ++k) {
    const auto& c = b.cell[k];
    if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[3] >= 0) {
      b.full[k] = 1;
      in_full += 4;
    }
  }
  return b;
}

/// Links of a cycle under construction: two per cell.
struct Links {
  std::vector<std::array<int, 2>> l;
  void add(int u, int v) {
    (l[u][0] < 0 ? l[u][0] : l[u][1]) = v;
    (l[v][0] < 0 ? l[v][0] : l[v][1]) = u;
  }
  void drop(int u, int v) {
    (l[u][0] == v ? l[u][0] : l[u][1]) = -1;
    (l[v][0] == u ? l[v][0] : l[v][1]) = -1;
  }
};

constexpr int TL = 0, TR = 1, BL = 2, BR = 3;

}  // namespace

Route stc_route(RegionGraph& g, int start) {
  const int n = g.size();
  int best_full = -1;
  Blocks blocks;
  for (int a = 0; a < 4; ++a) {
    int in_full = 0;
    Blocks b = make_blocks(g, a & 1, a >> 1, in_full);
    if (in_full > best_full) {
      best_full = in_full;
      blocks = std::move(b);
    }
  }
  // The full block nearest the start (BFS over the region's cells).
  int root = -1;
  {
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(n), 0);
    std::vector<int> queue = {start};
    seen[start] = 1;
    for (std::size_t h = 0; h < queue.size() && root < 0; ++h) {
      const int c = queue[h];
      if (blocks.full[blocks.of(g, c)]) {
        root = blocks.of(g, c);
        break;
      }
      for (int a = 0; a < g.actions(); ++a) {
        const int w = g.adj(c, a);
        if (w >= 0 && !seen[w]) {
          seen[w] = 1;
          queue.push_back(w);
        }
      }
    }
  }
  std::vector<int> nx(static_cast<std::size_t>(n), -1), pv(static_cast<std::size_t>(n), -1);
  std::vector<int> elen(static_cast<std::size_t>(n), 0);  // moves from u to nx[u]
  std::vector<std::uint8_t> in_cycle(static_cast<std::size_t>(n), 0);
  std::int64_t total = 0;
  if (root >= 0) {
    // BFS spanning tree over the full blocks, and the cycle around it.
    Links links;
    links.l.assign(static_cast<std::size_t>(n), {-1, -1});
    std::vector<std::uint8_t> seen(blocks.cell.size(), 0);
    std::vector<int> queue = {root};
    seen[root] = 1;
    auto square = [&](int b) {
      const auto& c = blocks.cell[b];
      links.add(c[TL], c[TR]);
      links.add(c[TR], c[BR]);
      links.add(c[BR], c[BL]);
      links.add(c[BL], c[TL]);
    };
    square(root);
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const int b = queue[h];
      const int bx = b % blocks.bcols, by = b / blocks.bcols;
      const int nbs[4][2] = {{bx - 1, by}, {bx, by - 1}, {bx + 1, by}, {bx, by + 1}};
      for (int d = 0; d < 4; ++d) {
        const int cx = nbs[d][0], cy = nbs[d][1];
        if (cx < 0 || cy < 0 || cx >= blocks.bcols || cy >= blocks.brows) continue;
        const int nb = cy * blocks.bcols + cx;
        if (!blocks.full[nb] || seen[nb]) continue;
        seen[nb] = 1;
        queue.push_back(nb);
        square(nb);
        const auto& A = blocks.cell[b];
        const auto& B = blocks.cell[nb];
        // The facing sides are replaced by two edges across.
        auto join_h = [&](const std::array<int, 4>& L, const std::array<int, 4>& R) {
          links.drop(L[TR], L[BR]);
          links.drop(R[TL], R[BL]);
          links.add(L[TR], R[TL]);
          links.add(L[BR], R[BL]);
        };
        auto join_v = [&](const std::array<int, 4>& T, const std::array<int, 4>& D) {
          links.drop(T[BL], T[BR]);
          links.drop(D[TL], D[TR]);
          links.add(T[BL], D[TL]);
          links.add(T[BR], D[TR]);
        };
        if (d == 0) join_h(B, A);
        if (d == 2) join_h(A, B);
        if (d == 1) join_v(B, A);
        if (d == 3) join_v(A, B);
      }
    }
    const int first = blocks.cell[root][TL];
    int prev = links.l[first][1], cur = first;
    do {
      const int next = links.l[cur][0] != prev ? links.l[cur][0] : links.l[cur][1];
      nx[cur] = next;
      pv[next] = cur;
      elen[cur] = 1;
      in_cycle[cur] = 1;
      ++total;
      prev = cur;
      cur = next;
    } while (cur != first);
  } else {
    nx[start] = pv[start] = start;
    in_cycle[start] = 1;
  }
  // The other cells by cheapest insertion, nearest the cycle first.
  {
    std::vector<int> queue;
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(n), 0);
    for (int u = 0; u < n; ++u) {
      if (in_cycle[u]) {
        queue.push_back(u);
        seen[u] = 1;
      }
    }
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const int c = queue[h];
      for (int a = 0; a < g.actions(); ++a) {
        const int w = g.adj(c, a);
        if (w >= 0 && !seen[w]) {
          seen[w] = 1;
          queue.push_back(w);
        }
      }
    }
    for (int v : queue) {
      if (in_cycle[v]) continue;
      int best_cost = kFarRoute, best_after = -1, best_in = 0, best_out = 0;
      const std::span<const int> nb = g.neighbours(v);
      const std::span<const int> nd = g.neighbour_dist(v);
      for (std::size_t t = 0; t < nb.size(); ++t) {
        const int c = nb[t];
        if (!in_cycle[c]) continue;
        if (nd[t] >= best_cost) break;  // farther cycle cells rarely do better (a heuristic)
        for (int side = 0; side < 2; ++side) {
          const int p = side == 0 ? c : pv[c];
          const int q = nx[p];
          const int dpv = p == c ? nd[t] : g.dist(p, v, kFarRoute);
          const int limit = best_cost == kFarRoute ? kFarRoute : best_cost - dpv + elen[p];
          const int dvq = q == c ? nd[t] : g.dist(v, q, limit);
          if (dvq >= limit) continue;
          const int cost = dpv + dvq - elen[p];
          if (cost < best_cost) {
            best_cost = cost;
            best_after = p;
            best_in = dpv;
            best_out = dvq;
          }
        }
      }
      FIELDCOV_ASSERT(best_after >= 0);
      const int p = best_after, q = nx[p];
      nx[p] = v;
      pv[v] = p;
      nx[v] = q;
      pv[q] = v;
      elen[p] = best_in;
      elen[v] = best_out;
      in_cycle[v] = 1;
      total += best_cost;
    }
  }
  // Cut next to the start, at its longer edge.
  Route r;
  r.order.reserve(static_cast<std::size_t>(n));
  r.leg.reserve(static_cast<std::size_t>(n));
  r.order.push_back(start);
  r.leg.push_back(0);
  if (elen[pv[start]] >= elen[start]) {
    for (int u = nx[start]; u != start; u = nx[u]) {
      r.order.push_back(u);
      r.leg.push_back(elen[pv[u]]);
    }
  } else {
    for (int u = pv[start]; u != start; u = pv[u]) {
      r.order.push_back(u);
      r.leg.push_back(elen[u]);
    }
  }
  return r;
}

}  // namespace fieldcov::baselines::routes
