// Physics-world throughput: joint steps per second and real-time factor (simulated seconds per
// wall second) on the paper field with 3 and 5 robots (epsilon-greedy training with the paper's
// schedule, and uniformly random moves) and on an open 64 x 64 m metric field with 32 robots:
// the scenes of app/bench_scenes.h, which `fieldcov bench` measures too.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "env/physics_world.h"
#include "learner/runner.h"

namespace {

using fieldcov::core::Scenario;
using fieldcov::env::PhysicsCoverageWorld;

// The paper field with `robots` robots and a short training schedule.
Scenario paper_run(int robots, int episodes = 20) {
  const Scenario paper =
      fieldcov::core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/paper-12x12.toml");
  return fieldcov::app::bench::paper_training(paper, robots, paper.sensing.radius, episodes);
}

void set_counters(benchmark::State& st, std::int64_t joint_steps, double sim_seconds) {
  st.counters["joint_steps_per_s"] =
      benchmark::Counter(static_cast<double>(joint_steps), benchmark::Counter::kIsRate);
  // Simulated seconds per wall second.
  st.counters["real_time_factor"] = benchmark::Counter(sim_seconds, benchmark::Counter::kIsRate);
}

// The first 20 episodes of the paper's training schedule (epsilon 0.79 .. 0.65), each capped at
// 200 joint steps: mostly exploring, as most of a 1000-episode run's joint steps are.
void BM_PhysicsTrainPaperField(benchmark::State& st) {
  Scenario s = paper_run(static_cast<int>(st.range(0)));
  s.learner.max_steps = 200;
  const PhysicsCoverageWorld world(s);
  std::int64_t steps = 0;
  double sim = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    const auto options = fieldcov::app::bench::train_options(s, seed++);
    auto table = fieldcov::learner::make_qtable(world.delta(), world.actions());
    const auto r = fieldcov::learner::train_physics(world, options, table);
    for (const auto& e : r.episodes) {
      steps += e.steps;
      sim += e.sim_time_s;
    }
  }
  set_counters(st, steps, sim);
}
BENCHMARK(BM_PhysicsTrainPaperField)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Uniformly random joint steps on the paper field, 100 per episode.
void BM_PhysicsRandomPaperField(benchmark::State& st) {
  const PhysicsCoverageWorld world(paper_run(static_cast<int>(st.range(0))));
  fieldcov::core::Rng rng(1, "exploration");
  std::int64_t steps = 0;
  double sim = 0.0;
  for (auto _ : st) {
    const auto e = fieldcov::learner::random_episode_physics(world, rng, 100);
    steps += e.steps;
    sim += e.sim_time_s;
  }
  set_counters(st, steps, sim);
}
BENCHMARK(BM_PhysicsRandomPaperField)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// 32 robots taking uniformly random joint steps on the open 64 x 64 m field, 20 per episode.
void BM_PhysicsRandomOpenField(benchmark::State& st) {
  const PhysicsCoverageWorld world(fieldcov::app::bench::open_field(),
                                   fieldcov::app::bench::open_field_robots());
  fieldcov::core::Rng rng(1, "exploration");
  std::int64_t steps = 0;
  double sim = 0.0;
  for (auto _ : st) {
    const auto e = fieldcov::learner::random_episode_physics(world, rng,
                                                             fieldcov::app::bench::kOpenFieldSteps);
    steps += e.steps;
    sim += e.sim_time_s;
  }
  set_counters(st, steps, sim);
}
BENCHMARK(BM_PhysicsRandomOpenField)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
