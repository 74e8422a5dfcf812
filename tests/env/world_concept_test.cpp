// The world concept (env/world.h): the worlds satisfy it, types that miss a member do not, and
// the end-of-episode bookkeeping (env/episode.h) reads any world through it.
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "core/scenario.h"
#include "env/episode.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/world.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

static_assert(CoverageWorld<GridWorld>);
static_assert(CoverageWorld<PhysicsCoverageWorld>);
static_assert(MetricWorld<PhysicsCoverageWorld>);
static_assert(!MetricWorld<GridWorld>);

// A world with every member the concept asks for, forwarding to a GridWorld; the types below
// each drop or break one member, and must not satisfy the concept.
struct Forwarding {
  using State = GridState;
  const GridWorld* w;
  int robots() const { return w->robots(); }
  int delta() const { return w->delta(); }
  int actions() const { return w->actions(); }
  void reset(State& s) const { w->reset(s); }
  bool step(State& s, std::span<const Action> a, std::span<double> r) const {
    return w->step(s, a, r);
  }
  bool is_done(const State& s) const { return w->is_done(s); }
  int covered(const State& s) const { return w->covered(s); }
  int target_cells() const { return w->target_cells(); }
  const discretizer::GridMap& map() const { return w->map(); }
  const std::vector<std::uint8_t>& target_mask() const { return w->target_mask(); }
  int stride() const { return w->stride(); }
  std::int32_t to_padded(core::Cell c) const { return w->to_padded(c); }
  core::Cell cell_of(const State& s, int i) const { return w->cell_of(s, i); }
  template <int W, int Cells>
  discretizer::ObsKey<W> observe(const State& s, int robot) const {
    return w->template observe<W, Cells>(s, robot);
  }
};
static_assert(CoverageWorld<Forwarding>);

struct NoStep : Forwarding {
  void step() = delete;  // hides Forwarding::step
};
static_assert(!EpisodeWorld<NoStep>);
static_assert(!CoverageWorld<NoStep>);

struct StepReturnsVoid : Forwarding {
  void step(State&, std::span<const Action>, std::span<double>) const {}
};
static_assert(!EpisodeWorld<StepReturnsVoid>);

struct NoObserve : Forwarding {
  void observe() const = delete;
};
static_assert(!Observing<NoObserve>);
static_assert(!CoverageWorld<NoObserve>);

struct NoCovered : Forwarding {
  void covered() const = delete;
};
static_assert(!CoverageCounts<NoCovered>);

struct NoState {
  int robots() const { return 1; }
  int delta() const { return 1; }
  int actions() const { return 4; }
};
static_assert(TeamShape<NoState>);
static_assert(!CoverageWorld<NoState>);

TEST(WorldConcept, FinishEpisodeStatsReadsAnyWorld) {
  const core::Scenario s = testing::paper_scenario();
  const GridWorld grid(s);
  const Forwarding fwd{&grid};
  GridState a, b;
  grid.reset(a);
  fwd.reset(b);
  const std::vector<Action> moves(static_cast<std::size_t>(grid.robots()), Action::Right);
  std::vector<double> r(moves.size());
  for (int k = 0; k < 3; ++k) {
    grid.step(a, moves, r);
    fwd.step(b, moves, r);
  }
  EpisodeStats via_grid, via_forwarding;
  finish_episode_stats(grid, a, false, via_grid);
  finish_episode_stats(fwd, b, false, via_forwarding);
  EXPECT_EQ(via_grid.steps, 3);
  EXPECT_EQ(via_grid.steps, via_forwarding.steps);
  EXPECT_EQ(via_grid.covered, via_forwarding.covered);
  EXPECT_GT(via_grid.covered, grid.robots());  // the starts and the cells moved onto
  EXPECT_EQ(via_grid.target, grid.target_cells());
  EXPECT_FALSE(via_grid.physics);  // no metrics hook
}

TEST(WorldConcept, FinishEpisodeStatsFillsPhysicsMetrics) {
  core::Scenario s = testing::paper_scenario();
  s.robots.count = 1;
  const PhysicsCoverageWorld world(s);
  PhysicsCoverageState state;
  world.reset(state);
  std::vector<Action> moves{Action::Right};
  std::vector<double> r(1);
  world.step(state, moves, r);
  EpisodeStats stats;
  finish_episode_stats(world, state, world.is_done(state), stats);
  EXPECT_TRUE(stats.physics);
  EXPECT_GT(stats.sim_time_s, 0.0);
  EXPECT_EQ(stats.sim_time_s, world.metrics(state).sim_time_s);
  EXPECT_EQ(stats.steps, 1);
}

}  // namespace
}  // namespace fieldcov::env
