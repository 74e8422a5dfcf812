// The cost of issue 15's communication model and study metrics per joint step (env/realism.h):
// 64 robots on the large office field (scenarios/large/office-128.toml, 128 x 128 cells), random
// cardinal actions from a fixed stream, the same actions in every case. An iteration is one joint
// step of the world (no policy), so the figure is the world's own cost.
//   BM_GridStep/0  ideal: the paper's fast step (infinite range, no metrics)
//   BM_GridStep/1  [metrics] detail: the full-featured step, shared map
//   BM_GridStep/2  communication.range = 8 cells: per-robot knowledge, links, merges
//   BM_GridStep/3  the same with line_of_sight
//   BM_GridStep/4, /5  cases 2 and 3 with today's merge of every cell (GridWorldConfig::
//                  full_merge), the reference the merge of what changed replaced
//   BM_GridNoise/0 sensing noise (missed, phantom, stale 0.05 each), /1 slip 0.1, /2 both
//   BM_PhysicsStep/0..3  the same cases in the physics world (range 8 m with cell_size 1 m)
// e.g. build/bench/bench_realism --benchmark_filter=BM_GridStep
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"

namespace {

using namespace fieldcov;

core::Scenario office(int variant) {
  std::vector<core::Override> o = {{"robots.count", "64", ""}};
  if (variant == 1) o.push_back({"metrics.detail", "true", ""});
  if (variant >= 2) o.push_back({"communication.range", "8.0", ""});
  if (variant == 3 || variant == 5) o.push_back({"communication.line_of_sight", "true", ""});
  return core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/large/office-128.toml",
                             o);
}

template <class World>
void steps(benchmark::State& st, const World& world, std::int64_t episode_steps) {
  typename World::State state;
  world.reset(state);
  core::Rng rng(1, "bench");
  const auto n = static_cast<std::size_t>(world.robots());
  std::vector<env::Action> actions(n);
  std::vector<double> rewards(n);
  std::int64_t done = 0;
  for (auto _ : st) {
    for (auto& a : actions) a = static_cast<env::Action>(rng.below(4));
    world.step(state, actions, rewards);
    if (++done % episode_steps == 0) {
      st.PauseTiming();
      world.reset(state);
      st.ResumeTiming();
    }
  }
  st.counters["robots"] = static_cast<double>(n);
  st.counters["messages_per_step"] =
      static_cast<double>(state.study.messages) / std::max<std::int64_t>(1, state.steps);
}

void BM_GridStep(benchmark::State& st) {
  env::GridWorldConfig config;
  config.full_merge = st.range(0) >= 4;
  const env::GridWorld world(office(static_cast<int>(st.range(0))), config);
  steps(st, world, 2000);
}
BENCHMARK(BM_GridStep)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond);

void BM_GridNoise(benchmark::State& st) {
  std::vector<core::Override> o = {{"robots.count", "64", ""}};
  if (st.range(0) != 1) {
    for (const char* key : {"noise.sensing.missed_obstacle", "noise.sensing.phantom_obstacle",
                            "noise.sensing.stale_coverage"}) {
      o.push_back({key, "0.05", ""});
    }
  }
  if (st.range(0) >= 1) o.push_back({"noise.actuation.slip", "0.1", ""});
  const env::GridWorld world(core::load_scenario(
      std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/large/office-128.toml", o));
  steps(st, world, 2000);
}
BENCHMARK(BM_GridNoise)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_PhysicsStep(benchmark::State& st) {
  const env::PhysicsCoverageWorld world(office(static_cast<int>(st.range(0))));
  steps(st, world, 200);
}
BENCHMARK(BM_PhysicsStep)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
