// consumer SCENARIO: trains the grid world of SCENARIO as `fieldcov train SCENARIO` does (the
// scenario's learner settings, seed 1), with nothing but the installed fieldcov package.
#include <cstdio>
#include <exception>

#include "core/scenario.h"
#include "core/version.h"
#include "env/grid_world.h"
#include "learner/runner.h"

using namespace fieldcov;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO\n");
    return 2;
  }
  try {
    const core::Scenario scenario = core::load_scenario(argv[1], {});
    const env::GridWorld world(scenario);
    learner::TrainOptions options;
    options.learner = scenario.learner;
    options.seed = 1;
    learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
    const learner::TrainResult result = learner::train_grid(world, options, table);
    if (result.episodes.size() != static_cast<std::size_t>(scenario.learner.episodes) ||
        learner::table_states(table) == 0) {
      std::fprintf(stderr, "consumer: %zu episodes, %zu states\n", result.episodes.size(),
                   learner::table_states(table));
      return 1;
    }
    const auto figures = learner::table_one_figures(result.episodes);
    std::printf("fieldcov %s: %s, %d robots, delta %d, %d free cells\n", kVersion,
                scenario.name.c_str(), world.robots(), world.delta(), world.target_cells());
    std::printf("episodes %zu: steps max %lld min %lld\n", result.episodes.size(),
                static_cast<long long>(figures.steps_max),
                static_cast<long long>(figures.steps_min));
    std::printf("greedy steps %lld %s\n", static_cast<long long>(result.greedy.steps),
                result.greedy.completed ? "completed" : "stopped");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
