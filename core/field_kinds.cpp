#include "core/field_kinds.h"

#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <string>

#include "core/rng.h"

namespace fieldcov::core {

namespace {

// A cols x rows array of cells being drawn.
class Plan {
 public:
  Plan(int cols, int rows, MapCell fill)
      : m_cols(cols), m_rows(rows), m_cells(static_cast<std::size_t>(cols) * rows, fill) {}

  int cols() const { return m_cols; }
  int rows() const { return m_rows; }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * m_cols + static_cast<std::size_t>(col);
  }
  MapCell& at(int col, int row) { return m_cells[index(col, row)]; }
  // Sets the w x h rectangle whose top-left cell is (col, row).
  void fill(int col, int row, int w, int h, MapCell value) {
    for (int r = row; r < row + h; ++r) {
      std::fill_n(m_cells.begin() + static_cast<std::ptrdiff_t>(index(col, r)), w, value);
    }
  }
  // Blocks the outer ring.
  void wall_ring() {
    fill(0, 0, m_cols, 1, MapCell::Blocked);
    fill(0, m_rows - 1, m_cols, 1, MapCell::Blocked);
    fill(0, 0, 1, m_rows, MapCell::Blocked);
    fill(m_cols - 1, 0, 1, m_rows, MapCell::Blocked);
  }
  std::vector<MapCell> take() { return std::move(m_cells); }

 private:
  int m_cols;
  int m_rows;
  std::vector<MapCell> m_cells;
};

int draw(Rng& rng, int lo, int hi) {  // uniform in [lo, hi]
  return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo) + 1));
}

// Binary space partition: a room longer than max_size on a side is split across that side (the
// longer side first) by a one-cell wall at a random position that leaves both parts at least
// min_size, and gets a door. A split wall may not end in front of a door of the room's own walls
// (it would close that door on one side), so every door joins the two parts of its split and the
// rooms form one connected region. A room where every split position would do that stays
// whole.
void draw_rooms(const RoomsSpec& s, Plan& p, Rng& rng) {
  p.wall_ring();
  std::vector<std::uint8_t> door(static_cast<std::size_t>(p.cols()) * p.rows(), 0);
  struct Rect {
    int col, row, w, h;
  };
  std::vector<Rect> stack{{1, 1, p.cols() - 2, p.rows() - 2}};
  std::vector<int> options;
  while (!stack.empty()) {
    const Rect r = stack.back();
    stack.pop_back();
    bool across_cols = r.w >= r.h;  // the wall is a column
    for (int attempt = 0; attempt < 2; ++attempt, across_cols = !across_cols) {
      const int len = across_cols ? r.w : r.h;
      if (len <= s.max_size) continue;
      options.clear();
      for (int a = s.min_size; a <= len - s.min_size - 1; ++a) {
        const bool blocks_door =
            across_cols
                ? door[p.index(r.col + a, r.row - 1)] || door[p.index(r.col + a, r.row + r.h)]
                : door[p.index(r.col - 1, r.row + a)] || door[p.index(r.col + r.w, r.row + a)];
        if (!blocks_door) options.push_back(a);
      }
      if (options.empty()) continue;
      const int a = options[rng.below(options.size())];
      if (across_cols) {
        const int col = r.col + a;
        p.fill(col, r.row, 1, r.h, MapCell::Blocked);
        const int d = draw(rng, r.row, r.row + r.h - s.door_width);
        p.fill(col, d, 1, s.door_width, MapCell::Free);
        for (int row = d; row < d + s.door_width; ++row) door[p.index(col, row)] = 1;
        stack.push_back({r.col, r.row, a, r.h});
        stack.push_back({col + 1, r.row, r.w - a - 1, r.h});
      } else {
        const int row = r.row + a;
        p.fill(r.col, row, r.w, 1, MapCell::Blocked);
        const int d = draw(rng, r.col, r.col + r.w - s.door_width);
        p.fill(d, row, s.door_width, 1, MapCell::Free);
        for (int col = d; col < d + s.door_width; ++col) door[p.index(col, row)] = 1;
        stack.push_back({r.col, r.row, r.w, a});
        stack.push_back({r.col, row + 1, r.w, r.h - a - 1});
      }
      break;
    }
  }
}

// Corridor squares of corridor_width on a pitch of corridor_width + wall_thickness, the outer
// wall wall_thickness thick (cells left over at the right and bottom are wall too), joined by a
// randomized depth-first search from a random square; then each inner wall still closed opens
// with probability `loops`, in row-major order, east before south.
void draw_maze(const MazeSpec& s, Plan& p, Rng& rng) {
  const int c = s.corridor_width;
  const int t = s.wall_thickness;
  const int pitch = c + t;
  const int nx = (p.cols() - t) / pitch;
  const int ny = (p.rows() - t) / pitch;
  auto origin = [&](int i) { return t + i * pitch; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) p.fill(origin(i), origin(j), c, c, MapCell::Free);
  }
  const int nodes = nx * ny;
  std::vector<std::uint8_t> east(static_cast<std::size_t>(nodes), 0);
  std::vector<std::uint8_t> south(static_cast<std::size_t>(nodes), 0);
  auto open = [&](int a, int b) {  // adjacent squares
    if (a > b) std::swap(a, b);
    const int i = a % nx;
    const int j = a / nx;
    if (b == a + 1) {
      east[a] = 1;
      p.fill(origin(i) + c, origin(j), t, c, MapCell::Free);
    } else {
      south[a] = 1;
      p.fill(origin(i), origin(j) + c, c, t, MapCell::Free);
    }
  };
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(nodes), 0);
  std::vector<int> stack;
  stack.reserve(static_cast<std::size_t>(nodes));
  const int start = static_cast<int>(rng.below(static_cast<std::uint64_t>(nodes)));
  visited[start] = 1;
  stack.push_back(start);
  while (!stack.empty()) {
    const int n = stack.back();
    const int i = n % nx;
    const int j = n / nx;
    std::array<int, 4> next{};
    int k = 0;
    if (i > 0 && !visited[n - 1]) next[k++] = n - 1;
    if (j > 0 && !visited[n - nx]) next[k++] = n - nx;
    if (i + 1 < nx && !visited[n + 1]) next[k++] = n + 1;
    if (j + 1 < ny && !visited[n + nx]) next[k++] = n + nx;
    if (k == 0) {
      stack.pop_back();
      continue;
    }
    const int m = next[rng.below(static_cast<std::uint64_t>(k))];
    open(n, m);
    visited[m] = 1;
    stack.push_back(m);
  }
  if (s.loops > 0.0) {
    for (int n = 0; n < nodes; ++n) {
      if (n % nx + 1 < nx && !east[n] && rng.uniform() < s.loops) open(n, n + 1);
      if (n / nx + 1 < ny && !south[n] && rng.uniform() < s.loops) open(n, n + nx);
    }
  }
}

// Shelf rows along the columns: as many rows of shelf_depth as fit with an aisle of aisle_width
// before, between and after them, shifted down by a random part of the rows left over; along a
// row, shelves of random lengths with cross aisles between them and at least an aisle at both
// ends, the same in every row, shifted right by a random part of the columns left over. Shelves
// are rectangles at least one free cell apart and from the wall ring, so the floor is connected.
void draw_warehouse(const WarehouseSpec& s, Plan& p, Rng& rng) {
  p.wall_ring();
  const int width = p.cols() - 2;
  const int height = p.rows() - 2;
  const int a = s.aisle_width;
  const int d = s.shelf_depth;
  const int shelf_rows = (height - a) / (d + a);
  const int row0 = 1 + a + draw(rng, 0, height - a - shelf_rows * (d + a));
  const int length = width - 2 * a;
  struct Shelf {
    int col, len;
  };
  std::vector<Shelf> shelves;
  for (int col = 0; col < length;) {
    int len = draw(rng, s.min_shelf_length, s.max_shelf_length);
    if (col + len > length) {
      len = length - col;
      if (len < s.min_shelf_length) break;
    }
    shelves.push_back({col, len});
    col += len + s.cross_aisle_width;
  }
  const int used = shelves.back().col + shelves.back().len;
  const int col0 = 1 + a + draw(rng, 0, length - used);
  for (int k = 0; k < shelf_rows; ++k) {
    for (const Shelf& shelf : shelves) {
      p.fill(col0 + shelf.col, row0 + k * (d + a), shelf.len, d, MapCell::Blocked);
    }
  }
}

// The cellular automaton: interior cells drawn row-major (rock with probability fill), the ring
// rock, then the rounds, each computed from the previous one.
void draw_cave(const CaveSpec& s, Plan& p, Rng& rng) {
  const int cols = p.cols();
  const int rows = p.rows();
  std::vector<std::uint8_t> rock(static_cast<std::size_t>(cols) * rows, 1);
  for (int r = 1; r < rows - 1; ++r) {
    for (int c = 1; c < cols - 1; ++c) rock[p.index(c, r)] = rng.uniform() < s.fill ? 1 : 0;
  }
  std::vector<std::uint8_t> next = rock;
  for (int round = 0; round < s.iterations; ++round) {
    for (int r = 1; r < rows - 1; ++r) {
      const std::uint8_t* up = rock.data() + p.index(0, r - 1);
      const std::uint8_t* mid = rock.data() + p.index(0, r);
      const std::uint8_t* down = rock.data() + p.index(0, r + 1);
      std::uint8_t* out = next.data() + p.index(0, r);
      for (int c = 1; c < cols - 1; ++c) {
        const int n = up[c - 1] + up[c] + up[c + 1] + mid[c - 1] + mid[c + 1] + down[c - 1] +
                      down[c] + down[c + 1];
        out[c] = mid[c] ? (n >= s.survival ? 1 : 0) : (n >= s.birth ? 1 : 0);
      }
    }
    rock.swap(next);
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      p.at(c, r) = rock[p.index(c, r)] ? MapCell::Blocked : MapCell::Free;
    }
  }
}

std::string name_of(LayoutKind kind) {
  return std::string(kLayoutKindNames[static_cast<std::size_t>(kind)]);
}

}  // namespace

std::vector<MapCell> draw_floor_plan(const RandomLayoutSpec& spec, int cols, int rows,
                                     std::uint64_t layout_seed) {
  FIELDCOV_ASSERT(spec.kind != LayoutKind::Scatter);
  FIELDCOV_ASSERT(check_floor_plan(spec, cols, rows).key.empty());
  Rng rng(layout_seed, "layout." + name_of(spec.kind));
  switch (spec.kind) {
    case LayoutKind::Rooms: {
      Plan p(cols, rows, MapCell::Free);
      draw_rooms(spec.rooms, p, rng);
      return p.take();
    }
    case LayoutKind::Maze: {
      Plan p(cols, rows, MapCell::Blocked);
      draw_maze(spec.maze, p, rng);
      return p.take();
    }
    case LayoutKind::Warehouse: {
      Plan p(cols, rows, MapCell::Free);
      draw_warehouse(spec.warehouse, p, rng);
      return p.take();
    }
    case LayoutKind::Cave: {
      Plan p(cols, rows, MapCell::Blocked);
      draw_cave(spec.cave, p, rng);
      return p.take();
    }
    case LayoutKind::Scatter:
      break;
  }
  return {};
}

int settle_floor_plan(std::vector<MapCell>& cells, int cols, int rows,
                      const std::vector<std::uint8_t>& openable, const std::vector<Cell>& keep) {
  const int n = cols * rows;
  FIELDCOV_ASSERT(cells.size() == static_cast<std::size_t>(n));
  FIELDCOV_ASSERT(openable.size() == cells.size());
  constexpr std::array<int, 4> kDc{-1, 0, 1, 0};
  constexpr std::array<int, 4> kDr{0, -1, 0, 1};
  auto neighbours = [&](int i, auto&& visit) {
    const int c = i % cols;
    const int r = i / cols;
    for (int k = 0; k < 4; ++k) {
      const int nc = c + kDc[k];
      const int nr = r + kDr[k];
      if (nc >= 0 && nr >= 0 && nc < cols && nr < rows) visit(nr * cols + nc);
    }
  };

  // Free regions, labelled in row-major order of their first cell.
  std::vector<int> region(static_cast<std::size_t>(n), -1);
  std::vector<int> sizes;
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (cells[i] != MapCell::Free || region[i] >= 0) continue;
    const int label = static_cast<int>(sizes.size());
    queue.assign(1, i);
    region[i] = label;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      neighbours(queue[q], [&](int j) {
        if (cells[j] == MapCell::Free && region[j] < 0) {
          region[j] = label;
          queue.push_back(j);
        }
      });
    }
    sizes.push_back(static_cast<int>(queue.size()));
  }
  if (sizes.empty()) return 0;
  const int main = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<std::uint8_t> kept(sizes.size(), 0);
  kept[static_cast<std::size_t>(main)] = 1;

  auto stranded = [&](const Cell& c) {
    if (c.col < 0 || c.row < 0 || c.col >= cols || c.row >= rows) return -1;
    const int i = c.row * cols + c.col;
    return cells[i] == MapCell::Free && !kept[static_cast<std::size_t>(region[i])] ? i : -1;
  };
  if (std::any_of(keep.begin(), keep.end(), [&](const Cell& c) { return stranded(c) >= 0; })) {
    // 0-1 breadth-first search from the main region: stepping on a free cell costs nothing,
    // opening a cell costs one.
    constexpr int kFar = std::numeric_limits<int>::max();
    std::vector<int> cost(static_cast<std::size_t>(n), kFar);
    std::vector<int> parent(static_cast<std::size_t>(n), -1);
    std::deque<int> open;
    for (int i = 0; i < n; ++i) {
      if (region[i] == main) {
        cost[i] = 0;
        open.push_back(i);
      }
    }
    while (!open.empty()) {
      const int i = open.front();
      open.pop_front();
      neighbours(i, [&](int j) {
        const bool free = cells[j] == MapCell::Free;
        if (!free && !openable[j]) return;
        const int w = free ? 0 : 1;
        if (cost[i] + w >= cost[j]) return;
        cost[j] = cost[i] + w;
        parent[j] = i;
        if (w == 0) {
          open.push_front(j);
        } else {
          open.push_back(j);
        }
      });
    }
    for (const Cell& c : keep) {
      const int k = stranded(c);
      if (k < 0) continue;
      if (cost[k] == kFar) {
        kept[static_cast<std::size_t>(region[k])] = 1;  // the map itself walls it off
        continue;
      }
      for (int i = k; region[i] != main; i = parent[i]) {
        if (cells[i] == MapCell::Free) {
          kept[static_cast<std::size_t>(region[i])] = 1;
        } else {
          cells[i] = MapCell::Free;
          region[i] = main;
        }
      }
    }
  }
  int free = 0;
  for (int i = 0; i < n; ++i) {
    if (cells[i] != MapCell::Free) continue;
    if (kept[static_cast<std::size_t>(region[i])]) {
      ++free;
    } else {
      cells[i] = MapCell::Blocked;
    }
  }
  return free;
}

FloorPlanProblem check_floor_plan(const RandomLayoutSpec& spec, int cols, int rows) {
  const std::string prefix = "field.random." + name_of(spec.kind) + ".";
  const std::string size = std::to_string(cols) + " x " + std::to_string(rows);
  const std::string interior = std::to_string(cols - 2) + " x " + std::to_string(rows - 2);
  auto n = [](int v) { return std::to_string(v); };
  switch (spec.kind) {
    case LayoutKind::Scatter:
      break;
    case LayoutKind::Rooms: {
      const RoomsSpec& s = spec.rooms;
      if (s.max_size < 2 * s.min_size + 1) {
        return {prefix + "max_size",
                "at least 2 * min_size + 1 = " + n(2 * s.min_size + 1) +
                    " (a room wider must split into two of min_size and a wall)",
                n(s.max_size)};
      }
      if (s.door_width > s.min_size) {
        return {prefix + "door_width", "at most min_size = " + n(s.min_size), n(s.door_width)};
      }
      if (s.min_size > std::min(cols, rows) - 2) {
        return {prefix + "min_size",
                "at most the field's inside, " + interior + " cells (the field less its wall ring)",
                n(s.min_size)};
      }
      break;
    }
    case LayoutKind::Maze: {
      const MazeSpec& s = spec.maze;
      const std::int64_t need = static_cast<std::int64_t>(s.corridor_width) +
                                2 * static_cast<std::int64_t>(s.wall_thickness);
      if (need > std::min(cols, rows)) {
        return {
            prefix + "corridor_width",
            "corridor_width + 2 * wall_thickness at most the field's " + size + " cells",
            n(s.corridor_width) + " + 2 * " + n(s.wall_thickness) + " = " + std::to_string(need)};
      }
      break;
    }
    case LayoutKind::Warehouse: {
      const WarehouseSpec& s = spec.warehouse;
      if (s.max_shelf_length < s.min_shelf_length) {
        return {prefix + "max_shelf_length", "at least min_shelf_length = " + n(s.min_shelf_length),
                n(s.max_shelf_length)};
      }
      const std::int64_t across = 2 * static_cast<std::int64_t>(s.aisle_width) + s.shelf_depth;
      if (across > rows - 2) {
        return {prefix + "shelf_depth",
                "shelf_depth + 2 * aisle_width at most the field's inside height, " + n(rows - 2) +
                    " cells (one shelf row with its aisles)",
                n(s.shelf_depth) + " + 2 * " + n(s.aisle_width) + " = " + std::to_string(across)};
      }
      const std::int64_t along = 2 * static_cast<std::int64_t>(s.aisle_width) + s.min_shelf_length;
      if (along > cols - 2) {
        return {
            prefix + "min_shelf_length",
            "min_shelf_length + 2 * aisle_width at most the field's inside width, " + n(cols - 2) +
                " cells (one shelf with its aisles)",
            n(s.min_shelf_length) + " + 2 * " + n(s.aisle_width) + " = " + std::to_string(along)};
      }
      break;
    }
    case LayoutKind::Cave:
      break;
  }
  return {};
}

}  // namespace fieldcov::core
