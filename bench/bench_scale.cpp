// Growth with field size and robot count (issue 13): the cost of a joint step of each algorithm
// on the scale scenes of app/bench_scenes.h (a walled side x side field, 10 % random obstacles,
// robots placed at random), which `fieldcov bench --scale` measures too. Arguments: side, robots.
// The side series at N = 16 (12 .. 256), the robot series on 64 x 64 (1 .. 64), and the targets'
// points (256 x 256 with N = 32; the physics world with 128 robots).
//
//   BM_ScaleLearner/paper|tuned   training, one iteration = one capped training episode; the
//                                 time per joint step and robot-moves/s as counters
//   BM_ScaleFrontier, BM_ScalePlannerStep, BM_ScalePhysicsRandom, BM_ScalePhysicsFrontier
//                                 one iteration = one joint step (act + step); a finished
//                                 episode is reset outside the timing
//   BM_ScalePlannerPlan           one iteration = the planner's offline plan (a fresh policy's
//                                 reset)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "baselines/baseline.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/runner.h"

namespace {

namespace fc = fieldcov;

// The side series, the robot series and the targets' points.
void grid_args(benchmark::internal::Benchmark* b) {
  for (int side : {12, 32, 64, 128, 256}) b->Args({side, 16});
  for (int robots : {1, 4, 64}) b->Args({64, robots});
  b->Args({256, 32});
}
// The physics world's points: the series, and 128 robots on 128 x 128.
void physics_args(benchmark::internal::Benchmark* b) {
  for (int side : {12, 32, 64, 128, 256}) b->Args({side, 16});
  for (int robots : {1, 4, 64}) b->Args({64, robots});
  b->Args({128, 128});
}

fc::core::Scenario scene(const benchmark::State& st) {
  return fc::app::bench::scale_scene(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
}

// Training episodes capped at `kLearnerSteps` joint steps (episodes of the large fields never
// finish in a benchmark's time); a fresh table each iteration.
constexpr std::int64_t kLearnerSteps = 256;

void learner_bench(benchmark::State& st, fc::learner::LearnerName name,
                   fc::core::LearnerState state = fc::core::LearnerState::Observation) {
  const fc::core::Scenario s = scene(st);
  const fc::env::GridWorld world(s);
  fc::core::LearnerSpec spec = s.learner;
  spec.episodes = 1;
  spec.max_steps = kLearnerSteps;
  spec.state = state;
  const std::vector<std::string> explicit_keys{"learner.episodes", "learner.max_steps"};
  std::uint64_t seed = 1;
  std::int64_t steps = 0;
  double seconds = 0.0;
  for (auto _ : st) {
    auto table = fc::learner::make_qtable(world.delta(), world.actions());
    const auto r = fc::learner::train_grid(
        world, fc::learner::make_train_options(spec, name, explicit_keys, seed++, 1), table);
    steps += r.episodes[0].steps;
    seconds += r.train_seconds;
    benchmark::DoNotOptimize(r.episodes.data());
  }
  st.counters["s_per_joint_step"] = seconds / static_cast<double>(steps);
  st.counters["robot_moves_per_s"] = static_cast<double>(steps) * world.robots() / seconds;
}
void BM_ScaleLearnerPaper(benchmark::State& st) {
  learner_bench(st, fc::learner::LearnerName::Paper);
}
void BM_ScaleLearnerTuned(benchmark::State& st) {
  learner_bench(st, fc::learner::LearnerName::Tuned);
}
void BM_ScaleLearnerTunedIncremental(benchmark::State& st) {
  learner_bench(st, fc::learner::LearnerName::Tuned,
                fc::core::LearnerState::ObservationClaimedIncremental);
}
BENCHMARK(BM_ScaleLearnerPaper)->Apply(grid_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleLearnerTuned)->Apply(grid_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleLearnerTunedIncremental)->Apply(grid_args)->Unit(benchmark::kMillisecond);

// A whole training run of the tuned learner with the incremental claims (the claims for large
// fields) on 64 x 64 with 16 robots: `episodes` episodes (epsilon from 0.8 down, 0.99 a time:
// 300 episodes end at 0.04), each capped at 20000 joint steps; robot-moves per second of the
// training loop. One iteration is one whole run.
void BM_TrainTunedIncremental(benchmark::State& st) {
  const fc::core::Scenario s = fc::app::bench::scale_scene(64, 16);
  const fc::env::GridWorld world(s);
  fc::core::LearnerSpec spec = s.learner;
  spec.episodes = static_cast<int>(st.range(0));
  spec.max_steps = 20000;
  spec.state = fc::core::LearnerState::ObservationClaimedIncremental;
  const std::vector<std::string> explicit_keys{"learner.episodes", "learner.max_steps"};
  std::int64_t moves = 0;
  double seconds = 0.0;
  for (auto _ : st) {
    auto table = fc::learner::make_qtable(world.delta(), world.actions(),
                                          fc::learner::StateDesign::ObservationClaimedIncremental);
    const auto r = fc::learner::train_grid(
        world,
        fc::learner::make_train_options(spec, fc::learner::LearnerName::Tuned, explicit_keys, 1, 1),
        table);
    moves += r.moves;
    seconds += r.train_seconds;
    benchmark::DoNotOptimize(r.episodes.data());
  }
  st.counters["robot_moves_per_s"] = static_cast<double>(moves) / seconds;
}
BENCHMARK(BM_TrainTunedIncremental)->Arg(100)->Arg(300)->Unit(benchmark::kSecond)->Iterations(1);

// Uniformly random joint steps, as a policy.
struct RandomPolicy {
  fc::core::Rng rng{1, "bench"};
  template <class World>
  void reset(const World&, const typename World::State&) {}
  template <class World>
  void act(const World& world, const typename World::State&, std::span<fc::env::Action> out) {
    for (fc::env::Action& a : out)
      a = static_cast<fc::env::Action>(rng.below(static_cast<std::uint64_t>(world.actions())));
  }
};

// One joint step per iteration of `policy` on `world`; a finished episode starts again (the
// planner's plan is made once, by the first reset, outside the loop).
template <class World, class Policy>
void step_bench(benchmark::State& st, const World& world, Policy& policy) {
  const int n = world.robots();
  std::vector<fc::env::Action> act(static_cast<std::size_t>(n));
  std::vector<double> reward(static_cast<std::size_t>(n));
  typename World::State state;
  world.reset(state);
  policy.reset(world, state);
  for (auto _ : st) {
    policy.act(world, state, act);
    if (world.step(state, act, reward)) {
      st.PauseTiming();
      world.reset(state);
      policy.reset(world, state);
      st.ResumeTiming();
    }
  }
  st.counters["robot_moves_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * n, benchmark::Counter::kIsRate);
}

void BM_ScaleFrontier(benchmark::State& st) {
  const fc::core::Scenario s = scene(st);
  const fc::env::GridWorld world(s);
  fc::baselines::Baseline policy(fc::baselines::BaselineKind::Frontier);
  step_bench(st, world, policy);
}
BENCHMARK(BM_ScaleFrontier)->Apply(grid_args)->Unit(benchmark::kMicrosecond);

void BM_ScalePlannerStep(benchmark::State& st) {
  const fc::core::Scenario s = scene(st);
  const fc::env::GridWorld world(s);
  fc::baselines::Baseline policy(fc::baselines::BaselineKind::Planner);
  step_bench(st, world, policy);
}
BENCHMARK(BM_ScalePlannerStep)->Apply(grid_args)->Unit(benchmark::kMicrosecond);

void BM_ScalePlannerPlan(benchmark::State& st) {
  const fc::core::Scenario s = scene(st);
  const fc::env::GridWorld world(s);
  fc::env::GridState state;
  world.reset(state);
  for (auto _ : st) {
    fc::baselines::Baseline policy(fc::baselines::BaselineKind::Planner);
    policy.reset(world, state);
    benchmark::DoNotOptimize(policy.plan());
  }
}
// The plan of the larger fields takes minutes before the planner's speed-up: the series up to
// 64 x 64 and the target's point, one iteration each.
BENCHMARK(BM_ScalePlannerPlan)
    ->Args({12, 16})
    ->Args({32, 16})
    ->Args({64, 16})
    ->Args({64, 1})
    ->Args({64, 4})
    ->Args({64, 64})
    ->Args({256, 32})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_ScalePhysicsRandom(benchmark::State& st) {
  const fc::core::Scenario s = scene(st);
  const fc::env::PhysicsCoverageWorld world(s);
  RandomPolicy policy;
  step_bench(st, world, policy);
}
BENCHMARK(BM_ScalePhysicsRandom)->Apply(physics_args)->Unit(benchmark::kMillisecond);

void BM_ScalePhysicsFrontier(benchmark::State& st) {
  const fc::core::Scenario s = scene(st);
  const fc::env::PhysicsCoverageWorld world(s);
  fc::baselines::Baseline policy(fc::baselines::BaselineKind::Frontier);
  step_bench(st, world, policy);
}
BENCHMARK(BM_ScalePhysicsFrontier)->Apply(physics_args)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
