#include "baselines/routes.h"

#include <algorithm>
#include <cstdlib>
#include <deque>

#include "baselines/stc.h"

namespace fieldcov::baselines::routes {

RegionGraph::RegionGraph(const Field& field, std::span<const int> cells)
    : m_field(&field), m_n(static_cast<int>(cells.size())), m_actions(field.actions) {
  m_cell.assign(cells.begin(), cells.end());
  m_x.resize(static_cast<std::size_t>(m_n));
  m_y.resize(static_cast<std::size_t>(m_n));
  m_x0 = field.cols;
  m_y0 = field.rows;
  int x1 = 0, y1 = 0;
  for (int k = 0; k < m_n; ++k) {
    m_x[k] = cells[k] % field.cols;
    m_y[k] = cells[k] / field.cols;
    m_x0 = std::min(m_x0, m_x[k]);
    m_y0 = std::min(m_y0, m_y[k]);
    x1 = std::max(x1, m_x[k]);
    y1 = std::max(y1, m_y[k]);
  }
  // Local ids over the region's bounding box; the move test reads a map-sized mask, kept per
  // thread and cleared again, so no map-sized allocation per region.
  m_bw = x1 - m_x0 + 1;
  m_bh = y1 - m_y0 + 1;
  m_local.assign(static_cast<std::size_t>(m_bw) * m_bh, -1);
  thread_local std::vector<std::uint8_t> mask;
  if (mask.size() != field.free.size()) mask.assign(field.free.size(), 0);
  for (int k = 0; k < m_n; ++k) {
    m_local[static_cast<std::size_t>(m_y[k] - m_y0) * m_bw + (m_x[k] - m_x0)] = k;
    mask[cells[k]] = 1;
  }
  m_adj.assign(static_cast<std::size_t>(m_n) * m_actions, -1);
  for (int k = 0; k < m_n; ++k) {
    for (int a = 0; a < m_actions; ++a) {
      const int to = move_target(field, mask, cells[k], a);
      if (to != kUnreached) m_adj[static_cast<std::size_t>(k) * m_actions + a] = local(to);
    }
  }
  for (int k = 0; k < m_n; ++k) mask[cells[k]] = 0;
  m_stamp.assign(static_cast<std::size_t>(m_n), 0);
  m_bd.assign(static_cast<std::size_t>(m_n), 0);
  m_queue.reserve(static_cast<std::size_t>(m_n));
  // Neighbour lists: the first kNeighbours cells of a BFS from each cell (BFS order, so nearest
  // first and ties in action order).
  m_nb.assign(static_cast<std::size_t>(m_n) * kNeighbours, -1);
  m_nbd.assign(static_cast<std::size_t>(m_n) * kNeighbours, 0);
  m_nbc.assign(static_cast<std::size_t>(m_n), 0);
  m_low.assign(static_cast<std::size_t>(m_n), kFarRoute);
  for (int u = 0; u < m_n; ++u) {
    ++m_cur;
    m_queue.clear();
    m_queue.push_back(u);
    m_stamp[u] = m_cur;
    m_bd[u] = 0;
    int count = 0;
    int* nb = m_nb.data() + static_cast<std::size_t>(u) * kNeighbours;
    int* nbd = m_nbd.data() + static_cast<std::size_t>(u) * kNeighbours;
    for (std::size_t h = 0; h < m_queue.size() && count < kNeighbours; ++h) {
      const int c = m_queue[h];
      for (int a = 0; a < m_actions && count < kNeighbours; ++a) {
        const int w = m_adj[static_cast<std::size_t>(c) * m_actions + a];
        if (w < 0 || m_stamp[w] == m_cur) continue;
        m_stamp[w] = m_cur;
        m_bd[w] = m_bd[c] + 1;
        m_queue.push_back(w);
        nb[count] = w;
        nbd[count] = m_bd[w];
        ++count;
      }
    }
    m_nbc[u] = count;
    // All cells nearer than the last listed one are listed, so one not listed is at least as far.
    if (count == kNeighbours) m_low[u] = nbd[count - 1];
  }
}

int RegionGraph::heuristic(int u, int v) const {
  const int dx = std::abs(m_x[u] - m_x[v]), dy = std::abs(m_y[u] - m_y[v]);
  return m_actions == 8 ? std::max(dx, dy) : dx + dy;
}

int RegionGraph::bounded_search(int u, int v, int limit) {
  // A* with the grid distance as the (consistent) heuristic, buckets by f = g + h; cells whose
  // f reaches the limit are not expanded.
  ++m_cur;
  const int h0 = heuristic(u, v);
  if (h0 >= limit) return limit;
  const int width = limit - h0;  // f ranges over h0 .. limit - 1
  if (static_cast<int>(m_buckets.size()) < width) m_buckets.resize(static_cast<std::size_t>(width));
  for (int b = 0; b < width; ++b) m_buckets[b].clear();
  m_stamp[u] = m_cur;
  m_bd[u] = 0;
  m_buckets[0].push_back(u);
  for (int b = 0; b < width; ++b) {
    for (std::size_t h = 0; h < m_buckets[b].size(); ++h) {
      const int c = m_buckets[b][h];
      if (c == v) return m_bd[c];
      if (m_bd[c] + heuristic(c, v) != h0 + b) continue;  // a stale entry
      for (int a = 0; a < m_actions; ++a) {
        const int w = m_adj[static_cast<std::size_t>(c) * m_actions + a];
        if (w < 0) continue;
        const int g = m_bd[c] + 1;
        if (m_stamp[w] == m_cur && m_bd[w] <= g) continue;
        const int f = g + heuristic(w, v);
        if (f >= limit) continue;
        m_stamp[w] = m_cur;
        m_bd[w] = g;
        m_buckets[f - h0].push_back(w);
      }
    }
  }
  return limit;
}

int RegionGraph::dist(int u, int v, int limit) {
  if (u == v) return 0;
  if (limit <= 0) return limit;
  const std::size_t bu = static_cast<std::size_t>(u) * kNeighbours;
  for (int i = 0; i < m_nbc[u]; ++i) {
    if (m_nb[bu + i] == v) return std::min(m_nbd[bu + i], limit);
  }
  const std::size_t bv = static_cast<std::size_t>(v) * kNeighbours;
  for (int i = 0; i < m_nbc[v]; ++i) {
    if (m_nb[bv + i] == u) return std::min(m_nbd[bv + i], limit);
  }
  limit = std::min(limit, m_n);  // no distance inside the region reaches n
  const int low = std::max({heuristic(u, v), m_low[u], m_low[v]});
  if (low >= limit) return limit;
  return bounded_search(u, v, limit);
}

std::int64_t Route::length() const {
  std::int64_t sum = 0;
  for (int l : leg) sum += l;
  return sum;
}

namespace {

/// The improvement state: a route with the position of each cell and the don't-look queue.
class Improver {
 public:
  Improver(RegionGraph& g, Route& r) : m_g(g), m_o(r.order), m_leg(r.leg) {
    m_m = static_cast<int>(m_o.size());
    m_pos.assign(static_cast<std::size_t>(g.size()), -1);
    for (int k = 0; k < m_m; ++k) m_pos[m_o[k]] = k;
    m_in.assign(static_cast<std::size_t>(g.size()), 0);
    for (int u : m_o) push(u);
  }

  void run() {
    while (!m_queue.empty()) {
      const int u = m_queue.front();
      m_queue.pop_front();
      m_in[u] = 0;
      if (two_opt(u) || or_opt(u)) push(u);
    }
  }

 private:
  void push(int u) {
    if (u >= 0 && !m_in[u]) {
      m_in[u] = 1;
      m_queue.push_back(u);
    }
  }

  /// Reverses o[i..j]; the new legs at i and j + 1 are given.
  void reverse(int i, int j, int leg_i, int leg_j1) {
    std::reverse(m_o.begin() + i, m_o.begin() + j + 1);
    std::reverse(m_leg.begin() + i + 1, m_leg.begin() + j + 1);
    m_leg[i] = leg_i;
    if (j + 1 < m_m) m_leg[j + 1] = leg_j1;
    for (int k = i; k <= j; ++k) m_pos[m_o[k]] = k;
    push(m_o[i - 1]);
    push(m_o[i]);
    push(m_o[j]);
    if (j + 1 < m_m) push(m_o[j + 1]);
  }

  bool two_opt(int u) {
    const int p = m_pos[u];
    const int lp = p > 0 ? m_leg[p] : 0;
    const int ls = p + 1 < m_m ? m_leg[p + 1] : 0;
    const int longest = std::max(lp, ls);
    const std::span<const int> nb = m_g.neighbours(u);
    const std::span<const int> nd = m_g.neighbour_dist(u);
    for (std::size_t t = 0; t < nb.size(); ++t) {
      const int duc = nd[t];
      if (duc >= longest) break;
      const int c = nb[t];
      const int q = m_pos[c];
      int px, py;
      if (q > p + 1) {
        px = p;
        py = q;
      } else if (q < p - 1) {
        px = q;
        py = p;
      } else {
        continue;
      }
      // A: reverse o[px+1..py], new edges (x, y) and (o[px+1], o[py+1]); it removes the edge
      // after u.
      if (duc < ls) {
        const int i = px + 1, j = py;
        const int removed = m_leg[i] + (j + 1 < m_m ? m_leg[j + 1] : 0);
        const int other = j + 1 < m_m ? m_g.dist(m_o[i], m_o[j + 1], removed - duc) : 0;
        if (duc + other < removed) {
          reverse(i, j, duc, other);
          return true;
        }
      }
      // B: reverse o[px..py-1], new edges (o[px-1], o[py-1]) and (x, y); it removes the edge
      // before u.
      if (duc < lp && px >= 1) {
        const int i = px, j = py - 1;
        const int removed = m_leg[i] + m_leg[j + 1];
        const int other = m_g.dist(m_o[i - 1], m_o[j], removed - duc);
        if (duc + other < removed) {
          reverse(i, j, other, duc);
          return true;
        }
      }
    }
    return false;
  }

  /// Moves o[i..e] to between o[P] and o[P+1] (after the end when P is last), reversed or not;
  /// the new legs: p_x (o[P] to the stretch), y_q (the stretch to o[P+1]), gap (o[i-1] to
  /// o[e+1]).
  void move(int i, int e, int P, bool rev, int p_x, int y_q, int gap) {
    const int len = e - i + 1;
    std::vector<int>& so = m_tmp_o;
    std::vector<int>& sl = m_tmp_l;  // internal legs of the stretch as placed
    so.assign(m_o.begin() + i, m_o.begin() + e + 1);
    sl.assign(m_leg.begin() + i + 1, m_leg.begin() + e + 1);
    if (rev) {
      std::reverse(so.begin(), so.end());
      std::reverse(sl.begin(), sl.end());
    }
    const int prev = m_o[i - 1];
    const int after = e + 1 < m_m ? m_o[e + 1] : -1;
    const int pc = m_o[P];
    const int qc = P + 1 < m_m ? m_o[P + 1] : -1;
    int lo, hi;
    if (P < i) {
      lo = P + 1;
      hi = e;
      // New o[lo..hi]: stretch, then old o[P+1..i-1].
      std::vector<int> mid(m_o.begin() + P + 1, m_o.begin() + i);
      std::vector<int> midl(m_leg.begin() + P + 2, m_leg.begin() + i);
      int k = lo;
      for (int s = 0; s < len; ++s, ++k) {
        m_o[k] = so[s];
        m_leg[k] = s == 0 ? p_x : sl[s - 1];
      }
      for (std::size_t s = 0; s < mid.size(); ++s, ++k) {
        m_o[k] = mid[s];
        m_leg[k] = s == 0 ? y_q : midl[s - 1];
      }
      if (e + 1 < m_m) m_leg[e + 1] = gap;
    } else {
      lo = i;
      hi = P;
      // New o[lo..hi]: old o[e+1..P], then the stretch.
      std::vector<int> mid(m_o.begin() + e + 1, m_o.begin() + P + 1);
      std::vector<int> midl(m_leg.begin() + e + 2, m_leg.begin() + P + 1);
      int k = lo;
      for (std::size_t s = 0; s < mid.size(); ++s, ++k) {
        m_o[k] = mid[s];
        m_leg[k] = s == 0 ? gap : midl[s - 1];
      }
      for (int s = 0; s < len; ++s, ++k) {
        m_o[k] = so[s];
        m_leg[k] = s == 0 ? p_x : sl[s - 1];
      }
      if (P + 1 < m_m) m_leg[P + 1] = y_q;
    }
    for (int k = lo; k <= hi; ++k) m_pos[m_o[k]] = k;
    push(prev);
    push(after);
    push(pc);
    push(qc);
    push(so.front());
    push(so.back());
  }

  bool or_opt(int u) {
    const int p = m_pos[u];
    for (int len = 1; len <= 3; ++len) {
      for (int side = 0; side < (len == 1 ? 1 : 2); ++side) {
        const int i = side == 0 ? p : p - len + 1;
        const int e = i + len - 1;
        if (i < 1 || e >= m_m) continue;
        const bool has_after = e + 1 < m_m;
        int gap = 0;
        int gain = m_leg[i];
        if (has_after) {
          gap = m_g.dist(m_o[i - 1], m_o[e + 1], m_leg[i] + m_leg[e + 1]);
          gain += m_leg[e + 1] - gap;
        }
        if (gain <= 0) continue;
        const int ends[2] = {m_o[i], m_o[e]};
        for (int end = 0; end < (len == 1 ? 1 : 2); ++end) {
          const int x0 = ends[end];
          const int other_end = ends[1 - end];
          const std::span<const int> nb = m_g.neighbours(x0);
          const std::span<const int> nd = m_g.neighbour_dist(x0);
          for (std::size_t t = 0; t < nb.size(); ++t) {
            const int dc = nd[t];
            if (dc >= gain) break;
            const int c = nb[t];
            const int pc = m_pos[c];
            if (pc >= i && pc <= e) continue;
            // After c: o[P] = c next to x0, the other end next to o[P+1].
            {
              const int P = pc;
              if (!(P >= i - 1 && P <= e)) {
                int cost = dc;
                int y_q = 0;
                if (P + 1 < m_m) {
                  const int lpq = m_leg[P + 1];
                  y_q = m_g.dist(other_end, m_o[P + 1], gain - dc + lpq);
                  cost += y_q - lpq;
                }
                if (cost < gain) {
                  move(i, e, P, x0 != m_o[i], dc, y_q, gap);
                  return true;
                }
              }
            }
            // Before c: o[P+1] = c next to x0, the other end next to o[P].
            if (pc >= 1) {
              const int P = pc - 1;
              if (!(P >= i - 1 && P <= e)) {
                const int lpq = m_leg[P + 1];
                const int p_x = m_g.dist(m_o[P], other_end, gain - dc + lpq);
                const int cost = p_x + dc - lpq;
                if (cost < gain) {
                  move(i, e, P, other_end != m_o[i], p_x, dc, gap);
                  return true;
                }
              }
            }
          }
        }
      }
    }
    return false;
  }

  RegionGraph& m_g;
  std::vector<int>& m_o;
  std::vector<int>& m_leg;
  int m_m = 0;
  std::vector<int> m_pos;
  std::vector<std::uint8_t> m_in;
  std::deque<int> m_queue;
  std::vector<int> m_tmp_o, m_tmp_l;
};

}  // namespace

void improve(RegionGraph& g, Route& route) {
  if (route.order.size() < 3) return;
  Improver(g, route).run();
}

Route greedy(RegionGraph& g, int start, int variant) {
  const int n = g.size();
  const Field& f = g.field();
  Route r;
  r.order.reserve(static_cast<std::size_t>(n));
  r.leg.reserve(static_cast<std::size_t>(n));
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(n), 0);
  auto open_neighbours = [&](int u) {
    int count = 0;
    for (int a = 0; a < 4; ++a) {
      const int w = g.adj(u, a);
      if (w >= 0 && !visited[w]) ++count;
    }
    return count;
  };
  auto scan_key = [&](int u) {
    const int cell = g.cell(u);
    const int col = cell % f.cols, row = cell / f.cols;
    switch (variant) {
      case 0:
        return cell;
      case 1:
        return -cell;
      case 2:
        return col * f.rows + row;
      default:
        return -(col * f.rows + row);
    }
  };
  std::vector<int> stamp(static_cast<std::size_t>(n), -1);
  std::vector<int> frontier, next;
  int cur = start;
  visited[cur] = 1;
  r.order.push_back(cur);
  r.leg.push_back(0);
  for (int step = 1; step < n; ++step) {
    frontier.assign(1, cur);
    stamp[cur] = step;
    int best = -1, best_rank = 0, best_key = 0;
    int level = 0;
    while (best < 0) {
      FIELDCOV_ASSERT(!frontier.empty());
      ++level;
      next.clear();
      for (int c : frontier) {
        for (int a = 0; a < g.actions(); ++a) {
          const int w = g.adj(c, a);
          if (w < 0 || stamp[w] == step) continue;
          stamp[w] = step;
          next.push_back(w);
          if (visited[w]) continue;
          const int rank = open_neighbours(w);
          const int key = scan_key(w);
          if (best < 0 || rank < best_rank || (rank == best_rank && key < best_key)) {
            best = w;
            best_rank = rank;
            best_key = key;
          }
        }
      }
      frontier.swap(next);
    }
    visited[best] = 1;
    r.order.push_back(best);
    r.leg.push_back(level);
    cur = best;
  }
  return r;
}

Route best_route(RegionGraph& g, int start) {
  Route best;
  std::int64_t best_length = -1;
  for (int variant = 0; variant < 5; ++variant) {
    Route r = variant < 4 ? greedy(g, start, variant) : stc_route(g, start);
    improve(g, r);
    const std::int64_t length = r.length();
    if (best_length < 0 || length < best_length) {
      best_length = length;
      best = std::move(r);
    }
  }
  return best;
}

}  // namespace fieldcov::baselines::routes
