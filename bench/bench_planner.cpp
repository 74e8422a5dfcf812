// The planner's offline plan (baselines::make_plan) on generated fields: side x side cells (wall
// ring included) with 10 % of the interior as random single-cell obstacles and N robots at
// random starts, for side 64, 128, 256 and N 16, 32, 64. Besides the time, each row reports the
// plan's longest route over the counting bound (the best possible joint steps: the cells
// outside the starts shared evenly, discretizer::lower_bounds), the route evaluations step 4
// spent, and the target cells.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "baselines/field.h"
#include "baselines/plan.h"
#include "core/scenario.h"
#include "env/grid_world.h"

namespace {

fieldcov::core::Scenario generated(int side, int robots) {
  const int interior = (side - 2) * (side - 2);
  const std::string text =
      "name = \"bench-planner\"\ndescription = \"generated\"\nseed = 1111\n" +
      std::string("[field]\ncell_size = 1.0\n[field.random]\ncols = ") + std::to_string(side) +
      "\nrows = " + std::to_string(side) + "\nobstacles = " + std::to_string(interior / 10) +
      "\nmargin = 1\nconnected = true\n[robots]\ncount = " + std::to_string(robots) +
      "\nplacement = \"random\"\n" + "[sensing]\nradius = 2\n";
  return fieldcov::core::load_scenario_string(text, "bench-planner.toml");
}

void BM_MakePlan(benchmark::State& st) {
  const int side = static_cast<int>(st.range(0));
  const int robots = static_cast<int>(st.range(1));
  const fieldcov::env::GridWorld world(generated(side, robots));
  const fieldcov::baselines::Field field = fieldcov::baselines::make_field(world);
  fieldcov::baselines::Plan plan;
  for (auto _ : st) {
    plan = fieldcov::baselines::make_plan(field);
    benchmark::DoNotOptimize(plan.owner.data());
  }
  const std::int64_t longest = *std::max_element(plan.route_steps.begin(), plan.route_steps.end());
  st.counters["longest_over_bound"] =
      static_cast<double>(longest) / static_cast<double>(world.bounds().counting);
  st.counters["evaluations"] = static_cast<double>(plan.evaluations);
  st.counters["targets"] = world.target_cells();
}
BENCHMARK(BM_MakePlan)
    ->ArgsProduct({{64, 128, 256}, {16, 32, 64}})
    ->ArgNames({"side", "robots"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
