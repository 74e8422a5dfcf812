#pragma once
// `fieldcov train` as a pipeline: options -> run (here) -> summary (app/summary.h) -> run
// directory (app/run_files.h) -> report (app/report.h) -> figures (app/train_figures.h).
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

#include "app/commands.h"
#include "app/layouts.h"
#include "app/progress.h"
#include "app/summary.h"
#include "app/train_figures.h"
#include "env/world.h"
#include "learner/designs.h"
#include "learner/runner.h"

namespace fieldcov::app {

/// A training run: its options, the table it trained and what training returned.
template <env::CoverageWorld World>
struct TrainRun {
  learner::TrainOptions options;
  learner::AnyQTable table;
  learner::TrainResult result;
  int layouts = 1;
  /// --layouts K > 1: the K worlds, a new one each episode.
  std::optional<LayoutCycle<World>> cycle;

  /// The world the final greedy episode ran on (the layout after the last training episode);
  /// bounds and figures are that layout's.
  const World& final_world(const World& base) const {
    return cycle ? cycle->world(options.learner.episodes % layouts) : base;
  }
  /// That layout's seed.
  std::uint64_t final_layout_seed(const core::Scenario& scenario) const {
    return cycle ? scenario.layout_seed +
                       static_cast<std::uint64_t>(options.learner.episodes % layouts)
                 : scenario.layout_seed;
  }
};

/// The learner's options of `fieldcov train`: --learner and learner.state, with what the user
/// set explicitly (--episodes, --set learner.KEY=...) winning over the named configuration.
template <env::CoverageWorld World>
learner::TrainOptions train_options(const RunOptions& o, const core::Scenario& scenario,
                                    const World& world) {
  return learner::make_train_options(scenario.learner, *learner::parse_learner_name(o.learner),
                                     explicit_keys(o), o.seed,
                                     learner::default_eval_cap(world, scenario.learner));
}

/// Trains a table on `base` (or on --layouts K generated layouts), with a progress bar unless
/// --quiet or stderr is not a terminal.
template <env::CoverageWorld World>
TrainRun<World> run_training(const RunOptions& o, const core::Scenario& scenario,
                             const World& base) {
  TrainRun<World> run{train_options(o, scenario, base),
                      learner::make_qtable(base.delta(), base.actions()),
                      {},
                      o.layouts.value_or(1),
                      std::nullopt};
  check_layouts(scenario, run.layouts, "--layouts");
  const int episodes = run.options.learner.episodes;
  Progress progress(episodes, !o.quiet && Progress::stderr_is_terminal(), "train");
  auto on_episode = [&](const learner::EpisodeStats& e) {
    std::string line = "eps " + fmt_fixed(e.epsilon, 3) + "  steps " + std::to_string(e.steps) +
                       "  states " + std::to_string(e.q_states);
    if (e.physics) line += "  sim " + fmt_fixed(e.sim_time_s, 0) + " s";
    progress.update(e.episode, line);
  };
  if (run.layouts > 1) run.cycle.emplace(scenario, scenario.layout_seed, run.layouts);
  run.result = run.cycle ? learner::train_table(*run.cycle, run.options, run.table, on_episode)
                         : learner::train_on(base, run.options, run.table, on_episode);
  progress.finish();
  return run;
}

/// What the summary needs of a finished run.
template <env::CoverageWorld World>
TrainOutcome train_outcome(const RunOptions& o, const core::Scenario& scenario,
                           const TrainRun<World>& run) {
  TrainOutcome out;
  out.learner_name = o.learner;
  out.spec = run.options.learner;
  out.state_design = learner::state_design_name(run.options.variant.state);
  out.greedy_max_steps = run.options.greedy_max_steps;
  out.seed = o.seed;
  out.layouts = run.layouts;
  out.final_greedy_layout_seed = run.final_layout_seed(scenario);
  out.episodes = run.result.episodes;
  out.greedy = run.result.greedy;
  out.moves = run.result.moves;
  out.train_seconds = run.result.train_seconds;
  out.q_states = learner::table_states(run.table);
  return out;
}

/// train's summary of a finished run.
template <env::CoverageWorld World>
TrainSummary train_summary(const RunOptions& o, const core::Scenario& scenario, const World& base,
                           const TrainRun<World>& run) {
  constexpr bool kPhysics = std::is_same_v<World, env::PhysicsCoverageWorld>;
  return make_train_summary(scenario, o.scenario, o.world,
                            world_facts(run.final_world(base), kPhysics),
                            train_outcome(o, scenario, run));
}

}  // namespace fieldcov::app
