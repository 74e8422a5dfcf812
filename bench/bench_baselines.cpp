// The baselines' joint step on large generated fields: sides 64, 128 and 256 with 10% random
// single-cell obstacles ([field.random], connected), N = 16 and 32 robots placed at random, the
// grid world, one thread. An iteration is one whole episode (from reset to full coverage), so the
// mean over all its phases is measured; `s_per_step` is the time per joint step (policy and world
// step), `steps` the episode's joint steps.
//   BM_Frontier           the frontier baseline (baselines/frontier.h)
//   BM_FrontierReference  the full-field implementation it replaced (tests/baselines/reference/),
//                         the "before" of issue 13; slow: 256 x 256 with N = 32 takes minutes
//   BM_PlannerExecution   the planner's execution of a plan made once before timing
// e.g. build/bench/bench_baselines --benchmark_filter='BM_Frontier/'
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "baselines/baseline.h"
#include "baselines/frontier.h"
#include "baselines/planner.h"
#include "baselines/reference/frontier.h"
#include "core/scenario.h"
#include "env/grid_world.h"

namespace {

using fieldcov::baselines::run_episode;

/// A walled side x side field with side^2 / 10 single obstacles and `robots` random starts.
fieldcov::core::Scenario generated_field(int side, int robots) {
  const std::string s = std::to_string(side);
  const std::string text = "name = \"scale\"\n[field.random]\ncols = " + s + "\nrows = " + s +
                           "\nobstacles = " + std::to_string(side * side / 10) +
                           "\n[robots]\ncount = " + std::to_string(robots) + "\n";
  return fieldcov::core::load_scenario_string(text, "scale.toml");
}

/// Whole episodes of `Policy` (made by `make`), timed per joint step.
template <class Make>
void episodes(benchmark::State& st, Make make) {
  const fieldcov::env::GridWorld world(
      generated_field(static_cast<int>(st.range(0)), static_cast<int>(st.range(1))));
  const std::int64_t cap = 40 * static_cast<std::int64_t>(world.target_cells());
  auto policy = make(world);
  std::int64_t steps = 0;
  std::int64_t last = 0;
  for (auto _ : st) {
    fieldcov::env::GridState state;
    const fieldcov::env::EpisodeStats e = run_episode(world, policy, state, cap);
    steps += e.steps;
    last = e.steps;
    if (!e.completed) st.SkipWithError("the episode did not complete");
  }
  st.counters["s_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["steps"] = static_cast<double>(last);
}

void BM_Frontier(benchmark::State& st) {
  episodes(st,
           [](const fieldcov::env::GridWorld&) { return fieldcov::baselines::FrontierPolicy(); });
}

void BM_FrontierReference(benchmark::State& st) {
  episodes(st, [](const fieldcov::env::GridWorld&) {
    return fieldcov::baselines::reference::FrontierPolicy();
  });
}

void BM_PlannerExecution(benchmark::State& st) {
  episodes(st, [](const fieldcov::env::GridWorld& world) {
    fieldcov::baselines::PlannerPolicy p;
    fieldcov::env::GridState state;
    world.reset(state);
    p.reset(world, state);  // plans; run_episode's resets keep the plan
    return p;
  });
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int side : {64, 128, 256}) {
    for (int robots : {16, 32}) b->Args({side, robots});
  }
  b->ArgNames({"side", "robots"})->Unit(benchmark::kMillisecond)->Iterations(1);
}

BENCHMARK(BM_Frontier)->Apply(sizes);
BENCHMARK(BM_FrontierReference)->Apply(sizes);
BENCHMARK(BM_PlannerExecution)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
