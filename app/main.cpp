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
#include "app/commands.h"
#include "app/paper.h"
#include "app/progress.h"
#include "core/error.h"
#include "core/version.h"
#include "study/sweep.h"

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fieldcov: multi-robot field coverage by observation-based Q-learning"};
  app.set_version_flag("--version", fieldcov::kVersion);
  app.require_subcommand(1);

  RunOptions train_o;
  auto* train = app.add_subcommand("train", "train a Q-table on a scenario");
  add_scenario_options(train, train_o, true);
  train->add_option("--episodes", train_o.episodes, "training episodes (learner.episodes)");
  train
      ->add_option("--learner", train_o.learner,
                   "paper (the authors' learner, default) or tuned (observation + direction to "
                   "the nearest uncovered cell the robot claims, alpha 0.02, gamma 0.8, 3000 "
                   "episodes; docs/tuned-learner.md)")
      ->check(CLI::IsMember({"paper", "tuned"}));
  train->add_option("--layouts", train_o.layouts,
                    "train one table across K generated layouts ([field.random]), a new one "
                    "each episode: layout seeds from the scenario's seed on");
  bool no_figures = false;
  train->add_flag("--no-figures", no_figures,
                  "skip learning-curve.png/.svg and coverage.png (summary.md is still written)");
  train->add_option("--out", train_o.out,
                    "run directory (default runs/<scenario>-<world>-N<n>-d<delta>-s<seed>)");

  RunOptions eval_o;
  fieldcov::app::EvalOptions eval_e;
  auto* eval = app.add_subcommand("eval", "evaluate a policy: a Q-table greedily, or a baseline");
  add_scenario_options(eval, eval_o, true);
  eval->add_option("--policy", eval_e.policy,
                   "qtable.bin (trained in either world), or a baseline: random, frontier "
                   "(nearest known uncovered cell), planner (offline balanced regions and routes)")
      ->required();
  eval->add_option("--episodes", eval_o.episodes,
                   "evaluation episodes (default 10, or one per layout with --layouts)");
  eval->add_option("--epsilon", eval_e.epsilon,
                   "a qtable's exploration rate during evaluation (default 0: greedy; a small "
                   "rate breaks the cycles a greedy policy can fall into)");
  eval->add_option("--layout-seed", eval_o.layout_seed,
                   "evaluate on the layout generated from this seed ([field.random]), e.g. one "
                   "the policy never saw")
      ->check(kSeedCheck);
  eval->add_option("--layouts", eval_o.layouts,
                   "with --layout-seed S: cycle through layouts S .. S+K-1, one per episode");
  eval->add_option("--max-steps", eval_e.max_steps,
                   "step cap per episode (default learner.max_steps; physics world: at most 20 "
                   "per cell to cover)");
  eval->add_option("--out", eval_o.out, "write episodes.csv and summary.json here");
  eval->add_option("--video", eval_e.record.video, "MP4 video of the first episode (needs ffmpeg)")
      ->type_name("F.mp4");
  eval->add_option("--frames", eval_e.record.frames,
                   "the first episode's video frames as PNGs in this folder (grid: one per joint "
                   "step; physics: one per 1/fps simulated seconds)")
      ->type_name("DIR");
  eval->add_option("--fps", eval_e.record.fps, "video frames per second (default 10)");
  eval->add_option("--speed", eval_e.record.speed,
                   "physics videos: simulated seconds per video second (default: real time, "
                   "sped up to last at most 2 minutes)");
  eval->add_option("--size", eval_e.record.size, "frame size in pixels (default 640x640)")
      ->type_name("WxH");

  RunOptions render_o;
  std::string render_out;
  std::optional<std::string> render_size;
  auto* render = app.add_subcommand("render", "draw the field as loaded (to check a scenario)");
  add_scenario_options(render, render_o, false);
  render->add_option("--out", render_out, "PNG file to write")->required()->type_name("FILE.png");
  render->add_option("--size", render_size, "image size in pixels (default from the field)")
      ->type_name("WxH");

  RunOptions validate_o;
  auto* validate = app.add_subcommand("validate", "load and check a scenario, print a summary");
  add_scenario_options(validate, validate_o, false);

  RunOptions replay_o;
  std::string actions_csv, trace_out;
  auto* replay = app.add_subcommand("replay", "play a given action sequence and write the trace");
  add_scenario_options(replay, replay_o, false);
  replay->add_option("--actions", actions_csv, "CSV with header step,robot,action")->required();
  replay->add_option("--out", trace_out, "trace CSV to write")->required();

  fieldcov::study::SweepOptions sweep_o;
  auto* sweep = app.add_subcommand("sweep", "many trials (configurations x seeds), one table");
  sweep->add_option("sweep_file", sweep_o.path, "sweep file (.toml, see study/README.md)")
      ->required();
  sweep->add_option("--jobs", sweep_o.jobs, "worker threads (results do not depend on it)");
  sweep->add_option("--out", sweep_o.out,
                    "output folder (default sweeps/<sweep-file-stem>/); a rerun into it resumes");
  sweep->add_flag("--quiet", sweep_o.quiet, "no progress bar, no table on stdout");

  fieldcov::app::PaperOptions paper_o;
  auto* paper = app.add_subcommand(
      "paper", "the paper's Table I/II experiments beside the authors' numbers, with figures");
  paper->add_option("--seeds", paper_o.seeds, "exploration seeds per run (default 5)");
  paper->add_option("--out", paper_o.out, "output folder (default paper/)");
  paper->add_option("--world", paper_o.world, "grid (default) or physics")
      ->check(CLI::IsMember({"grid", "physics"}));
  paper->add_option("--jobs", paper_o.jobs, "worker threads (results do not depend on it)");
  paper->add_option("--scenario", paper_o.scenario, "the field (default the paper's)");
  paper->add_flag("--quiet", paper_o.quiet, "no progress bar");

  bool quick = false;
  std::string bench_scenario = "scenarios/paper-12x12.toml";
  auto* bench = app.add_subcommand(
      "bench", "throughput of training (both worlds) and rendering, printed as tables");
  bench->add_flag("--quick", quick, "fewer episodes and repeats");
  bench->add_option("--scenario", bench_scenario, "scenario to measure on");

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

  try {
    if (*train) {
      train_o.figures = !no_figures;
      return fieldcov::app::cmd_train(train_o);
    }
    if (*eval) return fieldcov::app::cmd_eval(eval_o, eval_e);
    if (*render) return fieldcov::app::cmd_render(render_o, render_out, render_size);
    if (*validate) return fieldcov::app::cmd_validate(validate_o);
    if (*replay) return fieldcov::app::cmd_replay(replay_o, actions_csv, trace_out);
    if (*paper) return fieldcov::app::cmd_paper(paper_o);
    if (*sweep) {
      sweep_o.progress = !sweep_o.quiet && fieldcov::app::Progress::stderr_is_terminal();
      return fieldcov::study::run_sweep(sweep_o);
    }
    if (*bench) return fieldcov::app::cmd_bench(bench_scenario, quick);
  } catch (const fieldcov::core::InputError& e) {
    std::fprintf(stderr, "fieldcov: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldcov: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
