// Grid-world training throughput (robot-moves per second) on the paper field, N = 3.
// The same measurement, on the same scenes (app/bench_scenes.h), is printed by `fieldcov bench`.
#include <benchmark/benchmark.h>

#include <array>
#include <string>
#include <unordered_map>

#include "app/bench_scenes.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "learner/runner.h"

namespace {

// The paper field with N = 3, the given radius and the paper's 1000 episodes.
fieldcov::core::Scenario paper_run(int delta) {
  return fieldcov::app::bench::paper_training(
      fieldcov::core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/paper-12x12.toml"), 3, delta,
      1000);
}

void BM_TrainPaperField(benchmark::State& st) {
  const int delta = static_cast<int>(st.range(0));
  const fieldcov::core::Scenario s = paper_run(delta);
  const fieldcov::env::GridWorld world(s);
  std::int64_t moves = 0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    const auto options = fieldcov::app::bench::train_options(s, seed++);
    auto table = fieldcov::learner::make_qtable(delta, world.actions());
    const auto r = fieldcov::learner::train_grid(world, options, table);
    moves += r.moves;
    benchmark::DoNotOptimize(r.episodes.data());
  }
  st.counters["moves_per_s"] =
      benchmark::Counter(static_cast<double>(moves), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrainPaperField)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Training continued, run after run, on one table: little growth per run, but a large table
// (millions of states by the end), so this shows the cost of cache misses in a big table.
void BM_TrainWarmTable(benchmark::State& st) {
  const int delta = static_cast<int>(st.range(0));
  const fieldcov::core::Scenario s = paper_run(delta);
  const fieldcov::env::GridWorld world(s);
  auto options = fieldcov::app::bench::train_options(s, 1);
  auto table = fieldcov::learner::make_qtable(delta, world.actions());
  fieldcov::learner::train_grid(world, options, table);
  std::int64_t moves = 0;
  for (auto _ : st) {
    ++options.seed;
    const auto r = fieldcov::learner::train_grid(world, options, table);
    moves += r.moves;
  }
  st.counters["moves_per_s"] =
      benchmark::Counter(static_cast<double>(moves), benchmark::Counter::kIsRate);
  st.counters["states"] = static_cast<double>(fieldcov::learner::table_states(table));
}
BENCHMARK(BM_TrainWarmTable)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Baseline: the same rules and schedule as a straightforward port of the authors' Python would
// write them: the observation flattened into a comma-joined string key (as in the paper), a
// std::unordered_map of rows, one lookup per read. Same GridWorld underneath.
void BM_BaselineStringKeys(benchmark::State& st) {
  using fieldcov::env::Action;
  const int delta = static_cast<int>(st.range(0));
  const fieldcov::core::Scenario s = paper_run(delta);
  const fieldcov::env::GridWorld world(s);
  const int n = world.robots();
  const int stride = world.stride();
  auto observe = [&](const fieldcov::env::GridState& state, int i) {
    std::string key;
    for (int dr = -delta; dr <= delta; ++dr) {
      for (int dc = -delta; dc <= delta; ++dc) {
        key += std::to_string(static_cast<int>(state.codes[state.pos[i] + dr * stride + dc]));
        key += ',';
      }
    }
    return key;
  };
  std::int64_t moves = 0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    std::unordered_map<std::string, std::array<double, 4>> q;
    fieldcov::core::Rng rng(seed++, "exploration");
    fieldcov::env::GridState state;
    double epsilon = s.learner.epsilon;
    std::vector<std::string> cur(n), next(n);
    std::vector<Action> act(n);
    std::vector<double> reward(n);
    for (int e = 0; e < s.learner.episodes; ++e) {
      epsilon *= s.learner.decay;
      world.reset(state);
      for (int i = 0; i < n; ++i) cur[i] = observe(state, i);
      bool done = false;
      while (!done) {
        const bool explore = rng.uniform() < epsilon;
        for (int i = 0; i < n; ++i) {
          const auto& row = q[cur[i]];
          act[i] = explore ? static_cast<Action>(rng.below(4))
                           : static_cast<Action>(fieldcov::learner::greedy_action(row.data(), 4));
        }
        done = world.step(state, act, reward);
        for (int i = 0; i < n; ++i) next[i] = observe(state, i);
        for (int i = 0; i < n; ++i) {
          const auto& nq = q[next[i]];
          const double next_max = *std::max_element(nq.begin(), nq.end());
          double& v = q[cur[i]][static_cast<int>(act[i])];
          v = (1 - s.learner.alpha) * v +
              s.learner.alpha * (reward[i] + s.learner.gamma * next_max);
        }
        cur.swap(next);
      }
      moves += state.steps * n;
    }
    benchmark::DoNotOptimize(q.size());
  }
  st.counters["moves_per_s"] =
      benchmark::Counter(static_cast<double>(moves), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BaselineStringKeys)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
