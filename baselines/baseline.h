#pragma once
// The baseline policies behind one name, and the episode loop that runs them on either world:
//   frontier  nearest known uncovered cell, claimed (baselines/frontier.h)
//   planner   offline balanced regions and routes with full knowledge (baselines/planner.h)
// (`random`, the floor, is learner::random_episode_grid / random_episode_physics.)
//
// For an evaluation:   baselines::baseline_episode_grid(world, BaselineKind::Planner, max_steps)
// Step by step (videos, frames):
//   baselines::Baseline policy(kind);
//   world.reset(state); policy.reset(world, state);
//   while (!world.is_done(state)) { policy.act(world, state, actions); world.step(state, ...); }
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "baselines/frontier.h"
#include "baselines/planner.h"
#include "env/actions.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/episode.h"
#include "env/world.h"

namespace fieldcov::baselines {

/// The baseline policies.
enum class BaselineKind : std::uint8_t { Frontier, Planner };

/// "frontier" or "planner".
std::string_view baseline_name(BaselineKind kind);
/// Parses a baseline name; nullopt when unknown (the CLI reports the error).
std::optional<BaselineKind> parse_baseline(std::string_view name);

/// One of the baselines, for either world.
class Baseline {
 public:
  explicit Baseline(BaselineKind kind, PlannerOptions planner = {});

  BaselineKind kind() const { return m_kind; }

  /// Starts an episode of `world` from `state` (just reset by world.reset).
  template <env::CoverageWorld World>
  void reset(const World& world, const typename World::State& state) {
    std::visit([&](auto& p) { p.reset(world, state); }, m_policy);
  }
  /// One action per robot (out.size() == world.robots()) for the state's joint step.
  template <env::CoverageWorld World>
  void act(const World& world, const typename World::State& state, std::span<env::Action> out) {
    std::visit([&](auto& p) { p.act(world, state, out); }, m_policy);
  }

  /// The planner's plan (nullptr for the frontier).
  const Plan* plan() const;

 private:
  BaselineKind m_kind;
  std::variant<FrontierPolicy, PlannerPolicy> m_policy;
};

/// Called after every joint step of run_episode (videos, traces).
template <class State>
using StepCallback = std::function<void(const State&)>;

/// Runs one episode of `policy` on `world` from reset, at most `max_steps` joint steps. The stats
/// are filled as the learner's episode loop fills them (steps, reward summed over robots and steps,
/// covered, target, completed, and the physics metrics for worlds with a metrics hook); episode
/// is 1, epsilon 0 and q_states 0. `Policy` is Baseline, FrontierPolicy or PlannerPolicy.
/// `step` (optional) replaces world.step(state, actions, rewards), e.g. to observe the physics
/// steps inside a joint step for a video; it must do the same joint step.
template <env::CoverageWorld World, class Policy>
env::EpisodeStats run_episode(
    const World& world, Policy& policy, typename World::State& state, std::int64_t max_steps,
    const StepCallback<typename World::State>& on_step = {},
    const std::function<bool(typename World::State&, std::span<const env::Action>,
                             std::span<double>)>& step = {}) {
  const int n = world.robots();
  std::vector<env::Action> act(static_cast<std::size_t>(n));
  std::vector<double> reward(static_cast<std::size_t>(n));
  world.reset(state);
  policy.reset(world, state);
  env::EpisodeStats stats;
  stats.episode = 1;
  bool done = world.is_done(state);
  while (!done && state.steps < max_steps) {
    policy.act(world, state, act);
    done = step ? step(state, act, reward) : world.step(state, act, reward);
    for (double r : reward) stats.reward += r;
    if (on_step) on_step(state);
  }
  env::finish_episode_stats(world, state, done, stats);
  return stats;
}

/// One episode of the baseline `kind` on the grid world.
env::EpisodeStats baseline_episode_grid(const env::GridWorld& world, BaselineKind kind,
                                            std::int64_t max_steps);
/// One episode of the baseline `kind` on the physics world.
env::EpisodeStats baseline_episode_physics(const env::PhysicsCoverageWorld& world,
                                               BaselineKind kind, std::int64_t max_steps);

/// The same overloaded on the world, for code templated on it.
inline env::EpisodeStats baseline_episode(const env::GridWorld& world, BaselineKind kind,
                                              std::int64_t max_steps) {
  return baseline_episode_grid(world, kind, max_steps);
}
inline env::EpisodeStats baseline_episode(const env::PhysicsCoverageWorld& world,
                                              BaselineKind kind, std::int64_t max_steps) {
  return baseline_episode_physics(world, kind, max_steps);
}

}  // namespace fieldcov::baselines
