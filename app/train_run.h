#pragma once
// `fieldcov train` as a pipeline: options -> run (here) -> summary (app/summary.h) -> run
// directory (app/run_files.h) -> report (app/report.h) -> figures (app/train_figures.h).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <type_traits>

#include "app/commands.h"
#include "app/format.h"
#include "app/layouts.h"
#include "app/progress.h"
#include "app/resume.h"
#include "app/summary.h"
#include "app/train_figures.h"
#include "core/error.h"
#include "core/run_dir.h"
#include "env/grid_world.h"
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
  /// Episodes the run resumed after (--resume DIR with a checkpoint), else 0.
  int resumed_after = 0;
  /// The signal that stopped training (result.interrupted), else 0.
  int stop_signal = 0;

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

/// Joint steps per cell of the counting lower bound below which a default evaluation cap never
/// goes in the grid world (issue 13: learner.max_steps can be below the bound on large fields):
/// the default cap is max(learner.max_steps, kCapPerBound x the counting bound).
inline constexpr std::int64_t kCapPerBound = 10;

/// The step cap of an evaluation when --max-steps is not given: learner::default_eval_cap, and
/// in the grid world at least kCapPerBound times the field's counting lower bound (unchanged on
/// the library scenarios, whose bounds are far below learner.max_steps). train's greedy episode
/// keeps learner::default_eval_cap, so train's outputs do not change.
template <env::CoverageWorld World>
std::int64_t eval_cap_at_size(const World& world, const core::LearnerSpec& spec) {
  const std::int64_t cap = learner::default_eval_cap(world, spec);
  if constexpr (std::is_same_v<World, env::GridWorld>) {
    return std::max(cap, kCapPerBound * world.bounds().counting);
  } else {
    return cap;
  }
}

/// The learner's options of `fieldcov train`: --learner and learner.state, with what the user
/// set explicitly (--episodes, --set learner.KEY=...) winning over the named configuration.
template <env::CoverageWorld World>
learner::TrainOptions train_options(const RunOptions& o, const core::Scenario& scenario,
                                    const World& world) {
  return learner::make_train_options(scenario.learner, *learner::parse_learner_name(o.learner),
                                     explicit_keys(o), o.seed,
                                     learner::default_eval_cap(world, scenario.learner));
}

/// Fields of at least this many cells (the map's, walls included) get train's note on the tuned
/// learner's exact claims.
inline constexpr int kExactClaimsNoteCells = 64 * 64;

/// The note `fieldcov train` prints on stderr (unless --quiet) when the tuned learner's exact
/// claims (learner.state = "observation+claimed", eleven full-field searches per joint step) meet a
/// field of kExactClaimsNoteCells or more: there they run at a few ten thousand robot-moves/s,
/// and the incremental claims made for large fields at about a million. Results are unchanged.
template <env::CoverageWorld World>
void note_exact_claims_at_size(const RunOptions& o, const learner::TrainOptions& options,
                               const World& world) {
  if (o.quiet || options.variant.state != learner::StateDesign::ObservationClaimed) return;
  const auto& map = world.map();
  if (map.cols * map.rows < kExactClaimsNoteCells) return;
  std::fprintf(stderr,
               "fieldcov: note: the tuned learner's exact claims search the whole %d x %d field "
               "eleven times per joint step; --set "
               "learner.state=observation+claimed-incremental is the tuned learner made for "
               "large fields, about 50 times faster (docs/tuned-learner.md)\n",
               map.cols, map.rows);
}

/// Trains a table on `base` (or on --layouts K generated layouts), with a progress bar unless
/// --quiet or stderr is not a terminal. With `dir` (train's run folder): checkpoints every
/// --checkpoint-every, a stop at SIGINT / SIGTERM after a checkpoint (run.stop_signal), and with
/// --resume the run continues from the folder's checkpoint.
template <env::CoverageWorld World>
TrainRun<World> run_training(const RunOptions& o, const core::Scenario& scenario, const World& base,
                             core::RunDir* dir = nullptr) {
  TrainRun<World> run{train_options(o, scenario, base),
                      learner::make_qtable(base.delta(), base.actions()),
                      {},
                      o.layouts.value_or(1),
                      std::nullopt};
  check_layouts(scenario, run.layouts, "--layouts");
  note_exact_claims_at_size(o, run.options, base);
  const int episodes = run.options.learner.episodes;
  if (run.layouts > 1) run.cycle.emplace(scenario, scenario.layout_seed, run.layouts);
  // Checkpoints and --resume.
  std::optional<Checkpointer> checkpointer;
  std::optional<learner::Checkpoint> from;
  std::optional<StopSignals> signals;
  if (dir != nullptr) {
    const std::string run_text = train_run_text(o, learner::field_raster(base.map()).hash);
    if (o.resume) from = checkpoint_to_resume(dir->dir(), run_text);
    if (from) {
      if (static_cast<int>(from->progress.episodes.size()) > episodes) {
        throw core::InputError::message({dir->path(kCheckpointFile), 0, 0}, "checkpoint",
                                        "holds more episodes than the run has");
      }
      run.table = std::move(from->table);
      run.resumed_after = static_cast<int>(from->progress.episodes.size());
      run.options.control.resume = &from->progress;
      if (run.cycle) {
        // The cycle moves to the next layout at every reset: the one after the episodes done.
        typename World::State skip;
        for (int i = 0; i < run.resumed_after % run.layouts; ++i) run.cycle->reset(skip);
      }
      if (!o.quiet)
        std::fprintf(stderr, "fieldcov: resuming %s after episode %d of %d\n", dir->dir().c_str(),
                     run.resumed_after, episodes);
    } else if (o.resume && !o.quiet) {
      std::fprintf(stderr, "fieldcov: %s holds no checkpoint: training from episode 1\n",
                   dir->dir().c_str());
    }
    checkpointer.emplace(
        *dir, run_text,
        o.checkpoint_every ? parse_checkpoint_every(*o.checkpoint_every) : CheckpointEvery{},
        run.table);
    run.options.control.at_boundary = [&](const learner::TrainPoint& p) {
      return checkpointer->at_boundary(p);
    };
    signals.emplace();
  }
  Progress progress(episodes, !o.quiet && Progress::stderr_is_terminal(), "train");
  std::int64_t done = run.resumed_after;
  auto on_episode = [&](const learner::EpisodeStats& e) {
    done = e.episode;
    std::string line = "eps " + fmt_fixed(e.epsilon, 3) + "  steps " + std::to_string(e.steps) +
                       "  states " + std::to_string(e.q_states);
    if (e.physics) line += "  sim " + fmt_fixed(e.sim_time_s, 0) + " s";
    progress.update(e.episode, line);
  };
  // Joint steps inside long episodes (only with a bar: no bar, no hook).
  const learner::StepHook inside = [&](std::int64_t steps) { progress.update_inside(done, steps); };
  const learner::ScopedStepHook hook(progress.enabled() ? &inside : nullptr);
  run.result = run.cycle ? train_on_layouts(*run.cycle, run.options, run.table, on_episode)
                         : learner::train_on(base, run.options, run.table, on_episode);
  progress.finish();
  if (checkpointer) run.stop_signal = checkpointer->signal();
  run.options.control = {};  // it pointed into this frame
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
