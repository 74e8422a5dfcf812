#include "app/commands.h"

#include <array>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/field_render.h"
#include "app/format.h"
#include "app/layouts.h"
#include "app/paper.h"
#include "app/progress.h"
#include "app/recording.h"
#include "app/replay.h"
#include "app/resume.h"
#include "app/report.h"
#include "app/run_files.h"
#include "app/summary.h"
#include "app/train_figures.h"
#include "app/train_run.h"
#include "baselines/baseline.h"
#include "core/io.h"
#include "core/run_dir.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/world.h"
#include "learner/designs.h"
#include "learner/runner.h"
#include "render/gl_context.h"

namespace fieldcov::app {

namespace {

void check_world(const RunOptions& o) {
  if (o.world == "grid" || o.world == "physics") return;
  throw core::InputError({"--world", 0, 0}, "world", "grid or physics", "'" + o.world + "'");
}

// Builds the world --world names and calls f(world).
template <class F>
int with_world(const RunOptions& o, const core::Scenario& s, F&& f) {
  check_world(o);
  if (o.world == "physics") {
    const env::PhysicsCoverageWorld world(s);
    return f(world);
  }
  const env::GridWorld world(s);
  return f(world);
}

template <env::CoverageWorld World>
constexpr bool is_physics() {
  return std::is_same_v<World, env::PhysicsCoverageWorld>;
}

std::string scenario_stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

template <env::CoverageWorld World>
std::string default_run_dir(const RunOptions& o, const World& w) {
  return "runs/" + scenario_stem(o.scenario) + "-" + o.world + "-N" + std::to_string(w.robots()) +
         "-d" + std::to_string(w.delta()) + "-s" + std::to_string(o.seed);
}

}  // namespace

std::vector<std::string> explicit_keys(const RunOptions& o) {
  std::vector<std::string> keys;
  if (o.robots) keys.emplace_back("robots.count");
  if (o.delta) keys.emplace_back("sensing.radius");
  if (o.episodes) keys.emplace_back("learner.episodes");
  for (const std::string& text : o.sets) keys.push_back(core::parse_override(text).key);
  return keys;
}

core::Scenario load_with_flags(const RunOptions& o) {
  std::vector<core::Override> overrides;
  if (o.robots)
    overrides.push_back(
        {"robots.count", std::to_string(*o.robots), "--robots " + std::to_string(*o.robots)});
  if (o.delta)
    overrides.push_back(
        {"sensing.radius", std::to_string(*o.delta), "--delta " + std::to_string(*o.delta)});
  if (o.episodes)
    overrides.push_back({"learner.episodes", std::to_string(*o.episodes),
                         "--episodes " + std::to_string(*o.episodes)});
  for (const std::string& s : o.sets) overrides.push_back(core::parse_override(s));
  return core::load_scenario(o.scenario, overrides);
}

namespace {

// summary.md is written even when no figures are drawn (--no-figures, or no GL context).
template <env::CoverageWorld World>
TrainFigures train_figures_of(const TrainSummary& s, const core::Scenario& scenario,
                              const World& world) {
  TrainFigures figures;
  figures.steps_max = s.steps_max;
  figures.steps_min = s.steps_min;
  figures.steps_avg = s.steps_avg_after_500;
  figures.long_run = s.long_run;
  figures.seed = s.seed;
  figures.greedy_max_steps = s.greedy_max_steps;
  if (const PaperRow* p = paper_row(scenario, world.robots(), world.delta()))
    figures.paper = std::array<double, 3>{p->max, p->min, p->avg};
  return figures;
}

// summary.md, then (unless --no-figures) the figures; 1 when they could not be drawn.
template <env::CoverageWorld World>
int write_train_pictures(const RunOptions& o, const std::string& dir,
                         const core::Scenario& scenario, const World& world, TrainRun<World>& run,
                         const TrainSummary& summary) {
  const TrainFigures figures = train_figures_of(summary, scenario, world);
  core::write_file_atomic(dir + "/summary.md", summary_md(scenario, world, run.result, figures));
  if (o.figures) {
    try {
      write_train_figures(dir, scenario, world, run.result, run.table, figures);
    } catch (const render::RenderError& e) {
      std::fprintf(stderr, "fieldcov: figures not drawn (summary.md and results are written): %s\n",
                   e.what());
      return 1;
    }
  }
  std::fputs(train_figures_line(dir, o.figures).c_str(), stdout);
  return 0;
}

template <env::CoverageWorld World>
int train_in(const RunOptions& o, const core::Scenario& scenario, const World& base) {
  const std::string dir = o.out.empty() ? default_run_dir(o, base) : o.out;
  core::RunDir run_dir(dir, core::process_command_line("train"),
                       {.overwrite = o.overwrite, .resume = o.resume});
  TrainRun<World> run = run_training(o, scenario, base, &run_dir);
  if (run.result.interrupted) {
    // SIGINT / SIGTERM between episodes: the checkpoint is written; the run is interrupted.
    run_dir.finish(core::RunStatus::Interrupted);
    std::fprintf(stderr,
                 "fieldcov: train stopped by %s after episode %zu of %d; checkpoint in %s/%s "
                 "(continue with the same command and --resume %s)\n",
                 run.stop_signal == SIGTERM ? "SIGTERM" : "SIGINT", run.result.episodes.size(),
                 run.options.learner.episodes, dir.c_str(), kCheckpointFile, dir.c_str());
    return stopped_exit_status(run.stop_signal);
  }
  // A location table keeps the field of its first episode (eval refuses it on another).
  learner::record_field(run.table, (run.cycle ? run.cycle->world(0) : base).map());
  const TrainSummary summary = train_summary(o, scenario, base, run);
  write_train_files(dir, run.result.episodes, run.table, summary);
  std::fputs(train_report(summary, scenario, dir).c_str(), stdout);
  const int status = write_train_pictures(o, dir, scenario, run.final_world(base), run, summary);
  remove_checkpoint(run_dir);
  run_dir.finish(core::RunStatus::Complete);
  return status;
}

}  // namespace

int cmd_train(const RunOptions& o) {
  check_world(o);
  if (o.checkpoint_every) parse_checkpoint_every(*o.checkpoint_every);  // before the folder opens
  const core::Scenario scenario = load_with_flags(o);
  return with_world(o, scenario, [&](const auto& world) { return train_in(o, scenario, world); });
}

namespace {

// The policy eval runs: a Q-table (greedily, or exploring at --epsilon), a baseline, or random.
struct EvalPolicy {
  std::optional<learner::AnyQTable> table;
  learner::QTableInfo info;
  bool builtin = false;  ///< random, frontier or planner
  std::optional<baselines::BaselineKind> baseline;
};

void check_epsilon(const EvalOptions& e, const EvalPolicy& p) {
  if (!(e.epsilon >= 0.0 && e.epsilon <= 1.0))
    throw core::InputError({"--epsilon", 0, 0}, "epsilon", "a rate in [0, 1]",
                           fmt_double(e.epsilon));
  if (e.epsilon > 0.0 && !p.table) {
    throw core::InputError::message({"--epsilon", 0, 0}, "epsilon",
                                    "only a qtable policy explores; the baselines and random "
                                    "take no --epsilon");
  }
}

std::string field_text(const learner::FieldRaster& f) {
  return std::to_string(f.cols) + " x " + std::to_string(f.rows) + " field (raster hash " +
         fmt_printf("%016llx", static_cast<unsigned long long>(f.hash)) + ")";
}

// A location table's keys are cell indices of the raster it was trained on: refused on another.
void check_table_field(const std::string& policy, const learner::QTableInfo& info,
                       const discretizer::GridMap& map) {
  if (info.design != learner::StateDesign::Location) return;
  if (!info.field) {
    std::fprintf(stderr,
                 "fieldcov: warning: %s: a location table of format version 1 records no field; "
                 "it is not checked against this one\n",
                 policy.c_str());
    return;
  }
  const learner::FieldRaster here = learner::field_raster(map);
  if (*info.field == here) return;
  throw core::InputError::message(
      {policy, 0, 0}, "qtable.field",
      "a location-state table trained on a " + field_text(*info.field) +
          " does not fit this " + field_text(here) +
          ": its keys are cells of the field it was trained on (observation tables are portable)");
}

// A table fits a world of its radius and move set.
template <env::CoverageWorld World>
void check_table_fits(const RunOptions& o, const EvalOptions& e, const EvalPolicy& p,
                      const World& world) {
  if (!p.table) return;
  if (p.info.delta != world.delta()) {
    throw core::InputError({e.policy, 0, 0}, "qtable.header.delta",
                           "delta " + std::to_string(world.delta()) + " (the run's --delta)",
                           std::to_string(p.info.delta));
  }
  if (p.info.actions != world.actions()) {
    throw core::InputError(
        {e.policy, 0, 0}, "qtable.header.actions",
        std::to_string(world.actions()) + " actions (robots.actions of " + o.scenario + ")",
        std::to_string(p.info.actions));
  }
  check_table_field(e.policy, p.info, world.map());
}

// The worlds eval's episodes run on: `base`, or (--layout-seed S / --layouts K) episode k on
// layout S + (k - 1) mod K.
template <env::CoverageWorld World>
struct EvalWorlds {
  EvalWorlds(const RunOptions& o, const core::Scenario& scenario, const World& base)
      : base(base),
        on_layouts(o.layouts || o.layout_seed),
        layouts(o.layouts.value_or(1)),
        layout_seed(o.layout_seed.value_or(scenario.layout_seed)) {
    check_layouts(scenario, layouts, "--layouts");
    if (on_layouts) cycle.emplace(scenario, layout_seed, layouts);
  }
  const World& of(int k) const { return cycle ? cycle->world((k - 1) % layouts) : base; }

  const World& base;
  bool on_layouts;
  int layouts;
  std::uint64_t layout_seed;
  std::optional<LayoutCycle<World>> cycle;
};

// How many episodes, and their step cap; checked.
struct EvalSize {
  int episodes = 0;
  std::int64_t cap = 0;
};

template <env::CoverageWorld World>
EvalSize eval_size(const RunOptions& o, const EvalOptions& e, const core::Scenario& scenario,
                   const EvalWorlds<World>& worlds) {
  const EvalSize n{o.episodes.value_or(worlds.on_layouts ? worlds.layouts : 10),
                   e.max_steps.value_or(eval_cap_at_size(worlds.of(1), scenario.learner))};
  if (n.episodes < 1)
    throw core::InputError({"--episodes", 0, 0}, "episodes", ">= 1", std::to_string(n.episodes));
  if (n.cap < 1)
    throw core::InputError({"--max-steps", 0, 0}, "max_steps", ">= 1", std::to_string(n.cap));
  return n;
}

// Joint steps per cell to cover that a recorded grid-world episode runs at most (the physics
// world's evaluation cap is the same): a video of a policy that neither finishes nor cycles
// (one that explores) stays minutes long, not hours.
constexpr std::int64_t kVideoStepsPerCell = 20;

// The step cap of a recorded episode: eval's, and in the grid world at most kVideoStepsPerCell
// per cell to cover.
template <env::CoverageWorld World>
std::int64_t video_cap(const World& world, std::int64_t cap) {
  if constexpr (is_physics<World>()) {
    return cap;
  } else {
    return std::min<std::int64_t>(cap, kVideoStepsPerCell * std::max(1, world.target_cells()));
  }
}

// Whether two folder names are the same folder ("" is none).
bool same_folder(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code ec;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

// eval's episodes, the first one recorded when --video or --frames asks.
template <env::CoverageWorld World>
struct EvalEpisodes {
  std::vector<learner::EpisodeStats> episodes;
  int frames = 0;  ///< frames recorded of episode 1
  PixelSize frame_size;
  int resumed_after = 0;  ///< episodes an interrupted run had done (--resume), else 0
  int stop_signal = 0;    ///< SIGINT / SIGTERM stopped the run after `episodes`, else 0
};

// eval --out's checkpoints: between episodes, the episodes done and the evaluation stream
// (learner/checkpoint.h's format, with an empty table: the policy is the --policy file).
template <env::CoverageWorld World>
struct EvalCheckpoints {
  EvalCheckpoints(core::RunDir& dir, const RunOptions& o, const EvalOptions& e, const World& w)
      : text(eval_run_text(o, e.policy, e.epsilon, e.max_steps,
                           learner::field_raster(w.map()).hash)),
        checkpointer(dir, text,
                     o.checkpoint_every ? parse_checkpoint_every(*o.checkpoint_every)
                                        : CheckpointEvery{},
                     no_table) {}
  const learner::AnyQTable no_table = learner::make_qtable(1, 4);
  std::string text;
  Checkpointer checkpointer;
  StopSignals signals;
};

template <env::CoverageWorld World>
EvalEpisodes<World> run_eval_episodes(const RunOptions& o, const EvalOptions& e,
                                      const core::Scenario& scenario, EvalPolicy& p,
                                      const EvalWorlds<World>& worlds, const EvalSize& n,
                                      core::RunDir* dir) {
  auto episode = [&](const World& w, core::Rng& rng) {
    if (p.table && e.epsilon > 0.0) return learner::evaluate_on(w, *p.table, rng, e.epsilon, n.cap);
    if (p.table) return learner::greedy_on(w, *p.table, n.cap);
    if (p.baseline) return baselines::baseline_episode(w, *p.baseline, n.cap);
    return learner::random_on(w, rng, n.cap);
  };
  const bool recording = !e.record.video.empty() || !e.record.frames.empty();
  EvalEpisodes<World> out;
  if (recording) out.frame_size = check_record_options(e.record, &worlds.of(1).map());
  core::Rng rng(o.seed, "evaluation");
  learner::TrainResult so_far;  // the episodes done, as a checkpoint holds them
  std::optional<EvalCheckpoints<World>> checkpoints;
  if (dir != nullptr) {
    checkpoints.emplace(*dir, o, e, worlds.of(1));
    std::optional<learner::Checkpoint> from;
    if (o.resume) from = checkpoint_to_resume(dir->dir(), checkpoints->text);
    if (from) {
      if (static_cast<int>(from->progress.episodes.size()) > n.episodes ||
          !rng.set_state(from->progress.rng)) {
        throw core::InputError::message({dir->path(kCheckpointFile), 0, 0}, "checkpoint",
                                        "does not fit this evaluation");
      }
      so_far.episodes = std::move(from->progress.episodes);
      out.resumed_after = static_cast<int>(so_far.episodes.size());
      if (!o.quiet)
        std::fprintf(stderr, "fieldcov: resuming %s after episode %d of %d\n",
                     dir->dir().c_str(), out.resumed_after, n.episodes);
    } else if (o.resume && !o.quiet) {
      std::fprintf(stderr, "fieldcov: %s holds no checkpoint: evaluating from episode 1\n",
                   dir->dir().c_str());
    }
  }
  RecordOptions record = e.record;
  if (is_physics<World>() && recording && record.speed == 0) {
    // The automatic playback speed needs the episode's length: run it once unrecorded (it is
    // deterministic; a copy of the random stream gives the same draws).
    core::Rng probe = rng;
    record.episode_sim_seconds = episode(worlds.of(1), probe).sim_time_s;
  }
  Progress progress(n.episodes, !o.quiet && Progress::stderr_is_terminal(), "eval");
  // Joint steps inside long episodes (only with a bar: no bar, no hook).
  int done = out.resumed_after;
  const learner::StepHook inside = [&](std::int64_t steps) { progress.update_inside(done, steps); };
  const learner::ScopedStepHook hook(progress.enabled() ? &inside : nullptr);
  for (int k = out.resumed_after + 1; k <= n.episodes; ++k) {
    done = k - 1;
    learner::EpisodeStats s =
        recording && k == 1
            ? record_episode(scenario, worlds.of(1),
                             PolicyRef{p.table ? &*p.table : nullptr, p.baseline, e.epsilon}, rng,
                             video_cap(worlds.of(1), n.cap), p.builtin ? e.policy : std::string("qtable"), record,
                             out.frame_size, &out.frames)
            : episode(worlds.of(k), rng);
    s.episode = k;
    so_far.episodes.push_back(s);
    progress.update(k, "steps " + std::to_string(s.steps));
    // A checkpoint when one is due or a signal came; a signal stops the run here.
    if (checkpoints && k < n.episodes &&
        checkpoints->checkpointer.at_boundary({k, e.epsilon, rng, so_far, 0.0})) {
      out.stop_signal = checkpoints->checkpointer.signal();
      break;
    }
  }
  progress.finish();
  out.episodes = std::move(so_far.episodes);
  return out;
}

template <env::CoverageWorld World>
EvalSummary eval_summary(const RunOptions& o, const EvalOptions& e, const core::Scenario& scenario,
                         const EvalPolicy& p, const EvalWorlds<World>& worlds, const EvalSize& n,
                         const std::vector<learner::EpisodeStats>& episodes) {
  EvalRun run;
  run.policy = e.policy;
  run.builtin = p.builtin;
  run.epsilon = e.epsilon;
  run.seed = o.seed;
  run.max_steps = n.cap;
  if (worlds.on_layouts) run.layouts = worlds.layouts;
  run.layout_seed = worlds.layout_seed;
  run.episodes = episodes;
  // Each episode against its own layout's bound.
  for (const learner::EpisodeStats& s : episodes)
    run.parity.push_back(worlds.of(s.episode).bounds().parity);
  return make_eval_summary(scenario, o.world, world_facts(worlds.of(1), is_physics<World>()), run);
}

std::string recording_report(const RecordOptions& r, int frames, PixelSize size) {
  std::string out;
  if (!r.video.empty())
    out += fmt_printf("video of episode 1 (%d frames, %dx%d) in %s\n", frames, size.width,
                      size.height, r.video.c_str());
  if (!r.frames.empty())
    out += fmt_printf("frames of episode 1 (%d PNGs) in %s/\n", frames, r.frames.c_str());
  return out;
}

template <env::CoverageWorld World>
int eval_in(const RunOptions& o, const EvalOptions& e, const core::Scenario& scenario,
            const World& base, EvalPolicy& policy) {
  const EvalWorlds<World> worlds(o, scenario, base);
  check_epsilon(e, policy);
  check_table_fits(o, e, policy, worlds.of(1));
  const EvalSize n = eval_size(o, e, scenario, worlds);
  if (o.resume && (!e.record.video.empty() || !e.record.frames.empty())) {
    throw core::InputError::message({"--resume", 0, 0}, "--resume",
                                    "not with --video or --frames (they record episode 1)");
  }
  std::optional<core::RunDir> run_dir;
  if (!o.out.empty())
    run_dir.emplace(o.out, core::process_command_line("eval"),
                    core::OpenMode{.overwrite = o.overwrite, .resume = o.resume});
  // --frames DIR is a run folder of its own (unless it is --out's): a second recording into it
  // is refused unless --overwrite, which removes the earlier frames first, so frames of two
  // episodes never mix.
  std::optional<core::RunDir> frames_dir;
  if (!e.record.frames.empty() && !same_folder(e.record.frames, o.out))
    frames_dir.emplace(e.record.frames, core::process_command_line("eval"),
                       core::OpenMode{.overwrite = o.overwrite});
  const EvalEpisodes<World> run =
      run_eval_episodes(o, e, scenario, policy, worlds, n, run_dir ? &*run_dir : nullptr);
  if (run.stop_signal != 0) {
    run_dir->finish(core::RunStatus::Interrupted);
    std::fprintf(stderr,
                 "fieldcov: eval stopped by %s after episode %zu of %d; checkpoint in %s/%s "
                 "(continue with the same command and --resume %s)\n",
                 run.stop_signal == SIGTERM ? "SIGTERM" : "SIGINT", run.episodes.size(),
                 n.episodes, o.out.c_str(), kCheckpointFile, o.out.c_str());
    return stopped_exit_status(run.stop_signal);
  }
  const EvalSummary summary = eval_summary(o, e, scenario, policy, worlds, n, run.episodes);
  if (run_dir) {
    write_eval_files(o.out, run.episodes, summary);
    remove_checkpoint(*run_dir);
  }
  std::fputs(eval_report(summary, o.out).c_str(), stdout);
  std::fputs(recording_report(e.record, run.frames, run.frame_size).c_str(), stdout);
  if (frames_dir) frames_dir->finish(core::RunStatus::Complete);
  if (run_dir) run_dir->finish(core::RunStatus::Complete);
  return 0;
}

// The policy of --policy: a built-in name, or a qtable.bin, loaded.
EvalPolicy load_policy(const std::string& name) {
  EvalPolicy p;
  p.builtin = name == "random" || name == "frontier" || name == "planner";
  p.baseline = baselines::parse_baseline(name);
  if (!p.builtin) p.table = learner::load_qtable(name, &p.info);
  return p;
}

}  // namespace

int cmd_eval(const RunOptions& o, const EvalOptions& e) {
  check_world(o);
  EvalPolicy policy = load_policy(e.policy);
  RunOptions flags = o;
  flags.episodes.reset();  // eval's --episodes counts evaluation episodes, not learner.episodes
  // The policy fixes the radius and the move set unless the user asks for others.
  if (policy.table && !flags.delta) flags.delta = policy.info.delta;
  const core::Scenario scenario = load_with_flags(flags);
  return with_world(o, scenario,
                    [&](const auto& world) { return eval_in(o, e, scenario, world, policy); });
}

int cmd_render(const RunOptions& o, const std::string& out,
               const std::optional<std::string>& size) {
  check_world(o);
  if (size) parse_size(*size, "--size", false);
  check_writable_file(out, "--out");
  const core::Scenario s = load_with_flags(o);
  return with_world(o, s, [&](const auto& world) { return cmd_render(s, world, out, size); });
}

namespace {

template <env::CoverageWorld World>
int validate_in(const RunOptions& o, const core::Scenario& s, const World& world) {
  const auto& map = world.map();
  std::printf("scenario     %s (%s)\n", s.name.c_str(), o.scenario.c_str());
  if (!s.description.empty()) std::printf("description  %s\n", s.description.c_str());
  std::printf("grid         %d x %d cells of %g m\n", map.cols, map.rows, s.field.cell_size);
  const int unreachable = world.free_cells() - world.target_cells();
  std::printf("free cells   %d (%d reachable from the starts, %d unreachable)\n",
              world.free_cells(), world.target_cells(), unreachable);
  if (unreachable > 0) {
    std::printf("unreachable ");
    int shown = 0;
    for (int r = 0; r < map.rows; ++r) {
      for (int c = 0; c < map.cols; ++c) {
        if (map.at(c, r) == discretizer::CellClass::Free &&
            !world.target_mask()[map.index({c, r})] && shown++ < 20) {
          std::printf(" [%d,%d]", c, r);
        }
      }
    }
    std::printf("%s\n", shown > 20 ? " ..." : "");
  }
  std::printf("robots       %d, starts", world.robots());
  for (const core::Cell& c : world.starts()) std::printf(" [%d,%d]", c.col, c.row);
  std::printf("\nsensing      delta %d (%dx%d window), %d actions\n", world.delta(),
              discretizer::window_side(world.delta()), discretizer::window_side(world.delta()),
              world.actions());
  std::printf("bounds       %lld joint steps (counting), %lld (parity)\n",
              static_cast<long long>(world.bounds().counting),
              static_cast<long long>(world.bounds().parity));
  std::printf("learner      alpha %g gamma %g epsilon %g decay %g, %d episodes\n", s.learner.alpha,
              s.learner.gamma, s.learner.epsilon, s.learner.decay, s.learner.episodes);
  if constexpr (is_physics<World>()) {
    std::printf(
        "physics      robot radius %g m, max speed %g m/s, max accel %g m/s^2, dt %g s, "
        "%d/%d iterations\n",
        s.robots.radius, s.robots.max_speed, s.robots.max_accel, s.physics.dt,
        s.physics.velocity_iterations, s.physics.position_iterations);
    std::printf("sensing      %s, occlusion %s, memory %s\n",
                s.sensing.shape == core::SensingShape::Disc ? "disc" : "square",
                s.sensing.occlusion ? "on" : "off",
                s.sensing.memory == core::SensingMemory::Shared ? "shared" : "none");
  }
  std::printf("world        %s\nok\n", o.world.c_str());
  return 0;
}

}  // namespace

int cmd_validate(const RunOptions& o) {
  check_world(o);
  const core::Scenario s = load_with_flags(o);
  return with_world(o, s, [&](const auto& world) { return validate_in(o, s, world); });
}

int cmd_replay(const RunOptions& o, const std::string& actions_csv, const std::string& trace_out) {
  check_world(o);
  const core::Scenario s = load_with_flags(o);
  return with_world(o, s, [&](const auto& world) {
    const ActionScript script =
        parse_action_csv(core::read_file_bounded(actions_csv, kMaxActionsBytes, "actions"),
                         actions_csv, world.robots(), world.actions());
    core::write_file_atomic(trace_out, replay_trace(world, script));
    std::printf("replayed %zu steps of %d robots; trace in %s\n", script.size(), world.robots(),
                trace_out.c_str());
    return 0;
  });
}

}  // namespace fieldcov::app
