#pragma once
// What the exact-match tests share (execution_match_test.cpp, execution_match_slow_test.cpp):
// the policies of baselines/ run side by side with their reference copies (reference/, the
// full-field implementation they replaced), on one world state, comparing every robot's action
// at every joint step, then the final EpisodeStats of each run alone.
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "baselines/baseline.h"
#include "baselines/frontier.h"
#include "baselines/planner.h"
#include "baselines/reference/frontier.h"
#include "baselines/reference/planner.h"
#include "env/episode.h"

namespace fieldcov::baselines::testing {

/// The reference planner execution fed a given plan (the one the new policy made), so both
/// executions run one plan.
class ReferencePlanner {
 public:
  explicit ReferencePlanner(const Plan& plan) : m_plan(plan) {}
  template <class World>
  void reset(const World& world, const typename World::State& state) {
    const Field field = reference::make_field(world);
    View view;
    reference::read_view(world, state, field, view);
    m_policy.begin(field, view, m_plan);
  }
  template <class World>
  void act(const World& world, const typename World::State& state, std::span<env::Action> out) {
    m_policy.act(world, state, out);
  }

 private:
  Plan m_plan;
  reference::PlannerPolicy m_policy;
};

/// Both policies on one state: act() returns the new policy's actions and records the first joint
/// step where the reference chose differently (and, for the frontier, the goals).
template <class New, class Ref>
class Lockstep {
 public:
  Lockstep(New& fresh, Ref& ref) : m_new(fresh), m_ref(ref) {}
  template <class World>
  void reset(const World& world, const typename World::State& state) {
    m_new.reset(world, state);
    m_ref.reset(world, state);
  }
  template <class World>
  void act(const World& world, const typename World::State& state, std::span<env::Action> out) {
    m_new.act(world, state, out);
    m_other.resize(out.size());
    m_ref.act(world, state, std::span<env::Action>(m_other));
    ++m_steps;
    if (!m_mismatch.empty()) return;
    std::ostringstream s;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i] != m_other[i]) {
        s << "joint step " << state.steps << ", robot " << i << ": action "
          << static_cast<int>(out[i]) << ", the reference's " << static_cast<int>(m_other[i])
          << "; ";
      }
    }
    if constexpr (requires { m_new.goals(); }) {
      if (m_new.goals() != m_ref.goals()) s << "joint step " << state.steps << ": goals differ; ";
    }
    m_mismatch = s.str();
  }
  /// Empty when every step matched.
  const std::string& mismatch() const { return m_mismatch; }
  std::int64_t steps() const { return m_steps; }

 private:
  New& m_new;
  Ref& m_ref;
  std::vector<env::Action> m_other;
  std::string m_mismatch;
  std::int64_t m_steps = 0;
};

inline void expect_same_stats(const env::EpisodeStats& a, const env::EpisodeStats& b,
                              const std::string& what) {
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.reward, b.reward) << what;
  EXPECT_EQ(a.covered, b.covered) << what;
  EXPECT_EQ(a.target, b.target) << what;
  EXPECT_EQ(a.completed, b.completed) << what;
  EXPECT_EQ(a.physics, b.physics) << what;
  EXPECT_EQ(a.sim_time_s, b.sim_time_s) << what;
  EXPECT_EQ(a.collisions, b.collisions) << what;
  EXPECT_EQ(a.energy_j, b.energy_j) << what;
  EXPECT_EQ(a.failed_primitives, b.failed_primitives) << what;
}

/// The frontier and its reference on `world` for at most `max_steps` joint steps: every action of
/// every step, the goals, the known map at the end and the EpisodeStats. Returns the steps run.
template <class World>
std::int64_t expect_frontier_matches(const World& world, std::int64_t max_steps,
                                     const std::string& what) {
  FrontierPolicy fresh;
  reference::FrontierPolicy ref;
  Lockstep<FrontierPolicy, reference::FrontierPolicy> both(fresh, ref);
  typename World::State state;
  const env::EpisodeStats lockstep = run_episode(world, both, state, max_steps);
  EXPECT_EQ(both.mismatch(), "") << what;
  EXPECT_EQ(fresh.known(), ref.known()) << what;
  FrontierPolicy alone;
  reference::FrontierPolicy ref_alone;
  typename World::State s1, s2;
  const env::EpisodeStats a = run_episode(world, alone, s1, max_steps);
  const env::EpisodeStats b = run_episode(world, ref_alone, s2, max_steps);
  expect_same_stats(a, b, what + " (frontier, each alone)");
  expect_same_stats(a, lockstep, what + " (frontier, alone and side by side)");
  return both.steps();
}

/// The same for the planner's execution, both fed the plan the new policy makes with `options`
/// (unbalanced plans, balance_routes off, leave robots to help each other).
template <class World>
std::int64_t expect_planner_matches(const World& world, std::int64_t max_steps,
                                    const std::string& what, const PlannerOptions& options = {}) {
  PlannerPolicy fresh(options);
  typename World::State state;
  world.reset(state);
  fresh.reset(world, state);  // plans
  const Plan plan = fresh.plan();
  ReferencePlanner ref(plan);
  Lockstep<PlannerPolicy, ReferencePlanner> both(fresh, ref);
  const env::EpisodeStats lockstep = run_episode(world, both, state, max_steps);
  EXPECT_EQ(both.mismatch(), "") << what;
  ReferencePlanner ref_alone(plan);
  typename World::State s1, s2;
  const env::EpisodeStats a = run_episode(world, fresh, s1, max_steps);  // the plan is kept
  const env::EpisodeStats b = run_episode(world, ref_alone, s2, max_steps);
  expect_same_stats(a, b, what + " (planner, each alone)");
  expect_same_stats(a, lockstep, what + " (planner, alone and side by side)");
  return both.steps();
}

}  // namespace fieldcov::baselines::testing
