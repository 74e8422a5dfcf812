#pragma once
// Training across generated layouts (`train --layouts K`): K worlds of one scenario's
// [field.random] generator, layout seeds first, first + 1, ..., first + K - 1, and a world
// wrapper that moves to the next layout at every reset, so the learner's own loop
// (learner::train_table) trains one table across them: episode e runs on layout (e - 1) mod K.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/layout.h"
#include "core/scenario.h"
#include "discretizer/grid_map.h"
#include "discretizer/observation.h"
#include "env/actions.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"

namespace fieldcov::app {

/// Most layouts one run may cycle through.
inline constexpr int kMaxLayouts = 100000;

/// Checks `--layouts K` against the scenario: K in 1..kMaxLayouts, and K > 1 only with a
/// [field.random] section. Throws core::InputError naming the flag.
void check_layouts(const core::Scenario& scenario, int layouts, const std::string& flag);

/// K worlds of generated layouts, cycled by reset(). The cycle position is the one mutable part
/// (a const world is reset by the learner); a LayoutCycle serves one training run at a time.
template <env::CoverageWorld World>
class LayoutCycle {
 public:
  using State = typename World::State;

  LayoutCycle(const core::Scenario& scenario, std::uint64_t first_seed, int count) {
    m_worlds.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
      m_worlds.emplace_back(core::with_layout_seed(scenario, first_seed + i));
  }

  /// Number of layouts.
  int size() const { return static_cast<int>(m_worlds.size()); }
  /// Layout i's world.
  const World& world(int i) const { return m_worlds[static_cast<std::size_t>(i)]; }
  /// The layout the next reset() moves to.
  int next() const { return m_next; }

  int robots() const { return m_worlds.front().robots(); }
  int delta() const { return m_worlds.front().delta(); }
  int actions() const { return m_worlds.front().actions(); }
  int target_cells() const { return current().target_cells(); }
  int covered(const State& s) const { return current().covered(s); }
  bool is_done(const State& s) const { return current().is_done(s); }
  auto metrics(const State& s) const requires requires(const World& w) { w.metrics(s); }
  { return current().metrics(s); }
  void reset(State& s) const {
    m_current = m_next;
    m_next = (m_next + 1) % size();
    current().reset(s);
  }
  bool step(State& s, std::span<const env::Action> a, std::span<double> r) const {
    return current().step(s, a, r);
  }
  template <int W, int Cells>
  discretizer::ObsKey<W> observe(const State& s, int robot) const {
    return current().template observe<W, Cells>(s, robot);
  }
  // What the learner's key makers read (learner/state_keys.h), of the current layout.
  const discretizer::GridMap& map() const { return current().map(); }
  const std::vector<std::uint8_t>& target_mask() const { return current().target_mask(); }
  int stride() const { return current().stride(); }
  std::int32_t to_padded(core::Cell c) const { return current().to_padded(c); }
  core::Cell cell_of(const State& s, int robot) const { return current().cell_of(s, robot); }
  /// The layout the current episode runs on (key makers that keep per-layout data watch it).
  int layout_index() const { return m_current; }

 private:
  const World& current() const { return m_worlds[static_cast<std::size_t>(m_current)]; }
  std::vector<World> m_worlds;
  mutable int m_current = 0;
  mutable int m_next = 0;
};

// A layout cycle is a world like any other (env/world.h): learner::train_table trains on it.
static_assert(env::CoverageWorld<LayoutCycle<env::GridWorld>>);
static_assert(env::CoverageWorld<LayoutCycle<env::PhysicsCoverageWorld>>);
static_assert(env::MetricWorld<LayoutCycle<env::PhysicsCoverageWorld>>);

/// Trains one table across the layouts of `cycle` (learner::train_table on the cycle). One
/// translation unit per world, so their instantiations compile in parallel.
learner::TrainResult train_on_layouts(const LayoutCycle<env::GridWorld>& cycle,
                                      const learner::TrainOptions& options,
                                      learner::AnyQTable& table,
                                      const learner::EpisodeCallback& on_episode);
learner::TrainResult train_on_layouts(const LayoutCycle<env::PhysicsCoverageWorld>& cycle,
                                      const learner::TrainOptions& options,
                                      learner::AnyQTable& table,
                                      const learner::EpisodeCallback& on_episode);

}  // namespace fieldcov::app
