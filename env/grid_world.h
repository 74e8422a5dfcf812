#pragma once
// The paper's grid world with the authors' exact rules (docs/rules.md):
// sequential moves in robot order, refused moves into walls, obstacles and occupied cells,
// rewards by visit count, coverage, termination, observation after the joint step.
//
// GridWorld is the fixed spec (built once from a Scenario); GridState is all that changes.
// The cell arrays are padded by delta cells of OutOfBounds on every side, so an observation
// window never needs a bounds check.
//
// Noise (issue 15, core::NoiseSpec; docs/scenario-format.md [noise]). Sensing noise
// ([noise.sensing], stream "noise.sensing"): at every sensing (reset, and after every joint step)
// one uniform per robot and window cell (robot order, key order) decides its misread, as in the
// physics world (env/sensing_noise.h); observe() returns the misread window, while moves, rewards
// and coverage follow the true cells. Slip (noise.actuation.slip, stream "noise.actuation"): per
// surviving robot and joint step, one uniform in robot order; below slip, the robot's move does not
// happen (it stays, is scored on its own cell, and counts as idle, not as a refused move).
// noise.actuation.velocity has no grid meaning (no effect); localisation noise is refused. The
// streams are seeded at each reset from the scenario's seed and the state's resets so far
// (physics::noise_seed, as the physics world), so a resumed training run, which continues the
// count, draws as the uninterrupted one.
#include <array>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "discretizer/grid_map.h"
#include "discretizer/observation.h"
#include "env/actions.h"
#include "env/knowledge.h"
#include "env/realism.h"
#include "env/sensing_noise.h"
#include "env/task.h"
#include "env/world.h"

namespace fieldcov::env {

/// Everything that changes during a grid-world episode. Copyable (snapshots, replays).
struct GridState {
  std::vector<discretizer::CellType>
      codes;  ///< per padded cell (+8 slack bytes); a robot's cell reads Robot
  std::vector<std::int32_t> visits;        ///< per padded cell; covered <=> visits > 0
  std::vector<std::uint16_t> first_robot;  ///< per padded cell: 1 + robot that covered it, or 0
  std::vector<std::int32_t> pos;           ///< per robot: padded cell index
  /// Window strips, kept for radius 1 and 2 only (empty beyond): entry kStripSlack + p holds,
  /// for padded cell p, the base-6 value of the 2 delta + 1 cells starting at p, the first most
  /// significant (one row of a window). The observation reads a window's rows from these instead
  /// of its cells; step() keeps them in step with `codes`. kStripSlack entries before and after
  /// let an 8-lane update start up to 2 delta + 1 cells before the array and end beyond it.
  std::vector<std::uint16_t> strips;
  static constexpr int kStripSlack = 8;
  std::int64_t steps = 0;      ///< joint steps taken
  std::int32_t uncovered = 0;  ///< reachable free cells not yet covered
  bool done = false;

  // Issue 15 (env/realism.h): empty or zero unless [failures], [communication], [metrics] or
  // [noise] is on.
  std::uint64_t resets = 0;           ///< resets of this state (kept by reset: the noise streams)
  std::vector<std::int64_t> fail_at;  ///< per robot: joint step after which it fails
  std::vector<std::uint8_t> failed;   ///< per robot: 1 once failed (empty: failures off)
  std::int32_t failures = 0;          ///< robots failed
  std::int32_t lost = 0;              ///< uncovered target cells the survivors cannot reach
  /// Communication: per robot, per padded cell (robot-major): 1 when it knows the cell covered
  /// (empty: infinite range).
  std::vector<std::uint8_t> know;
  KnowledgeLog know_log;  ///< what each robot learned itself, for merges of what changed
  StudyMetrics study;     ///< study metrics (empty unless detail)
  /// The noise streams, empty without noise (out of line: a stream's state is 2.5 KB, and every
  /// reset copies the state): [kSensing] "noise.sensing", [kActuation] "noise.actuation".
  std::vector<core::Rng> noise_rng;
  static constexpr std::size_t kSensing = 0;
  static constexpr std::size_t kActuation = 1;
  std::vector<double> misread;  ///< per robot, per window cell: this sensing's draw (sensing noise)

  bool operator==(const GridState&) const = default;
};

/// Options of a grid world beyond the scenario (the CLI's shorthands override the scenario).
struct GridWorldConfig {
  int robots = 0;  ///< 0: take robots.count from the scenario
  int delta = 0;   ///< 0: take sensing.radius from the scenario
  /// Limited communication merges every cell of every group member each joint step (the
  /// original merge_knowledge), not only what changed: the same results, slower. A reference
  /// for tests and benchmarks.
  bool full_merge = false;
};

/// The fixed part of a grid world.
class GridWorld : public CoverageTask {
 public:
  using State = GridState;

  /// Builds the world; throws core::InputError when the scenario cannot be run in the grid world.
  explicit GridWorld(const core::Scenario& scenario, GridWorldConfig config = {});

  /// Puts `state` at the start of an episode: robots on their start cells, starts covered with
  /// visit count 1, everything else uncovered.
  void reset(GridState& state) const;

  /// One joint step with one action per robot; writes one reward per robot. Returns done.
  /// (Defined below, inline: it is the learner's hot path.)
  [[gnu::always_inline]] bool step(GridState& state, std::span<const Action> actions,
                                   std::span<double> rewards) const;

  /// True when every target cell is covered.
  bool is_done(const GridState& state) const { return state.done; }
  /// Target cells covered so far.
  int covered(const GridState& state) const {
    return m_target_cells - state.uncovered - state.lost;
  }
  /// Whether any of failures, limited communication or detailed metrics is on (the episode's
  /// study metrics are reported).
  bool detailed() const { return m_detail; }
  /// Whether sensing noise or slip is on (a greedy episode is then not a function of the cells).
  bool noisy() const { return m_noisy; }
  /// Whether a greedy episode's future is a function of the robots' cells and the coverage alone:
  /// no noise draws, no failures still to come, no per-robot knowledge still spreading. Only then
  /// may the cycle watch of greedy episodes (learner/qlearning.h) stop an episode whose cells
  /// repeat.
  bool cells_decide() const { return !m_noisy && !m_comm && !m_failure.enabled(); }
  /// Whether step() takes the full-featured path (step_detail), not the paper's fast one:
  /// detailed() or noisy().
  bool slow_path() const { return m_slow; }

  /// The packed observation of robot `robot` in `state`. `Cells` > 0 fixes the number of key
  /// cells at compile time (it must equal discretizer::key_cells(delta())): windows of up to
  /// 5 x 5 are then read a row at a time from the state's strips, larger ones cell by cell.
  template <int W, int Cells = 0>
  [[gnu::always_inline]] discretizer::ObsKey<W> observe(const GridState& state, int robot) const {
    if (m_window_detail) [[unlikely]] {
      return observe_known<W>(state, robot);
    }
    if constexpr (Cells == 8 || Cells == 24) {
      // Incremental: the window's rows are maintained strip values (see GridState::strips),
      // so a key is 2 delta + 1 loads and independent multiply-adds.
      constexpr int kDelta = Cells == 8 ? 1 : 2;
      constexpr int kSide = 2 * kDelta + 1;
      const std::int32_t p = state.pos[robot];
      const std::uint16_t* row =
          state.strips.data() + GridState::kStripSlack + p - kDelta * m_stride - kDelta;
      // The centre row's strip holds the robot itself (Robot) as its middle digit: cut it out.
      // strip = high * 6^(delta+1) + Robot * 6^delta + low, the centre row without it is
      // high * 6^delta + low.
      constexpr std::uint32_t kMid = kPow6[kDelta];
      const std::uint32_t middle = row[kDelta * m_stride];
      const std::uint32_t high = middle / (6 * kMid);
      const std::uint32_t centre = middle - high * (5 * kMid) -
                                   static_cast<std::uint32_t>(discretizer::CellType::Robot) * kMid;
      // Rows above the centre, then the centre row, then rows below, as a short multiply tree.
      auto rows = [&](int first, int last) {
        std::uint64_t v = 0;
        for (int r = first; r < last; ++r) v = v * kPow6[kSide] + row[r * m_stride];
        return v;
      };
      const std::uint64_t above = rows(0, kDelta);
      const std::uint64_t below = rows(kDelta + 1, kSide);
      const std::uint64_t v = (above * kPow6[kSide - 1] + centre) * kPow6[kSide * kDelta] + below;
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
  /// step() with failures, communication and the study metrics (grid_world.cpp).
  bool step_detail(GridState& state, std::span<const Action> actions,
                   std::span<double> rewards) const;
  /// reset()'s part for them: the noise streams, the failure schedule, knowledge, metrics.
  void reset_detail(GridState& state, std::uint64_t resets) const;
  /// Fails the robots due after the state's joint step; recomputes the reachable targets.
  void apply_failures(GridState& state) const;
  /// Merges the knowledge of robots within range; counts messages and bytes.
  void communicate(GridState& state) const;
  /// Draws this sensing's misreads (sensing noise).
  void sense(GridState& state) const;
  /// observe() from the robot's own coverage knowledge (limited communication), then misread
  /// (sensing noise).
  template <int W>
  discretizer::ObsKey<W> observe_known(const GridState& state, int robot) const {
    std::array<discretizer::CellType, discretizer::key_cells(discretizer::kMaxDelta)> cells{};
    const std::size_t n = m_window.size();
    const std::int32_t p = state.pos[robot];
    for (std::size_t k = 0; k < n; ++k) cells[k] = state.codes[p + m_window[k]];
    if (m_comm) {
      const std::uint8_t* know =
          state.know.data() + static_cast<std::size_t>(robot) * state.visits.size();
      for (std::size_t k = 0; k < n; ++k) {
        const discretizer::CellType t = cells[k];
        if (t == discretizer::CellType::Covered || t == discretizer::CellType::Uncovered) {
          cells[k] = know[p + m_window[k]] ? discretizer::CellType::Covered
                                           : discretizer::CellType::Uncovered;
        }
      }
    }
    if (m_sensing_noise) {
      const double* u = state.misread.data() + static_cast<std::size_t>(robot) * n;
      for (std::size_t k = 0; k < n; ++k) cells[k] = misread_cell(m_sensing, cells[k], u[k]);
    }
    return discretizer::pack<W>(std::span<const discretizer::CellType>(cells.data(), n));
  }

  static constexpr std::array<std::uint64_t, 25> kPow6 = [] {
    std::array<std::uint64_t, 25> p{};
    p[0] = 1;
    for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 6;
    return p;
  }();

  /// Eight 16-bit lanes (one SSE register): the strips a cell's change touches, updated at once.
  using Lanes = std::uint16_t __attribute__((vector_size(16)));

  static void add_lanes(std::uint16_t* at, Lanes add) {
    Lanes v;
    std::memcpy(&v, at, sizeof(v));
    v += add;
    std::memcpy(at, &v, sizeof(v));
  }
  /// Recomputes every strip from the codes (the initial state).
  void build_strips(GridState& state) const;

  int m_stride = 0;
  std::vector<std::int32_t> m_window;   ///< padded offsets of the key cells, centre skipped
  std::vector<std::uint64_t> m_weight;  ///< power of 6 of each key cell within its word
  std::array<std::int32_t, kMaxActions> m_move{};  ///< padded offset of each action
  bool m_strips = false;                           ///< strips kept (delta <= 2)
  /// Largest change of a cell's type code.
  static constexpr int kMaxChange = discretizer::kCellTypes - 1;
  /// Per change c of a cell's code (index c + kMaxChange): lane j is c x the cell's weight in the
  /// strip starting 2 delta - j cells before it (mod 2^16: the strips' values stay in range, so
  /// the wrap-around of a negative change cancels).
  std::array<Lanes, 2 * kMaxChange + 1> m_strip_change{};
  /// Indices into m_strip_change: a robot leaving its cell (Robot -> Covered), and entering a
  /// cell of code t (t -> Robot) at kEnter - t.
  static constexpr int kLeave = kMaxChange + static_cast<int>(discretizer::CellType::Covered) -
                                static_cast<int>(discretizer::CellType::Robot);
  static constexpr int kEnter = kMaxChange + static_cast<int>(discretizer::CellType::Robot);
  GridState m_initial;  ///< the state reset() copies
  // Issue 15 (env/realism.h).
  bool m_slow = false;           ///< step_detail: m_detail or m_noisy
  bool m_detail = false;         ///< failures, limited communication or detailed metrics
  bool m_comm = false;           ///< limited communication range
  bool m_full_merge = false;     ///< GridWorldConfig::full_merge
  bool m_window_detail = false;  ///< observe_known: m_comm or m_sensing_noise
  // Noise (see the top of this file).
  bool m_noisy = false;          ///< sensing noise or slip
  bool m_sensing_noise = false;  ///< [noise.sensing] on
  core::SensingNoise m_sensing;  ///< its levels
  double m_slip = 0.0;           ///< noise.actuation.slip
  std::uint64_t m_seed = 0;      ///< the scenario's seed (the noise streams')
  FailureModel m_failure;        ///< the failure schedule
  double m_range = 0.0;          ///< communication range, cells
  bool m_line_of_sight = false;
};

inline bool GridWorld::step(GridState& state, std::span<const Action> actions,
                            std::span<double> rewards) const {
  FIELDCOV_ASSERT(static_cast<int>(actions.size()) == m_robots);
  FIELDCOV_ASSERT(static_cast<int>(rewards.size()) == m_robots);
  if (m_slow) [[unlikely]] {
    return step_detail(state, actions, rewards);
  }
  // Locals: the byte stores to the codes would otherwise make the compiler reload every member.
  discretizer::CellType* const codes = state.codes.data();
  // strips + p: the first of the strips holding cell p (2 delta cells before it).
  std::uint16_t* const strips =
      m_strips ? state.strips.data() + GridState::kStripSlack - 2 * m_delta : nullptr;
  std::int32_t* const pos = state.pos.data();
  const int robots = m_robots;
  // 1. Moves in robot order: robots that moved already are at their new cell. Branch-free
  // (whether a move is refused is unpredictable): a refused move writes back what was there.
  for (int i = 0; i < robots; ++i) {
    const int a = static_cast<int>(actions[i]);
    const std::int32_t from = pos[i];
    const std::int32_t to = from + m_move[a];
    // Free cells are Uncovered or Covered; Obstacle, Robot and OutOfBounds refuse the move.
    const discretizer::CellType entered = codes[to];
    bool moves = entered <= discretizer::CellType::Covered;
    if (a >= 4) {
      // A diagonal may not cut an obstacle's (or the field edge's) corner.
      const discretizer::CellType side_col = codes[from + kActionDCol[a]];
      const discretizer::CellType side_row = codes[from + kActionDRow[a] * m_stride];
      moves = moves && side_col != discretizer::CellType::Obstacle &&
              side_col != discretizer::CellType::OutOfBounds &&
              side_row != discretizer::CellType::Obstacle &&
              side_row != discretizer::CellType::OutOfBounds;
    }
    // The cell a robot stood on is always covered; the one it enters becomes Robot.
    if (strips != nullptr) {
      // A refused move adds the change-0 lanes (zeros): the index, not the lanes, is selected.
      const int change_from = (kLeave - kMaxChange) * static_cast<int>(moves);
      const int change_to =
          (kEnter - kMaxChange - static_cast<int>(entered)) * static_cast<int>(moves);
      add_lanes(strips + from, m_strip_change[kMaxChange + change_from]);
      add_lanes(strips + to, m_strip_change[kMaxChange + change_to]);
    }
    // Arithmetic, not `moves ? ... : ...`, which GCC compiles to a branch.
    const int stays = 1 - static_cast<int>(moves);
    constexpr int kCovered = static_cast<int>(discretizer::CellType::Covered);
    constexpr int kRobot = static_cast<int>(discretizer::CellType::Robot);
    codes[from] = static_cast<discretizer::CellType>(kCovered + (kRobot - kCovered) * stays);
    codes[to] =
        static_cast<discretizer::CellType>(kRobot + (static_cast<int>(entered) - kRobot) * stays);
    pos[i] = from + ((to - from) & -static_cast<std::int32_t>(moves));
  }
  // 2. Rewards in robot order, each at the robot's cell after the moves; 3. coverage.
  std::int32_t* const visits = state.visits.data();
  std::uint16_t* const first_robot = state.first_robot.data();
  std::int32_t uncovered = state.uncovered;
  for (int i = 0; i < robots; ++i) {
    const std::int32_t p = pos[i];
    const std::int32_t v = visits[p];
    const int fresh = v == 0;
    // Arithmetic, not a select GCC would turn into a branch. Exact: a fresh cell has v = 0, so
    // this is m_new_cell - 0; any other cell gets 0 - m_revisit * v.
    rewards[i] = m_new_cell * fresh - m_revisit * v;
    // An uncovered cell has no first robot yet (0).
    first_robot[p] = static_cast<std::uint16_t>(first_robot[p] + (i + 1) * fresh);
    uncovered -= fresh;
    visits[p] = v + 1;
  }
  state.uncovered = uncovered;
  ++state.steps;
  state.done = uncovered == 0;
  return state.done;
}

}  // namespace fieldcov::env

namespace fieldcov::env {
// The world the learner and baselines are written against (env/world.h).
static_assert(CoverageWorld<GridWorld>);
static_assert(!MetricWorld<GridWorld>);
}  // namespace fieldcov::env
