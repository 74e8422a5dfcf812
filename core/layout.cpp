#include "core/layout.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "core/field_kinds.h"
#include "core/rng.h"

namespace fieldcov::core {

namespace {

constexpr int kPlacementTries = 16;
// Cell visits the exact connectivity searches of one layout may make in all: 2^20 plus 64 per
// cell of the field, at most 2^26 (about a second). Once spent, a cell the 3x3 ring test cannot
// clear is passed over, so a huge, crowded layout cannot take hours, nor a crowded mid-size one
// seconds. The library's and the tests' layouts spend at most 162 visits per cell on fields of
// 2 500 cells (405 126 visits) and under 0.03 per cell on fields above 10 000 cells, far inside it.
std::int64_t search_budget(std::size_t cells) {
  constexpr std::int64_t kFloor = std::int64_t{1} << 20, kCap = std::int64_t{1} << 26;
  return std::min(kCap, kFloor + 64 * static_cast<std::int64_t>(cells));
}

// Draws the elements of `pool` in a uniformly random order, one at a time (a lazy Fisher-Yates
// shuffle: only what is drawn is shuffled).
class Drawer {
 public:
  Drawer(std::vector<int> pool, Rng& rng) : m_pool(std::move(pool)), m_rng(rng) {}
  bool empty() const { return m_next >= m_pool.size(); }
  int next() {
    const std::size_t j = m_next + m_rng.below(m_pool.size() - m_next);
    std::swap(m_pool[m_next], m_pool[j]);
    return m_pool[m_next++];
  }

 private:
  std::vector<int> m_pool;
  std::size_t m_next = 0;
  Rng& m_rng;
};

// The cells of a map that the generator edits, with the connectivity test.
class LayoutGrid {
 public:
  LayoutGrid(FieldSpec& field, const RandomLayoutSpec& spec)
      : m_cells(field.cells),
        m_cols(field.cols),
        m_rows(field.rows),
        m_spec(spec),
        m_budget(search_budget(field.cells.size())) {
    m_keep.assign(m_cells.size(), 0);
    for (const Cell& c : spec.keep_free) {
      if (inside(c.col, c.row)) m_keep[index(c.col, c.row)] = 1;
    }
  }

  int index(int col, int row) const { return row * m_cols + col; }
  Cell cell(int i) const { return {i % m_cols, i / m_cols}; }
  bool inside(int col, int row) const {
    return col >= 0 && row >= 0 && col < m_cols && row < m_rows;
  }
  bool free(int col, int row) const {
    return inside(col, row) && m_cells[index(col, row)] == MapCell::Free;
  }
  // A free cell in the interior that is no start cell.
  bool eligible(int i) const {
    const Cell c = cell(i);
    const int m = m_spec.margin;
    return c.col >= m && c.row >= m && c.col < m_cols - m && c.row < m_rows - m &&
           m_cells[i] == MapCell::Free && !m_keep[i];
  }
  std::vector<int> eligible_cells() const {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(m_cells.size()); ++i) {
      if (eligible(i)) out.push_back(i);
    }
    return out;
  }

  // Whether blocking cell i keeps its free 4-neighbours connected to each other. First the 3x3
  // ring around it (consecutive ring cells are 4-adjacent), then, when the ring does not join
  // them, a search of the whole field.
  bool safe(int i) {
    if (!m_spec.connected) return true;
    const Cell c = cell(i);
    // Ring in order: N, NE, E, SE, S, SW, W, NW; the 4-neighbours are the even entries.
    constexpr std::array<int, 8> kDc{0, 1, 1, 1, 0, -1, -1, -1};
    constexpr std::array<int, 8> kDr{-1, -1, 0, 1, 1, 1, 0, -1};
    std::array<bool, 8> ring{};
    int neighbours = 0;
    for (int k = 0; k < 8; ++k) {
      ring[k] = free(c.col + kDc[k], c.row + kDr[k]);
      if (k % 2 == 0 && ring[k]) ++neighbours;
    }
    if (neighbours <= 1) return true;
    // Runs of free ring cells, cyclically: label each free cell with its run.
    std::array<int, 8> run{};
    run.fill(-1);
    int start = 0;
    while (start < 8 && ring[start]) ++start;
    if (start == 8) return true;  // all eight free
    int label = -1;
    for (int step = 1; step <= 8; ++step) {
      const int k = (start + step) % 8;
      if (!ring[k]) continue;
      if (!ring[(k + 7) % 8]) ++label;
      run[k] = label;
    }
    int first = -1;
    bool one_run = true;
    for (int k = 0; k < 8; k += 2) {
      if (!ring[k]) continue;
      if (first < 0) first = run[k];
      if (run[k] != first) one_run = false;
    }
    if (one_run) return true;

    // Search from one free neighbour with cell i blocked; every other must be found.
    std::vector<int> targets;
    for (int k = 0; k < 8; k += 2) {
      if (ring[k]) targets.push_back(index(c.col + kDc[k], c.row + kDr[k]));
    }
    if (m_budget <= 0) return false;
    // A new stamp marks this search's cells, so no search clears the whole field first (on a
    // large field that clearing, not the search, was most of a layout's time).
    if (m_seen.size() != m_cells.size()) m_seen.assign(m_cells.size(), 0);
    if (++m_stamp == 0) {
      std::fill(m_seen.begin(), m_seen.end(), 0u);
      m_stamp = 1;
    }
    m_seen[i] = m_stamp;
    m_queue.clear();
    m_queue.push_back(targets.front());
    m_seen[targets.front()] = m_stamp;
    std::size_t found = 1;
    for (std::size_t head = 0; head < m_queue.size() && found < targets.size(); ++head) {
      if (--m_budget <= 0) return false;
      const Cell q = cell(m_queue[head]);
      for (int k = 0; k < 8; k += 2) {
        const int nc = q.col + kDc[k];
        const int nr = q.row + kDr[k];
        if (!free(nc, nr) || m_seen[index(nc, nr)] == m_stamp) continue;
        const int n = index(nc, nr);
        m_seen[n] = m_stamp;
        if (std::find(targets.begin(), targets.end(), n) != targets.end()) ++found;
        m_queue.push_back(n);
      }
    }
    return found == targets.size();
  }

  void block(int i) { m_cells[i] = MapCell::Blocked; }

 private:
  std::vector<MapCell>& m_cells;
  int m_cols;
  int m_rows;
  const RandomLayoutSpec& m_spec;
  std::vector<std::uint8_t> m_keep;
  std::vector<std::uint32_t> m_seen;  ///< == m_stamp: seen by the current search
  std::uint32_t m_stamp = 0;
  std::vector<int> m_queue;
  std::int64_t m_budget;  ///< cell visits left (search_budget)
};

std::string cell_text(Cell c) {
  std::string out(1, '[');  // appended, not "[" + ...: GCC 12 warns falsely on the latter
  out += std::to_string(c.col);
  out += ", ";
  out += std::to_string(c.row);
  out += ']';
  return out;
}

std::string number_text(double v) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

std::string point_text(const Point& p) {
  std::string out(1, '(');
  out += number_text(p.x());
  out += ", ";
  out += number_text(p.y());
  out += ") m";
  return out;
}

// A kind's floor plan on the base: the plan's walls block the base's free cells (the map's own
// blocked and outside cells stay), the start cells stay free, and one connected region is left.
void lay_floor_plan(FieldSpec& field, const RandomLayoutSpec& spec, std::uint64_t layout_seed) {
  const std::vector<MapCell> plan = draw_floor_plan(spec, field.cols, field.rows, layout_seed);
  std::vector<std::uint8_t> openable(plan.size(), 0);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (spec.base[i] == MapCell::Free && plan[i] == MapCell::Blocked) {
      field.cells[i] = MapCell::Blocked;
      openable[i] = 1;
    }
  }
  for (const Cell& c : spec.keep_free) {
    if (c.col < 0 || c.row < 0 || c.col >= field.cols || c.row >= field.rows) continue;
    const std::size_t i = static_cast<std::size_t>(c.row) * field.cols + c.col;
    if (spec.base[i] == MapCell::Free) field.cells[i] = MapCell::Free;
  }
  const int free = settle_floor_plan(field.cells, field.cols, field.rows, openable, spec.keep_free);
  if (free < spec.min_free) {
    const std::string kind(kLayoutKindNames[static_cast<std::size_t>(spec.kind)]);
    throw InputError(spec.culprit_where, spec.culprit,
                     "a " + kind + " floor plan keeping at least " + std::to_string(spec.min_free) +
                         " free cells (robots.count) in one region",
                     spec.culprit_value + ", which keeps " + std::to_string(free) +
                         " on layout seed " + std::to_string(layout_seed));
  }
}

}  // namespace

void generate_layout(FieldSpec& field, std::uint64_t layout_seed) {
  if (!field.random) return;
  const RandomLayoutSpec& spec = *field.random;
  FIELDCOV_ASSERT(spec.base.size() == static_cast<std::size_t>(field.cols) * field.rows);
  field.cells = spec.base;
  if (spec.kind != LayoutKind::Scatter) lay_floor_plan(field, spec, layout_seed);
  Rng rng(layout_seed, "layout");
  LayoutGrid grid(field, spec);

  constexpr std::array<int, 4> kDc{-1, 0, 1, 0};
  constexpr std::array<int, 4> kDr{0, -1, 0, 1};
  if (spec.blobs > 0) {
    Drawer seeds(grid.eligible_cells(), rng);
    for (int b = 0; b < spec.blobs; ++b) {
      int seed = -1;
      while (!seeds.empty()) {
        const int i = seeds.next();
        if (grid.eligible(i) && grid.safe(i)) {
          seed = i;
          break;
        }
      }
      if (seed < 0) {
        throw InputError(spec.where, "field.random.blobs",
                         "at most " + std::to_string(b) + " (blobs that found room)",
                         std::to_string(spec.blobs));
      }
      grid.block(seed);
      std::vector<int> frontier;
      auto grow_from = [&](int i) {
        const Cell c = grid.cell(i);
        for (int k = 0; k < 4; ++k) {
          const int nc = c.col + kDc[k];
          const int nr = c.row + kDr[k];
          if (grid.inside(nc, nr) && grid.eligible(grid.index(nc, nr))) {
            frontier.push_back(grid.index(nc, nr));
          }
        }
      };
      grow_from(seed);
      for (int size = 1; size < spec.blob_size && !frontier.empty();) {
        const std::size_t j = rng.below(frontier.size());
        const int i = frontier[j];
        frontier[j] = frontier.back();
        frontier.pop_back();
        if (!grid.eligible(i) || !grid.safe(i)) continue;
        grid.block(i);
        ++size;
        grow_from(i);
      }
    }
  }

  if (spec.obstacles > 0) {
    Drawer cells(grid.eligible_cells(), rng);
    int placed = 0;
    while (placed < spec.obstacles && !cells.empty()) {
      const int i = cells.next();
      if (grid.eligible(i) && grid.safe(i)) {
        grid.block(i);
        ++placed;
      }
    }
    if (placed < spec.obstacles) {
      throw InputError(spec.where, "field.random.obstacles",
                       "at most " + std::to_string(placed) +
                           " (free interior cells that can take an obstacle" +
                           (spec.connected ? " without splitting the field" : "") + ")",
                       std::to_string(spec.obstacles));
    }
  }
}

Scenario with_layout_seed(const Scenario& scenario, std::uint64_t layout_seed) {
  Scenario out = scenario;
  out.layout_seed = layout_seed;
  generate_layout(out.field, layout_seed);
  return out;
}

StartGrid map_grid(const FieldSpec& field) {
  FIELDCOV_ASSERT(field.has_map());
  StartGrid grid;
  grid.cols = field.cols;
  grid.rows = field.rows;
  grid.cell = [&field](Cell c) { return field.at(c.col, c.row); };
  // As discretizer::GridFrame::cell_at with the origin at (0, 0); points beyond the array give
  // (-1, -1) before any conversion to int can overflow.
  grid.cell_at = [cs = field.cell_size, cols = field.cols, rows = field.rows](const Point& p) {
    const double fx = std::floor(p.x() / cs);
    const double fy = std::floor(p.y() / cs);
    if (!(fx >= 0.0 && fx < cols && fy >= 0.0 && fy < rows)) return Cell{-1, -1};
    return Cell{static_cast<int>(fx), rows - 1 - static_cast<int>(fy)};
  };
  return grid;
}

std::vector<Cell> resolve_starts(const Scenario& scenario, int count, const StartGrid& grid) {
  const RobotsSpec& robots = scenario.robots;
  const FieldSpec& field = scenario.field;
  std::vector<Cell> starts;
  if (count <= 0) return starts;
  SourceLocation count_at = robots.count_where;
  if (count != robots.count || count_at.file.empty()) count_at = {scenario.source, 0, 0};
  auto inside = [&](Cell c) {
    return c.col >= 0 && c.row >= 0 && c.col < grid.cols && c.row < grid.rows;
  };

  switch (robots.placement) {
    case Placement::Map: {
      const auto& drawn = field.map_starts;
      if (count > static_cast<int>(drawn.size())) {
        throw InputError(count_at, "robots.count",
                         "at most " + std::to_string(drawn.size()) + " (start digits in field.map)",
                         std::to_string(count));
      }
      for (int k = 0; k < count; ++k) {
        FIELDCOV_ASSERT(drawn[k].has_value());
        const Cell c = *drawn[k];
        if (!inside(c) || grid.cell(c) != MapCell::Free) {
          throw InputError(field.where, "field.map",
                           "start digit " + std::to_string(k + 1) + " on a free cell",
                           "cell " + cell_text(c) + ", which is blocked");
        }
        starts.push_back(c);
      }
      return starts;
    }
    case Placement::Given: {
      if (count > static_cast<int>(robots.starts.size())) {
        throw InputError(
            count_at, "robots.count",
            "at most " + std::to_string(robots.starts.size()) + " (entries in robots.starts)",
            std::to_string(count));
      }
      for (int k = 0; k < count; ++k) {
        const StartSpec& s = robots.starts[k];
        const std::string key = "robots.starts[" + std::to_string(k) + "]";
        const std::string what =
            s.metric ? point_text(s.point) : std::string("cell ").append(cell_text(s.cell));
        const Cell c = s.metric ? grid.cell_at(s.point) : s.cell;
        const std::string in = s.metric ? what + " in cell " + cell_text(c) : what;
        if (!inside(c)) {
          throw InputError(s.where, key,
                           s.metric ? "a point inside the field's " + std::to_string(grid.cols) +
                                          " x " + std::to_string(grid.rows) + " cells"
                                    : "a cell [col, row] with col in 0.." +
                                          std::to_string(grid.cols - 1) + " and row in 0.." +
                                          std::to_string(grid.rows - 1),
                           s.metric ? what + ", outside the grid" : what);
        }
        switch (grid.cell(c)) {
          case MapCell::Free:
            break;
          case MapCell::Outside:
            throw InputError(s.where, key, "a free cell for robot " + std::to_string(k + 1),
                             in + ", outside the field");
          case MapCell::Blocked:
            throw InputError(
                s.where, key, "a free cell for robot " + std::to_string(k + 1),
                in + (field.has_map() ? ", an obstacle"
                                      : ", blocked (an obstacle, or nearer than robots.radius "
                                        "to a wall)"));
        }
        for (int j = 0; j < k; ++j) {
          if (starts[j] == c) {
            throw InputError(s.where, key, "a cell no other robot starts on",
                             in + ", the start of robot " + std::to_string(j + 1) +
                                 " (robots.starts[" + std::to_string(j) + "])");
          }
        }
        starts.push_back(c);
      }
      return starts;
    }
    case Placement::Random:
      break;
  }

  std::vector<int> free_cells;
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      if (grid.cell({c, r}) == MapCell::Free) free_cells.push_back(r * grid.cols + c);
    }
  }
  if (count > static_cast<int>(free_cells.size())) {
    const std::string in = !field.has_map()         ? "the field's raster"
                           : field.map_file.empty() ? "field.map"
                                                    : "field.map_file";
    throw InputError(count_at, "robots.count",
                     "at most " + std::to_string(free_cells.size()) + " (free cells in " + in + ")",
                     std::to_string(count));
  }
  const int sep = robots.min_separation;
  Rng rng(scenario.layout_seed, "placement");
  std::vector<std::uint8_t> near(sep > 1 ? static_cast<std::size_t>(grid.cols) * grid.rows : 0, 0);
  std::vector<int> marked;
  for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
    starts.clear();
    for (const int i : marked) near[i] = 0;
    marked.clear();
    Drawer order(free_cells, rng);
    while (static_cast<int>(starts.size()) < count && !order.empty()) {
      const int i = order.next();
      if (sep > 1 && near[i]) continue;
      const Cell c{i % grid.cols, i / grid.cols};
      starts.push_back(c);
      if (sep <= 1) continue;
      for (int r = std::max(0, c.row - sep + 1); r <= std::min(grid.rows - 1, c.row + sep - 1);
           ++r) {
        for (int q = std::max(0, c.col - sep + 1); q <= std::min(grid.cols - 1, c.col + sep - 1);
             ++q) {
          const int n = r * grid.cols + q;
          if (!near[n]) {
            near[n] = 1;
            marked.push_back(n);
          }
        }
      }
    }
    if (static_cast<int>(starts.size()) == count) return starts;
  }
  SourceLocation at = robots.separation_where.line > 0 ? robots.separation_where : count_at;
  throw InputError(at, "robots.min_separation",
                   "a separation " + std::to_string(count) + " robots can keep on " +
                       std::to_string(free_cells.size()) + " free cells",
                   std::to_string(sep) + " (no placement found in " +
                       std::to_string(kPlacementTries) + " random tries)");
}

}  // namespace fieldcov::core
