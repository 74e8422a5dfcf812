// hello_coverage: fieldcov from scenario to trained policy in one readable file.
//
//   build/examples/hello_coverage [scenarios/paper-12x12.toml]
//
// 1. load a scenario, 2. build the grid world, 3. step it by hand and look at an observation,
// 4. train the shared Q-table, 5. run one greedy episode, 6. save the policy.
#include <cstdio>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "discretizer/observation.h"
#include "env/grid_world.h"
#include "learner/runner.h"

using namespace fieldcov;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "scenarios/paper-12x12.toml";
  try {
    // 1. A Scenario is fixed once loaded: field, robots, sensing, reward, learner settings.
    //    Overrides work as on the command line (--set KEY=VALUE).
    const core::Scenario scenario = core::load_scenario(path, {{"robots.count", "3", ""}});

    // 2. The grid world is the fixed part (raster, starts, bounds); GridState is all that changes.
    const env::GridWorld world(scenario);
    std::printf("%s: %d free cells, %d robots, delta %d, parity bound %lld steps\n",
                scenario.name.c_str(), world.target_cells(), world.robots(), world.delta(),
                static_cast<long long>(world.bounds().parity));

    // 3. One joint step by hand: every robot moves right (in robot order, by the paper's rules).
    env::GridState state;
    world.reset(state);
    std::vector<env::Action> actions(world.robots(), env::Action::Right);
    std::vector<double> rewards(world.robots());
    world.step(state, actions, rewards);
    std::printf("after one step: robot 1 at [%d,%d], reward %+g\n", world.cell_of(state, 0).col,
                world.cell_of(state, 0).row, rewards[0]);
    // What robot 1 sees: its packed key decoded back into the window.
    const auto key = world.observe<1>(state, 0);  // delta 2 fits one 64-bit word
    std::printf(
        "robot 1's window ('.' uncovered, ',' covered, '#' obstacle, 'R' robot):\n%s",
        discretizer::window_to_string(discretizer::decode(key, world.delta()), world.delta())
            .c_str());

    // 4. Train: one Q-table shared by all robots, the paper's epsilon schedule.
    learner::TrainOptions options;
    options.learner = scenario.learner;
    options.learner.episodes = 300;
    options.seed = 1;
    learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
    const learner::TrainResult result = learner::train_grid(world, options, table);
    std::printf("trained %d episodes: last episode %lld steps, %zu states, %.1f M moves/s\n",
                options.learner.episodes, static_cast<long long>(result.episodes.back().steps),
                learner::table_states(table), result.moves / result.train_seconds / 1e6);

    // 5. A greedy episode (epsilon 0, no learning), capped.
    const learner::EpisodeStats greedy = learner::greedy_episode_grid(world, table, 10000);
    std::printf("greedy episode: %s after %lld steps, %d of %d cells covered\n",
                greedy.completed ? "done" : "stopped", static_cast<long long>(greedy.steps),
                greedy.covered, greedy.target);

    // 6. Save the policy; `fieldcov eval SCENARIO --policy hello-qtable.bin` reads it.
    learner::save_qtable(table, "hello-qtable.bin");
    std::printf("policy written to hello-qtable.bin\n");
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "hello_coverage: %s\n", e.what());
    return 2;
  }
  return 0;
}
