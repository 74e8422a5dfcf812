// Grid-world training throughput (robot-moves per second) on the paper field, N = 3.
// The same measurement is printed by `fieldcov bench`.
#include <benchmark/benchmark.h>

#include "core/scenario.h"
#include "env/grid_world.h"
#include "learner/runner.h"

namespace {

void BM_TrainPaperField(benchmark::State& st) {
  const int delta = static_cast<int>(st.range(0));
  fieldcov::core::Scenario s =
      fieldcov::core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/paper-12x12.toml");
  s.robots.count = 3;
  s.sensing.radius = delta;
  s.learner.episodes = 1000;
  const fieldcov::env::GridWorld world(s);
  std::int64_t moves = 0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    fieldcov::learner::TrainOptions options;
    options.learner = s.learner;
    options.seed = seed++;
    auto table = fieldcov::learner::make_qtable(delta, world.actions());
    const auto r = fieldcov::learner::train_grid(world, options, table);
    moves += r.moves;
    benchmark::DoNotOptimize(r.episodes.data());
  }
  st.counters["moves_per_s"] = benchmark::Counter(static_cast<double>(moves), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrainPaperField)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same run on a table that already holds a 1000-episode run's states: the loop without
// table growth (rehashing, first touches of new memory).
void BM_TrainWarmTable(benchmark::State& st) {
  const int delta = static_cast<int>(st.range(0));
  fieldcov::core::Scenario s =
      fieldcov::core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/paper-12x12.toml");
  s.robots.count = 3;
  s.sensing.radius = delta;
  s.learner.episodes = 1000;
  const fieldcov::env::GridWorld world(s);
  fieldcov::learner::TrainOptions options;
  options.learner = s.learner;
  auto table = fieldcov::learner::make_qtable(delta, world.actions());
  fieldcov::learner::train_grid(world, options, table);
  std::int64_t moves = 0;
  for (auto _ : st) {
    ++options.seed;
    const auto r = fieldcov::learner::train_grid(world, options, table);
    moves += r.moves;
  }
  st.counters["moves_per_s"] = benchmark::Counter(static_cast<double>(moves), benchmark::Counter::kIsRate);
  st.counters["states"] = static_cast<double>(fieldcov::learner::table_states(table));
}
BENCHMARK(BM_TrainWarmTable)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
