#pragma once
// One episode of a Q-table watched from outside: a world wrapper with a hook after reset and
// after every joint step (and, in the physics world, after every physics step inside one), so
// that the learner's own episode loop drives videos, coverage maps and benchmarks: the watched
// episode is exactly the episode eval would have run. The hooks are type-erased and the
// episode is compiled once per world (observed_episode_grid.cpp, observed_episode_physics.cpp),
// not once per caller's lambda.
#include <cstdint>
#include <functional>
#include <span>
#include <type_traits>
#include <vector>

#include "core/rng.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"

namespace fieldcov::app {

/// A hook that watches a world's state.
template <class World>
using StateFn = std::function<void(const typename World::State&)>;

/// `world` with on_state(state) after reset and every joint step, and (physics world, when not
/// null) on_physics_step(state) after every physics step.
template <env::CoverageWorld World>
struct RecordingWorld {
  using State = typename World::State;
  const World& world;
  const StateFn<World>& on_state;
  const StateFn<World>* on_physics_step;  // physics world only; nullptr: none

  int robots() const { return world.robots(); }
  int actions() const { return world.actions(); }
  int target_cells() const { return world.target_cells(); }
  int covered(const State& s) const { return world.covered(s); }
  bool is_done(const State& s) const { return world.is_done(s); }
  auto metrics(const State& s) const requires requires { world.metrics(s); }
  { return world.metrics(s); }
  void reset(State& s) const {
    world.reset(s);
    on_state(s);
  }
  bool step(State& s, std::span<const env::Action> a, std::span<double> r) const {
    bool done = false;
    if constexpr (std::is_same_v<World, env::PhysicsCoverageWorld>) {
      if (on_physics_step) {
        done = world.step(s, a, r, [this](const State& st) { (*on_physics_step)(st); });
      } else {
        done = world.step(s, a, r);
      }
    } else {
      done = world.step(s, a, r);
    }
    on_state(s);
    return done;
  }
  template <int W, int Cells>
  discretizer::ObsKey<W> observe(const State& s, int robot) const {
    return world.template observe<W, Cells>(s, robot);
  }
  // What the key makers of the other state designs read (learner/state_keys.h).
  int delta() const { return world.delta(); }
  const discretizer::GridMap& map() const { return world.map(); }
  const std::vector<std::uint8_t>& target_mask() const { return world.target_mask(); }
  std::int32_t to_padded(core::Cell c) const { return world.to_padded(c); }
  int stride() const { return world.stride(); }
  core::Cell cell_of(const State& s, int robot) const { return world.cell_of(s, robot); }
};

// The recorder's world is a coverage world like any other (env/world.h).
static_assert(env::CoverageWorld<RecordingWorld<env::GridWorld>>);
static_assert(env::MetricWorld<RecordingWorld<env::PhysicsCoverageWorld>>);

/// One episode of `table` at `epsilon` without learning, calling on_state(state) after reset and
/// after each joint step, and on_physics_step(state) after each physics step (physics world).
learner::EpisodeStats observed_episode(const env::GridWorld& world, learner::AnyQTable& table,
                                       core::Rng& rng, double epsilon, std::int64_t max_steps,
                                       const StateFn<env::GridWorld>& on_state);
learner::EpisodeStats observed_episode(
    const env::PhysicsCoverageWorld& world, learner::AnyQTable& table, core::Rng& rng,
    double epsilon, std::int64_t max_steps, const StateFn<env::PhysicsCoverageWorld>& on_state,
    const StateFn<env::PhysicsCoverageWorld>* on_physics_step = nullptr);

}  // namespace fieldcov::app
