#pragma once
// The fieldcov subcommands. Each returns the process exit status and throws core::InputError
// for bad input (main turns it into one line on stderr and exit status 2).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/recording.h"
#include "core/scenario.h"

namespace fieldcov::app {

/// Options shared by the commands that run a scenario.
struct RunOptions {
  std::string scenario;           ///< path of a .toml scenario
  std::string world = "grid";     ///< "grid" or "physics"
  std::optional<int> robots;      ///< --robots: robots.count
  std::optional<int> delta;       ///< --delta: sensing.radius (cells)
  std::optional<int> episodes;    ///< --episodes: learner.episodes (train) / episode count (eval)
  std::uint64_t seed = 1;         ///< --seed: exploration seed
  std::vector<std::string> sets;  ///< --set KEY=VALUE
  std::string out;                ///< --out DIR ("" = default run directory)
  bool overwrite = false;         ///< --overwrite: replace the run the --out folder holds
  /// train / eval --resume DIR (`out` is DIR then): continue the interrupted run in DIR from
  /// its checkpoint (app/resume.h).
  bool resume = false;
  /// train / eval --checkpoint-every N | Ns (app/resume.h); default every 60 s.
  std::optional<std::string> checkpoint_every;
  bool quiet = false;             ///< --quiet: no progress bar
  std::string learner = "paper";  ///< --learner paper|tuned (train)
  bool figures = true;            ///< train: false with --no-figures (summary.md still written)
  /// --layouts K: train: one table across K generated layouts (layout seeds from the scenario's
  /// seed on); eval: cycle through K layouts from --layout-seed.
  std::optional<int> layouts;
  std::optional<std::uint64_t> layout_seed;  ///< --layout-seed S (eval): the first layout's seed
};

/// Loads the scenario of `o` with its flags applied as overrides.
core::Scenario load_with_flags(const RunOptions& o);
/// The scenario keys the flags of `o` set explicitly (--robots, --delta, --episodes, --set), for
/// learner::learner_options: what the user sets wins over a named learner configuration.
std::vector<std::string> explicit_keys(const RunOptions& o);

/// `fieldcov train`.
int cmd_train(const RunOptions& o);

/// Extra options of `fieldcov eval`.
struct EvalOptions {
  std::string policy;                     ///< qtable.bin path, or "random" / "frontier" / "planner"
  std::optional<std::int64_t> max_steps;  ///< step cap per episode (default learner.max_steps)
  RecordOptions record;                   ///< --video / --frames of the first episode
  double epsilon = 0.0;  ///< --epsilon: a qtable's exploration rate in evaluation (0 = greedy)
};
/// `fieldcov eval`.
int cmd_eval(const RunOptions& o, const EvalOptions& e);

/// `fieldcov render`: draws the scenario as loaded into the PNG `out` (`size` "WxH" or default).
int cmd_render(const RunOptions& o, const std::string& out, const std::optional<std::string>& size);

/// `fieldcov validate`.
int cmd_validate(const RunOptions& o);

/// `fieldcov replay`: plays `actions_csv`, writes the trace to `trace_out`.
int cmd_replay(const RunOptions& o, const std::string& actions_csv, const std::string& trace_out);

}  // namespace fieldcov::app
