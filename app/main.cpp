// fieldcov: multi-robot field coverage studies from the command line.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/bench.h"
#include "app/bench_scale.h"
#include "app/commands.h"
#include "app/paper.h"
#include "app/progress.h"
#include "app/sweep_cli.h"
#include "core/error.h"
#include "core/run_dir.h"
#include "core/version.h"

namespace {

using fieldcov::app::RunOptions;

// CLI11 alone would wrap "-1" silently to 2^64 - 1 and saturate values that overflow.
const CLI::Validator kSeedCheck(
    [](std::string& text) {
      std::uint64_t v = 0;
      const char* end = text.data() + text.size();
      const auto r = std::from_chars(text.data(), end, v);
      if (text.empty() || r.ec != std::errc{} || r.ptr != end) {
        return "expected an integer in [0, 2^64), got '" + text + "'";
      }
      return std::string();
    },
    "");

void add_scenario_options(CLI::App* cmd, RunOptions& o, bool with_learning) {
  cmd->add_option("scenario", o.scenario, "scenario file (.toml, or a MovingAI .map)")->required();
  cmd->add_option("--world", o.world, "grid or physics")->check(CLI::IsMember({"grid", "physics"}));
  cmd->add_option("--robots", o.robots, "number of robots (robots.count)");
  cmd->add_option("--delta", o.delta, "observation radius delta in cells (sensing.radius)");
  cmd->add_option("--set", o.sets, "override a scenario key: --set learner.alpha=0.1")
      ->type_name("KEY=VALUE");
  if (with_learning) {
    cmd->add_option("--seed", o.seed, "exploration seed")->check(kSeedCheck);
    cmd->add_flag("--quiet", o.quiet, "no progress bar");
  }
}

// --overwrite of the commands that write a run folder (core/run_dir.h).
CLI::Option* add_overwrite(CLI::App* cmd, bool& overwrite) {
  return cmd->add_flag("--overwrite", overwrite,
                       "replace the run the output folder holds (its files are removed first; "
                       "other files are kept)");
}

// Every subcommand's options, filled by CLI11.
struct Commands {
  RunOptions train, eval, render, validate, replay;
  std::string train_resume;  ///< train --resume DIR
  std::string paper_resume;  ///< paper --resume DIR
  std::string eval_resume;   ///< eval --resume DIR
  bool no_figures = false;
  fieldcov::app::EvalOptions eval_e;
  std::string render_out;
  std::optional<std::string> render_size;
  std::string actions_csv, trace_out;
  fieldcov::app::SweepCommand sweep;
  fieldcov::app::PaperOptions paper;
  bool quick = false;
  std::string bench_scenario = "scenarios/paper-12x12.toml";
  bool bench_scale = false;
  std::string bench_out;
};

CLI::App* add_train(CLI::App& app, Commands& c) {
  RunOptions& o = c.train;
  auto* train = app.add_subcommand("train", "train a Q-table on a scenario");
  add_scenario_options(train, o, true);
  train->add_option("--episodes", o.episodes, "training episodes (learner.episodes)");
  train
      ->add_option("--learner", o.learner,
                   "paper (the authors' learner, default) or tuned (observation + direction to "
                   "the nearest uncovered cell the robot claims, alpha 0.02, gamma 0.8, 3000 "
                   "episodes; docs/tuned-learner.md)")
      ->check(CLI::IsMember({"paper", "tuned"}));
  train->add_option("--layouts", o.layouts,
                    "train one table across K generated layouts ([field.random]), a new one "
                    "each episode: layout seeds from the scenario's seed on");
  train->add_flag("--no-figures", c.no_figures,
                  "skip learning-curve.png/.svg and coverage.png (summary.md is still written)");
  auto* out = train->add_option(
      "--out", o.out, "run directory (default runs/<scenario>-<world>-N<n>-d<delta>-s<seed>)");
  auto* overwrite = add_overwrite(train, o.overwrite);
  train
      ->add_option("--checkpoint-every", o.checkpoint_every,
                   "write DIR/checkpoint.bin every N episodes or every Ns seconds of training "
                   "(default 60s; removed when the run completes)")
      ->type_name("N|Ns");
  train
      ->add_option("--resume", c.train_resume,
                   "continue the interrupted (Ctrl-C, SIGTERM, killed) run in DIR from its "
                   "checkpoint, with the scenario and flags it was started with")
      ->type_name("DIR")
      ->excludes(out)
      ->excludes(overwrite);
  return train;
}

// --video, --frames and their settings: recording the first evaluation episode.
void add_record_options(CLI::App* eval, fieldcov::app::RecordOptions& r) {
  eval->add_option("--video", r.video, "MP4 video of the first episode (needs ffmpeg)")
      ->type_name("F.mp4");
  eval->add_option("--frames", r.frames,
                   "the first episode's video frames as PNGs in this folder (grid: one per joint "
                   "step; physics: one per 1/fps simulated seconds)")
      ->type_name("DIR");
  eval->add_option("--fps", r.fps, "video frames per second (default 10)");
  eval->add_option("--speed", r.speed,
                   "physics videos: simulated seconds per video second (default: real time, "
                   "sped up to last at most 2 minutes)");
  eval->add_option("--size", r.size, "frame size in pixels (default 640x640; fields over 64 cells a side: fitted in 1920x1080)")->type_name("WxH");
}

CLI::App* add_eval(CLI::App& app, Commands& c) {
  RunOptions& o = c.eval;
  fieldcov::app::EvalOptions& e = c.eval_e;
  auto* eval = app.add_subcommand("eval", "evaluate a policy: a Q-table greedily, or a baseline");
  add_scenario_options(eval, o, true);
  eval->add_option("--policy", e.policy,
                   "qtable.bin (trained in either world), or a baseline: random, frontier "
                   "(nearest known uncovered cell), planner (offline balanced regions and routes)")
      ->required();
  eval->add_option("--episodes", o.episodes,
                   "evaluation episodes (default 10, or one per layout with --layouts)");
  eval->add_option("--epsilon", e.epsilon,
                   "a qtable's exploration rate during evaluation (default 0: greedy; a small "
                   "rate breaks the cycles a greedy policy can fall into)");
  eval->add_option("--layout-seed", o.layout_seed,
                   "evaluate on the layout generated from this seed ([field.random]), e.g. one "
                   "the policy never saw")
      ->check(kSeedCheck);
  eval->add_option("--layouts", o.layouts,
                   "with --layout-seed S: cycle through layouts S .. S+K-1, one per episode");
  eval->add_option("--max-steps", e.max_steps,
                   "step cap per episode (default learner.max_steps; physics world: at most 20 "
                   "per cell to cover)");
  auto* out = eval->add_option("--out", o.out, "write episodes.csv and summary.json here");
  auto* overwrite = add_overwrite(eval, o.overwrite);
  eval->add_option("--checkpoint-every", o.checkpoint_every,
                   "with --out: write DIR/checkpoint.bin every N episodes or every Ns seconds "
                   "(default 60s; removed when the run completes)")
      ->type_name("N|Ns");
  eval->add_option("--resume", c.eval_resume,
                   "continue the interrupted (Ctrl-C, SIGTERM, killed) evaluation in DIR from its "
                   "checkpoint, with the scenario, policy and flags it was started with")
      ->type_name("DIR")
      ->excludes(out)
      ->excludes(overwrite);
  add_record_options(eval, e.record);
  return eval;
}

CLI::App* add_render(CLI::App& app, Commands& c) {
  auto* render = app.add_subcommand("render", "draw the field as loaded (to check a scenario)");
  add_scenario_options(render, c.render, false);
  render->add_option("--out", c.render_out, "PNG file to write")->required()->type_name("FILE.png");
  render->add_option("--size", c.render_size, "image size in pixels (default from the field)")
      ->type_name("WxH");
  return render;
}

CLI::App* add_validate(CLI::App& app, Commands& c) {
  auto* validate = app.add_subcommand("validate", "load and check a scenario, print a summary");
  add_scenario_options(validate, c.validate, false);
  return validate;
}

CLI::App* add_replay(CLI::App& app, Commands& c) {
  auto* replay = app.add_subcommand("replay", "play a given action sequence and write the trace");
  add_scenario_options(replay, c.replay, false);
  replay->add_option("--actions", c.actions_csv, "CSV with header step,robot,action")->required();
  replay->add_option("--out", c.trace_out, "trace CSV to write")->required();
  return replay;
}

CLI::App* add_paper(CLI::App& app, Commands& c) {
  fieldcov::app::PaperOptions& o = c.paper;
  auto* paper = app.add_subcommand(
      "paper", "the paper's Table I/II experiments beside the authors' numbers, with figures");
  paper->add_option("--seeds", o.seeds, "exploration seeds per run (default 5)");
  auto* out = paper->add_option("--out", o.out, "output folder (default paper/)");
  auto* overwrite = add_overwrite(paper, o.overwrite);
  paper
      ->add_option("--resume", c.paper_resume,
                   "continue the interrupted (Ctrl-C, SIGTERM, killed) paper run in DIR, with the "
                   "training runs it finished, given the options it was started with")
      ->type_name("DIR")
      ->excludes(out)
      ->excludes(overwrite);
  paper->add_option("--world", o.world, "grid (default) or physics")
      ->check(CLI::IsMember({"grid", "physics"}));
  paper->add_option("--jobs", o.jobs, "worker threads (results do not depend on it)");
  paper->add_option("--scenario", o.scenario, "the field (default the paper's)");
  paper->add_flag("--quiet", o.quiet, "no progress bar");
  return paper;
}

CLI::App* add_bench(CLI::App& app, Commands& c) {
  auto* bench = app.add_subcommand(
      "bench", "throughput of training (both worlds) and rendering, printed as tables");
  bench->add_flag("--quick", c.quick, "fewer episodes and repeats");
  bench->add_option("--scenario", c.bench_scenario, "scenario to measure on");
  auto* scale = bench->add_flag("--scale", c.bench_scale,
                                "instead: cost per joint step and per episode of every algorithm "
                                "against field side and robot count (docs/performance.md)");
  bench->add_option("--out", c.bench_out, "--scale's output folder (default bench-scale/)")
      ->needs(scale);
  return bench;
}

// Runs the parsed subcommand; bad input (core::InputError) exits 2 with one line, anything
// else 1.
int run(const CLI::App& app, Commands& c) {
  namespace a = fieldcov::app;
  try {
    if (app.got_subcommand("train")) {
      c.train.figures = !c.no_figures;
      if (!c.train_resume.empty()) {
        c.train.out = c.train_resume;
        c.train.resume = true;
      }
      return a::cmd_train(c.train);
    }
    if (app.got_subcommand("eval")) {
      if (!c.eval_resume.empty()) {
        c.eval.out = c.eval_resume;
        c.eval.resume = true;
      }
      return a::cmd_eval(c.eval, c.eval_e);
    }
    if (app.got_subcommand("render")) return a::cmd_render(c.render, c.render_out, c.render_size);
    if (app.got_subcommand("validate")) return a::cmd_validate(c.validate);
    if (app.got_subcommand("replay")) return a::cmd_replay(c.replay, c.actions_csv, c.trace_out);
    if (app.got_subcommand("paper")) {
      if (!c.paper_resume.empty()) {
        c.paper.out = c.paper_resume;
        c.paper.resume = true;
      }
      return a::cmd_paper(c.paper);
    }
    if (app.got_subcommand("sweep")) return c.sweep.run();
    if (app.got_subcommand("bench")) {
      if (c.bench_scale) return a::scale::cmd_bench_scale(c.quick, c.bench_out);
      return a::cmd_bench(c.bench_scenario, c.quick);
    }
  } catch (const fieldcov::core::InputError& e) {
    std::fprintf(stderr, "fieldcov: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldcov: error: %s\n", e.what());
    return 1;
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  fieldcov::core::set_process_command_line(argc, argv);
  CLI::App app{"fieldcov: multi-robot field coverage by observation-based Q-learning"};
  app.set_version_flag("--version", fieldcov::kVersion);
  app.require_subcommand(1);
  Commands c;
  for (auto* add : {add_train, add_eval, add_render, add_validate, add_replay, add_paper, add_bench}) {
    add(app, c);
  }
  c.sweep.add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fieldcov: %s\n", e.what());
    return 2;
  }
  return run(app, c);
}
