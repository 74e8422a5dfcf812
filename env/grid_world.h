#pragma once
// The paper's grid world with the authors' exact rules (shared/docs/paper-facts.md):
// sequential moves in robot order, refused moves into walls, obstacles and occupied cells,
// rewards by visit count, coverage, termination, observation after the joint step.
//
// GridWorld is the fixed spec (built once from a Scenario); GridState is all that changes.
// The cell arrays are padded by delta cells of OutOfBounds on every side, so an observation
// window never needs a bounds check.
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "core/scenario.h"
#include "discretizer/grid_map.h"
#include "discretizer/observation.h"
#include "env/actions.h"

namespace fieldcov::env {

/// Everything that changes during a grid-world episode. Copyable (snapshots, replays).
struct GridState {
  std::vector<discretizer::CellType>
      codes;  ///< per padded cell (+8 slack bytes); a robot's cell reads Robot
  std::vector<std::int32_t> visits;       ///< per padded cell; covered <=> visits > 0
  std::vector<std::uint8_t> first_robot;  ///< per padded cell: 1 + robot that covered it, or 0
  std::vector<std::int32_t> pos;          ///< per robot: padded cell index
  std::int64_t steps = 0;                 ///< joint steps taken
  std::int32_t uncovered = 0;             ///< reachable free cells not yet covered
  bool done = false;

  bool operator==(const GridState&) const = default;
};

/// Options of a grid world beyond the scenario (the CLI's shorthands override the scenario).
struct GridWorldConfig {
  int robots = 0;  ///< 0: take robots.count from the scenario
  int delta = 0;   ///< 0: take sensing.radius from the scenario
};

/// The fixed part of a grid world.
class GridWorld {
 public:
  using State = GridState;

  /// Builds the world; throws core::InputError when the scenario cannot be run in the grid world.
  explicit GridWorld(const core::Scenario& scenario, GridWorldConfig config = {});

  int robots() const { return m_robots; }
  int delta() const { return m_delta; }
  int actions() const { return m_actions; }
  const discretizer::GridMap& map() const { return m_map; }
  const std::vector<core::Cell>& starts() const { return m_starts; }
  /// Reachable free cells: the cells an episode must cover.
  int target_cells() const { return m_target_cells; }
  /// Free cells of the raster, reachable or not.
  int free_cells() const { return m_map.free_count(); }
  const discretizer::LowerBounds& bounds() const { return m_bounds; }
  /// Mask over map cells of the target (reachable free) cells.
  const std::vector<std::uint8_t>& target_mask() const { return m_target; }

  /// Puts `state` at the start of an episode: robots on their start cells, starts covered with
  /// visit count 1, everything else uncovered.
  void reset(GridState& state) const;

  /// One joint step with one action per robot; writes one reward per robot. Returns done.
  bool step(GridState& state, std::span<const Action> actions, std::span<double> rewards) const;

  /// True when every target cell is covered.
  bool is_done(const GridState& state) const { return state.done; }
  /// Target cells covered so far.
  int covered(const GridState& state) const { return m_target_cells - state.uncovered; }

  /// The packed observation of robot `robot` in `state`. `Cells` > 0 fixes the number of key
  /// cells at compile time (it must equal discretizer::key_cells(delta())): windows of up to
  /// 5 x 5 are then packed a row at a time (see pack_row), larger ones cell by cell.
  template <int W, int Cells = 0>
  discretizer::ObsKey<W> observe(const GridState& state, int robot) const {
    if constexpr (Cells == 8 || Cells == 24) {
      constexpr int kDelta = Cells == 8 ? 1 : 2;
      constexpr int kSide = 2 * kDelta + 1;
      const discretizer::CellType* top_left =
          state.codes.data() + state.pos[robot] - kDelta * m_stride - kDelta;
      auto load = [&](int r) {
        std::uint64_t bytes;
        std::memcpy(&bytes, top_left + r * m_stride, sizeof(bytes));
        return bytes;
      };
      std::uint64_t v = 0;
#pragma GCC unroll 4
      for (int r = 0; r < kDelta; ++r) v = v * kPow6[kSide] + pack_row<kSide>(load(r));
      {
        // The centre row without its centre cell: join the bytes left and right of it.
        constexpr std::uint64_t kHalf = (std::uint64_t{1} << (8 * kDelta)) - 1;
        const std::uint64_t bytes = load(kDelta);
        const std::uint64_t joined =
            (bytes & kHalf) | (((bytes >> (8 * (kDelta + 1))) & kHalf) << (8 * kDelta));
        v = v * kPow6[kSide - 1] + pack_row<kSide - 1>(joined);
      }
#pragma GCC unroll 4
      for (int r = kDelta + 1; r < kSide; ++r) v = v * kPow6[kSide] + pack_row<kSide>(load(r));
      discretizer::ObsKey<W> key;
      key.w[0] = v;
      return key;
    } else {
      discretizer::ObsKey<W> key;
      const discretizer::CellType* centre = state.codes.data() + state.pos[robot];
      const int n = Cells > 0 ? Cells : static_cast<int>(m_window.size());
      const std::int32_t* offsets = m_window.data();
      const std::uint64_t* weight = m_weight.data();
      // A sum of independent products (cell type x its power of 6), not a Horner chain whose
      // dependent multiplies would serialise.
      for (int word = 0; word < W; ++word) {
        std::uint64_t v = 0;
        const int first = word * discretizer::kCellsPerWord;
        const int end = std::min(n, first + discretizer::kCellsPerWord);
        for (int i = first; i < end; ++i) {
          v += static_cast<std::uint64_t>(centre[offsets[i]]) * weight[i];
        }
        key.w[word] = v;
      }
      return key;
    }
  }

  /// The robot's cell in map coordinates.
  core::Cell cell_of(const GridState& state, int robot) const { return to_cell(state.pos[robot]); }
  /// Padded index -> map cell.
  core::Cell to_cell(std::int32_t padded) const {
    return {padded % m_stride - m_delta, padded / m_stride - m_delta};
  }
  /// Map cell -> padded index.
  std::int32_t to_padded(core::Cell c) const {
    return (c.row + m_delta) * m_stride + (c.col + m_delta);
  }
  /// Width of the padded arrays.
  int stride() const { return m_stride; }

 private:
  static constexpr std::uint64_t kPow6[9] = {1, 6, 36, 216, 1296, 7776, 46656, 279936, 1679616};

  /// `K`, hidden from the optimiser so that x * K stays one multiply instead of the shift-and-add
  /// chain GCC expands it into (three to five instructions per multiply on the packing path).
  template <std::uint64_t K>
  static std::uint64_t opaque() {
    std::uint64_t k = K;
    asm("" : "+r"(k));
    return k;
  }

  /// The first N (< 8) bytes of `bytes` (cell types, lowest address first) as a base-6
  /// number, first cell most significant: three multiply-shift-mask rounds combine digit pairs,
  /// then pairs of pairs, then halves (SWAR), instead of n multiply-adds.
  template <int N>
  static std::uint64_t pack_row(std::uint64_t bytes) {
    static_assert(N >= 1 && N <= 7);
    std::uint64_t x = bytes << (8 * (8 - N));  // N digits, zeros in front
    x = ((x * opaque<1 + (6ull << 8)>()) >> 8) & 0x00ff00ff00ff00ffull;
    x = ((x * opaque<1 + (36ull << 16)>()) >> 16) & 0x0000ffff0000ffffull;
    return (x * opaque<1 + (1296ull << 32)>()) >> 32;
  }

  discretizer::GridMap m_map;
  std::vector<core::Cell> m_starts;
  std::vector<std::uint8_t> m_target;
  discretizer::LowerBounds m_bounds;
  int m_robots = 0;
  int m_delta = 0;
  int m_actions = 4;
  int m_stride = 0;
  int m_target_cells = 0;
  double m_new_cell = 10.0;
  double m_revisit = 1.0;
  std::vector<std::int32_t> m_window;   ///< padded offsets of the key cells, centre skipped
  std::vector<std::uint64_t> m_weight;  ///< power of 6 of each key cell within its word
  std::array<std::int32_t, kMaxActions> m_move{};  ///< padded offset of each action
  GridState m_initial;                             ///< the state reset() copies
};

}  // namespace fieldcov::env
