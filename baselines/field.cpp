#include "baselines/field.h"

#include <algorithm>

namespace fieldcov::baselines {

Field make_field(const discretizer::GridMap& map, const std::vector<std::uint8_t>& target,
                 const std::vector<core::Cell>& starts, int robots, int delta, int actions,
                 bool sequential) {
  Field f;
  f.cols = map.cols;
  f.rows = map.rows;
  f.free.resize(map.cells.size());
  for (std::size_t k = 0; k < map.cells.size(); ++k) {
    f.free[k] = map.cells[k] == discretizer::CellClass::Free ? 1 : 0;
  }
  f.target = target;
  FIELDCOV_ASSERT(f.target.size() == f.free.size());
  FIELDCOV_ASSERT(static_cast<int>(starts.size()) >= robots);
  for (int i = 0; i < robots; ++i) f.starts.push_back(f.index(starts[i]));
  f.robots = robots;
  f.delta = delta;
  f.actions = actions;
  f.sequential = sequential;
  return f;
}

int move_target(const Field& field, std::span<const std::uint8_t> passable, int from, int a) {
  const int col = from % field.cols;
  const int row = from / field.cols;
  const int dc = env::kActionDCol[a];
  const int dr = env::kActionDRow[a];
  const int c = col + dc;
  const int r = row + dr;
  if (c < 0 || r < 0 || c >= field.cols || r >= field.rows) return kUnreached;
  const int to = r * field.cols + c;
  if (!passable[to]) return kUnreached;
  if (dc != 0 && dr != 0) {
    // Both cells beside the corner lie inside the map, since the target cell does.
    if (!passable[row * field.cols + c] || !passable[r * field.cols + col]) return kUnreached;
  }
  return to;
}

env::Action action_between(const Field& field, int from, int to) {
  const int dc = to % field.cols - from % field.cols;
  const int dr = to / field.cols - from / field.cols;
  for (int a = 0; a < env::kMaxActions; ++a) {
    if (env::kActionDCol[a] == dc && env::kActionDRow[a] == dr) return static_cast<env::Action>(a);
  }
  FIELDCOV_ASSERT(false);
  return env::Action::Left;
}

void bfs(const Field& field, std::span<const std::uint8_t> passable, std::span<const int> sources,
         std::vector<int>& dist, std::vector<int>* order) {
  dist.assign(passable.size(), kUnreached);
  std::vector<int> local;
  std::vector<int>& queue = order != nullptr ? *order : local;
  queue.clear();
  for (int s : sources) {
    if (dist[s] != kUnreached) continue;
    dist[s] = 0;
    queue.push_back(s);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int from = queue[head];
    for (int a = 0; a < field.actions; ++a) {
      const int to = move_target(field, passable, from, a);
      if (to == kUnreached || dist[to] != kUnreached) continue;
      dist[to] = dist[from] + 1;
      queue.push_back(to);
    }
  }
}

void LevelSearch::start(const Field& field, int source) {
  const std::size_t cells = field.free.size();
  if (field.cols != m_cols || field.rows != m_rows || field.actions != m_actions) {
    m_cols = field.cols;
    m_rows = field.rows;
    m_actions = field.actions;
    m_moves.assign(cells, 0);
    m_col.resize(cells);
    m_row.resize(cells);
    for (int a = 0; a < 8; ++a) m_offset[a] = env::kActionDRow[a] * m_cols + env::kActionDCol[a];
    for (int r = 0; r < m_rows; ++r) {
      for (int c = 0; c < m_cols; ++c) {
        const int k = r * m_cols + c;
        m_col[k] = static_cast<std::uint16_t>(c);
        m_row[k] = static_cast<std::uint16_t>(r);
        for (int a = 0; a < m_actions; ++a) {
          const int tc = c + env::kActionDCol[a], tr = r + env::kActionDRow[a];
          if (tc >= 0 && tr >= 0 && tc < m_cols && tr < m_rows) m_moves[k] |= 1u << a;
        }
      }
    }
    m_stamp.assign(cells, 0);
    m_dist.assign(cells, kUnreached);
    m_queue.assign(cells, 0);
    m_generation = 0;
  }
  if (++m_generation == 0) {  // wrapped: stamps of 2^32 searches ago would read as reached
    std::fill(m_stamp.begin(), m_stamp.end(), 0);
    m_generation = 1;
  }
  m_queue[0] = source;
  m_stamp[source] = m_generation;
  m_dist[source] = 0;
  m_begin = 0;
  m_end = 1;
  m_tail = 1;
  m_level = 0;
}

}  // namespace fieldcov::baselines
