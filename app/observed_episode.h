#pragma once
// One episode of a Q-table watched from outside: a world wrapper with a hook after reset and
// after every joint step (and, in the physics world, after every physics step inside one), so
// that the learner's own episode loop drives videos, coverage maps and benchmarks: the watched
// episode is exactly the episode eval would have run.
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "core/rng.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/world.h"
#include "learner/designs.h"
#include "learner/qtable.h"

namespace fieldcov::app {

/// `world` with on_state(state) after reset and every joint step, and (physics world, when not
/// null) on_physics_step(state) after every physics step.
template <env::CoverageWorld World, class F, class G>
struct RecordingWorld {
  using State = typename World::State;
  const World& world;
  F& on_state;
  G* on_physics_step;  // physics world only; nullptr: none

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

struct NoHook {
  template <class S>
  void operator()(const S&) const {}
};

// The recorder's world is a coverage world like any other (env/world.h).
template <env::CoverageWorld World>
using StateHook = void (*)(const typename World::State&);
static_assert(
    env::CoverageWorld<RecordingWorld<env::GridWorld, StateHook<env::GridWorld>, NoHook>>);
static_assert(env::MetricWorld<RecordingWorld<env::PhysicsCoverageWorld,
                                              StateHook<env::PhysicsCoverageWorld>, NoHook>>);

// One episode of `table` at `epsilon` without learning, calling on_state(state) after reset and
// after each joint step, and on_physics_step(state) after each physics step (physics world).
template <env::CoverageWorld World, class F, class G = NoHook>
learner::EpisodeStats observed_episode(const World& world, learner::AnyQTable& table,
                                       core::Rng& rng, double epsilon, std::int64_t max_steps,
                                       F&& on_state, G* on_physics_step = nullptr) {
  RecordingWorld<World, std::remove_reference_t<F>, G> rw{world, on_state, on_physics_step};
  return learner::evaluate_table(rw, table, rng, epsilon, max_steps);
}

}  // namespace fieldcov::app
