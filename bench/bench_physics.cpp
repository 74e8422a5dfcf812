// Physics-world throughput: joint steps per second and real-time factor (simulated seconds per
// wall second) on the paper field with 3 and 5 robots (epsilon-greedy training with the paper's
// schedule, and uniformly random moves) and on an open 64 x 64 m metric field with 32 robots:
// the scenes of app/bench_scenes.h, which `fieldcov bench` measures too.
//
// Drive models (issue 15): holonomic against differential drive on the paper field.
//
// At size (issue 13): random moves of 32, 64 and 128 robots on an open 128 x 128 m field, and of
// 64 robots on a 256 x 256 cell map with 10% random obstacles, each with the share of the time
// outside b2World::Step (from Box2D's own per-step profile, physics::step_seconds_this_thread());
// and the construction (world and first reset) of 128^2 and 256^2 cell maps: seconds and the
// heap bytes the world and its state hold (glibc's mallinfo2).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "env/physics_world.h"
#include "learner/runner.h"
#include "physics/world.h"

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

// An open square field of `side` x `side` m, 1 m cells, and `robots` robots on a lattice of
// cols x rows start cells spread evenly over it (cols = 2 rows or cols = rows).
fieldcov::core::Scenario open_square(int side) {
  return fieldcov::core::load_scenario_string(
      "name = \"open\"\n[field]\ncell_size = 1.0\nboundary = [[0, 0], [" + std::to_string(side) +
          ", 0], [" + std::to_string(side) + ", " + std::to_string(side) + "], [0, " +
          std::to_string(side) + "]]\n[robots]\ncount = 1\n",
      "open.toml");
}
fieldcov::env::PhysicsCoverageConfig lattice_robots(int side, int robots) {
  int rows = 1;
  while (2 * rows * rows < robots) rows *= 2;
  const int cols = robots / rows;
  fieldcov::env::PhysicsCoverageConfig config;
  config.robots = robots;
  const int dc = side / cols;
  const int dr = side / rows;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) config.starts.push_back({dc / 2 + dc * c, dr / 2 + dr * r});
  }
  return config;
}

// A walled `side` x `side` cell map with `percent` % of its interior cells random single-cell
// obstacles (the [field.random] generator, free space kept connected), `robots` robots placed at
// random, sensing `sensing` (TOML lines of [sensing]).
fieldcov::core::Scenario random_map(int side, int percent, int robots, const std::string& sensing) {
  const int interior = (side - 2) * (side - 2);
  return fieldcov::core::load_scenario_string(
      "name = \"random-map\"\nseed = 7\n[field]\ncell_size = 1.0\n[field.random]\ncols = " +
          std::to_string(side) + "\nrows = " + std::to_string(side) +
          "\nobstacles = " + std::to_string(interior * percent / 100) +
          "\nmargin = 1\nconnected = false\n[robots]\ncount = " + std::to_string(robots) +
          "\nplacement = \"random\"\n[sensing]\n" + sensing,
      "random-map.toml");
}

// Random joint steps, `steps` per episode, with the share of wall time outside b2World::Step.
void run_random(benchmark::State& st, const PhysicsCoverageWorld& world, int steps) {
  fieldcov::core::Rng rng(1, "exploration");
  std::int64_t joint = 0;
  double sim = 0.0;
  const double step0 = fieldcov::physics::step_seconds_this_thread();
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    const auto e = fieldcov::learner::random_episode_physics(world, rng, steps);
    joint += e.steps;
    sim += e.sim_time_s;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double inside = fieldcov::physics::step_seconds_this_thread() - step0;
  set_counters(st, joint, sim);
  st.counters["outside_step"] = wall > 0.0 ? (wall - inside) / wall : 0.0;
}

// 32, 64 and 128 robots taking uniformly random joint steps on an open 128 x 128 m field, 20 per
// episode (each episode's reset included, as in a run).
void BM_PhysicsRandomOpen128(benchmark::State& st) {
  const int robots = static_cast<int>(st.range(0));
  const PhysicsCoverageWorld world(open_square(128), lattice_robots(128, robots));
  run_random(st, world, 20);
}
BENCHMARK(BM_PhysicsRandomOpen128)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// 64 robots taking random joint steps on a 256 x 256 cell map, 10% obstacles, 20 per episode:
// arg 0 the paper's square window, arg 1 a disc with occlusion (ray casts) and shared memory.
void BM_PhysicsRandomMap256(benchmark::State& st) {
  const std::string sensing = st.range(0) == 0 ? "radius = 2\n"
                                               : "radius = 2\nshape = \"disc\"\nocclusion = true\n"
                                                 "memory = \"shared\"\n";
  const PhysicsCoverageWorld world(random_map(256, 10, 64, sensing));
  run_random(st, world, 20);
}
BENCHMARK(BM_PhysicsRandomMap256)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Building a side x side cell map world with 64 robots, occlusion and shared memory, and its
// first reset (the Box2D world with every merged obstacle box): seconds per build and the heap
// bytes the world and its state hold afterwards. The scenario (layout generation) is made
// outside the timing.
void BM_PhysicsBuildMap(benchmark::State& st) {
  const int side = static_cast<int>(st.range(0));
  const fieldcov::core::Scenario s = random_map(
      side, 10, 64, "radius = 2\nshape = \"disc\"\nocclusion = true\nmemory = \"shared\"\n");
  double bytes = 0.0;
  for (auto _ : st) {
    const std::size_t before = mallinfo2().uordblks;
    auto world = std::make_unique<PhysicsCoverageWorld>(s);
    fieldcov::env::PhysicsCoverageState state;
    world->reset(state);
    bytes = static_cast<double>(mallinfo2().uordblks - before);
    benchmark::DoNotOptimize(state.visits.data());
  }
  st.counters["heap_bytes"] = bytes;
}
BENCHMARK(BM_PhysicsBuildMap)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Drive models (issue 15): uniformly random joint steps of 3 robots on the paper field, 100 per
// episode, arg 0 holonomic (today's robots), arg 1 differential drive (turn, then drive), arg 2
// differential with every kind of noise on. The target: differential at no less than half the
// holonomic joint steps per second. Its counters add turn_share, the share of robot-seconds spent
// turning in place.
void BM_PhysicsDrivePaperField(benchmark::State& st) {
  fieldcov::core::Scenario s = paper_run(3);
  if (st.range(0) >= 1) s.robots.drive = fieldcov::core::Drive::Differential;
  if (st.range(0) == 2) {
    s.noise.actuation = {0.1, 0.02};
    s.noise.sensing = {0.02, 0.02, 0.05};
    s.noise.localisation = {0.05, 0.2};
  }
  const PhysicsCoverageWorld world(s);
  fieldcov::core::Rng rng(1, "exploration");
  std::int64_t steps = 0;
  double sim = 0.0;
  double turning = 0.0;
  for (auto _ : st) {
    fieldcov::env::PhysicsCoverageState state;
    world.reset(state);
    std::vector<fieldcov::env::Action> actions(3);
    std::vector<double> rewards(3);
    for (int k = 0; k < 100 && !world.is_done(state); ++k) {
      for (auto& a : actions) a = static_cast<fieldcov::env::Action>(rng.below(4));
      world.step(state, actions, rewards);
    }
    steps += state.steps;
    sim += state.metrics.sim_time_s;
    turning += state.metrics.turn_time_s;
  }
  set_counters(st, steps, sim);
  st.counters["turn_share"] = sim > 0.0 ? turning / (3.0 * sim) : 0.0;
}
BENCHMARK(BM_PhysicsDrivePaperField)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
