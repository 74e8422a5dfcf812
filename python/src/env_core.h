#pragma once
// The C++ side of the Python environments: one episode of either world (EnvCore) and K copies
// stepped on T threads (VectorCore). They hold the existing worlds (env/grid_world.h,
// env/physics_world.h) and call their reset / step; nothing of the simulator is copied here.
// What they add is reading a state out into flat arrays: each robot's (2 delta + 1)^2 window of
// cell types (centre = Robot), a mask of the moves the robot's window does not refuse, cells.
#include <array>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/layout.h"
#include "core/scenario.h"
#include "discretizer/observation.h"
#include "env/actions.h"
#include "env/grid_world.h"
#include "env/physics_world.h"

namespace fieldcov::python {

/// A scenario as the Python module holds it: the loaded spec, and where it came from.
struct LoadedScenario {
  core::Scenario scenario;
  std::string path;
  std::vector<core::Override> overrides;
};

/// Loads `path` with `overrides` (key, value) pairs, each reported as "--set key=value" in
/// messages; robots / delta (> 0) as the CLI's --robots / --delta. Throws core::InputError.
LoadedScenario load(const std::string& path,
                    const std::vector<std::pair<std::string, std::string>>& overrides,
                    int robots = 0, int delta = 0);

/// True when the scenario's field or starts depend on its layout seed ([field.random], or
/// robots.placement = "random"): then a reset with a seed draws that layout.
bool seeded_layout(const core::Scenario& scenario);

/// "grid" or "physics"; throws core::InputError naming `world` otherwise.
bool parse_world(const std::string& world);

/// Reads windows, masks and cells of any world's state.
template <class World>
struct Reader;

template <>
struct Reader<env::GridWorld> {
  static void window(const env::GridWorld& w, const env::GridState& s, int robot,
                     std::uint8_t* out) {
    if (w.noisy() || !s.know.empty()) {
      // What the robot senses is not the true cells: misread (sensing noise) or its own coverage
      // knowledge (limited communication). Read it as the learner does.
      constexpr int kWords = discretizer::key_words(discretizer::kMaxDelta);
      const std::vector<discretizer::CellType> cells =
          discretizer::decode(w.template observe<kWords>(s, robot), w.delta());
      std::memcpy(out, cells.data(), cells.size());
      return;
    }
    const int d = w.delta();
    const int stride = w.stride();
    const std::int32_t p = s.pos[robot];
    const discretizer::CellType* codes = s.codes.data();
    // The codes are bytes (CellType is a uint8_t enum), a window row is contiguous.
    static_assert(sizeof(discretizer::CellType) == 1);
    const int side = 2 * d + 1;
    for (int r = -d; r <= d; ++r, out += side) std::memcpy(out, codes + p + r * stride - d, side);
  }
};

template <>
struct Reader<env::PhysicsCoverageWorld> {
  static void window(const env::PhysicsCoverageWorld& w, const env::PhysicsCoverageState& s,
                     int robot, std::uint8_t* out) {
    std::array<discretizer::CellType, discretizer::key_cells(discretizer::kMaxDelta)> cells;
    const int n = discretizer::key_cells(w.delta());
    w.window(s, robot, std::span<discretizer::CellType>(cells.data(), static_cast<std::size_t>(n)));
    const int centre = n / 2;
    for (int i = 0; i < centre; ++i) *out++ = static_cast<std::uint8_t>(cells[i]);
    *out++ = static_cast<std::uint8_t>(discretizer::CellType::Robot);
    for (int i = centre; i < n; ++i) *out++ = static_cast<std::uint8_t>(cells[i]);
  }
};

/// The moves robot `robot`'s window (side `side`, centre at side / 2) does not refuse: the
/// neighbour is Uncovered, Covered or Unknown, and a diagonal cuts no Obstacle or OutOfBounds
/// corner (the grid world's rules, docs/rules.md, on what the robot sees).
void mask_from_window(const std::uint8_t* window, int side, int actions, std::uint8_t* mask);

/// One environment: a world, its state, and buffers of the last step.
template <class World>
class EnvCore {
 public:
  EnvCore(const LoadedScenario& s, std::optional<std::uint64_t> layout_seed);

  const World& world() const { return *m_world; }
  const typename World::State& state() const { return m_state; }
  const core::Scenario& scenario() const { return m_scenario; }
  int robots() const { return m_world->robots(); }
  int side() const { return 2 * m_world->delta() + 1; }

  /// Resets; with a seed and a seeded layout, first rebuilds the world on that layout.
  void reset(std::optional<std::uint64_t> layout_seed);
  /// One joint step; `actions` has robots() entries in 0..actions()-1 (checked by the caller).
  bool step(std::span<const env::Action> actions);
  /// The rewards of the last step.
  const std::vector<double>& rewards() const { return m_rewards; }
  /// Windows of every robot, robots() x side() x side() bytes.
  void observe(std::uint8_t* out) const {
    const int cells = side() * side();
    for (int i = 0; i < robots(); ++i) Reader<World>::window(*m_world, m_state, i, out + i * cells);
  }
  /// Episodes reset so far (the baselines re-plan when it changes).
  std::int64_t episode() const { return m_episode; }

 private:
  void build(std::optional<std::uint64_t> layout_seed);

  LoadedScenario m_loaded;
  core::Scenario m_scenario;  ///< as the world was built (with the layout seed applied)
  std::shared_ptr<const World> m_world;
  typename World::State m_state;
  std::vector<double> m_rewards;
  std::int64_t m_episode = 0;
};

/// Runs f(begin, end) over [0, n) split into `threads` contiguous parts, on a persistent pool
/// (the caller runs the first part).
class Pool {
 public:
  explicit Pool(int threads);
  ~Pool();
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  int threads() const { return m_threads; }
  void run(int n, const std::function<void(int, int)>& f);

 private:
  void worker(int index);
  int m_threads;
  std::vector<std::thread> m_workers;
  std::mutex m_mutex;
  std::condition_variable m_start, m_done;
  const std::function<void(int, int)>* m_job = nullptr;
  int m_n = 0;
  std::uint64_t m_generation = 0;
  int m_pending = 0;
  bool m_stop = false;
};

/// K copies of a world, stepped together. Buffers are written in place (the module hands them
/// to Python as numpy arrays without copying).
template <class World>
class VectorCore {
 public:
  VectorCore(const LoadedScenario& s, int copies, int threads, std::int64_t max_steps);

  int copies() const { return static_cast<int>(m_states.size()); }
  int robots() const { return m_robots; }
  int side() const { return m_side; }
  int actions() const { return m_actions; }
  const World& world(int k) const { return *m_worlds[static_cast<std::size_t>(k)]; }
  const typename World::State& state(int k) const { return m_states[static_cast<std::size_t>(k)]; }

  /// Resets every copy; with seeds (one per copy) and a seeded layout, copy k draws the layout of
  /// seeds[k]. Fills the observation buffer.
  void reset(const std::vector<std::uint64_t>* seeds);
  /// One step of every copy: a copy that terminated or was truncated at the previous step is
  /// reset instead (its actions ignored, reward 0, terminated = truncated = false: Gymnasium's
  /// next-step autoreset). `actions` is copies() x robots() action indices, already checked.
  void step(const std::int64_t* actions);

  // The buffers, written by reset and step.
  std::vector<std::uint8_t> observations;  ///< K x N x S x S
  std::vector<double> rewards;             ///< K x N
  std::vector<std::uint8_t> terminations;  ///< K
  std::vector<std::uint8_t> truncations;   ///< K
  std::vector<std::int32_t> cells;         ///< K x N x 2 (col, row)
  std::vector<std::int32_t> covered;       ///< K
  std::vector<std::int64_t> steps;         ///< K: joint steps of the copy's episode
  std::vector<std::int64_t> episodes;      ///< K: episodes begun (1 after reset)

 private:
  void fill(int k);
  void reset_copy(int k);

  LoadedScenario m_loaded;
  std::vector<std::shared_ptr<const World>> m_worlds;
  std::vector<typename World::State> m_states;
  std::vector<std::uint8_t> m_needs_reset;
  std::int64_t m_max_steps;
  int m_robots = 0, m_side = 0, m_actions = 4;
  Pool m_pool;
};

}  // namespace fieldcov::python
