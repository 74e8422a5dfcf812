#pragma once
// The sweep file: a scenario, lists of values for any keys, seeds, evaluation settings.
//
//   scenario = "../scenarios/paper-12x12.toml"   # relative to the sweep file's folder
//   seeds = 5                                     # seeds 1..5, or a list: [1, 2, 7]
//   name = "robots-delta"                         # optional: title of table.md (default: stem)
//   description = "..."                           # optional: a line under the title
//   [vary]                                        # the cross product of these lists
//   "robots.count" = [1, 2, 3]                    # any scenario key, dotted (quoted or nested)
//   "sensing.radius" = [1, 2]
//   world = ["grid"]                              # "grid" | "physics" (default ["grid"])
//   policy = ["qlearning", "random"]              # "qlearning" | "random" | "frontier" |
//                                                 # "planner" (default ["qlearning"])
//   learner = ["paper", "tuned"]                  # "paper" | "tuned": the learner a qlearning
//                                                 # trial trains (default ["paper"])
//   [set]                                         # fixed overrides for every trial
//   "learner.episodes" = 300                      # (world / policy / learner may be set here too)
//   [eval]
//   episodes = 1      # evaluation episodes per trial (greedy after training / baseline runs)
//   max_steps = 2000  # step cap of an evaluation episode (default: as `fieldcov eval`)
//   [output]
//   keep = ["qtable", "curves"]  # per-trial artifacts under trials/<hash>/ (default: none):
//                                # qtable.bin (qlearning); episodes.csv and learning-curve.svg,
//                                # .png (the curve: qlearning only)
//
// A configuration is one value of every varied key; configurations are numbered in the cross
// product's order, the first varied key (in file order) changing slowest. A trial is one
// configuration x one seed. Scenario keys are applied as core::Override whose origin names the
// sweep file, line and column of the value, so the scenario loader's messages point there.
//
// `learner = "tuned"` (a string) is the sweep's learner axis; `learner.alpha = ...` (a dotted
// key, i.e. a table) is the scenario's [learner] section, so the two never clash. Bad input is
// answered in the scenario loader's words (core/toml_diagnostics.h).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/scenario.h"
#include "learner/options.h"

namespace fieldcov::study {

/// The world a trial runs in.
enum class WorldKind : std::uint8_t { Grid, Physics };
/// The policy a trial evaluates.
enum class PolicyKind : std::uint8_t { QLearning, Random, Frontier, Planner };
/// The learner a Q-learning trial trains: the paper's, or the tuned one (`fieldcov train
/// --learner tuned`): the learner's own names (learner/options.h).
using LearnerKind = learner::LearnerName;

/// "grid" / "physics".
const char* world_name(WorldKind w);
/// "qlearning" / "random" / "frontier" / "planner".
const char* policy_name(PolicyKind p);
/// "paper" / "tuned".
using learner::learner_name;

/// One value of a key, as written in the sweep file.
struct KeyValue {
  std::string key;             ///< dotted scenario key, or "world" / "policy" / "learner"
  std::string text;            ///< canonical TOML text of the value ("2", "0.1", "\"disc\"")
  std::string display;         ///< the value for tables (strings without quotes)
  core::SourceLocation where;  ///< of the value in the sweep file
};

/// A key of [vary] with its list of values.
struct VariedKey {
  std::string key;
  std::vector<KeyValue> values;  ///< at least one
  core::SourceLocation where;    ///< of the key's list
};

/// A parsed, checked sweep file (scenario keys are checked when configurations are loaded).
struct SweepSpec {
  std::string path;              ///< the sweep file as given
  std::string name;              ///< `name`, else the file's stem
  std::string description;       ///< `description`, or ""
  std::string scenario_written;  ///< `scenario` as written
  std::string scenario_path;     ///< `scenario` resolved against the sweep file's folder
  core::SourceLocation scenario_where;
  std::vector<std::uint64_t> seeds;  ///< distinct, in the order given
  std::vector<VariedKey> vary;       ///< in file order
  std::vector<KeyValue> set;         ///< in file order
  int eval_episodes = 1;
  std::optional<std::int64_t> eval_max_steps;  ///< nullopt: the CLI's default cap
  /// [output] keep: the per-trial artifacts to write (not part of a trial's description: the
  /// results do not depend on them; a resumed trial without them is computed again).
  bool keep_qtable = false;  ///< "qtable": trials/<hash>/qtable.bin
  bool keep_curves = false;  ///< "curves": trials/<hash>/episodes.csv, learning-curve.svg/.png
};

/// One configuration: one value of every varied key.
struct Configuration {
  int index = 0;
  std::vector<KeyValue> values;  ///< one per SweepSpec::vary entry, same order
  WorldKind world = WorldKind::Grid;
  PolicyKind policy = PolicyKind::QLearning;
  LearnerKind learner = LearnerKind::Paper;
  /// The scenario overrides ([set] and varied scenario keys), sorted by key.
  std::vector<core::Override> overrides;
};

/// Most trials a sweep may have (configurations x seeds), so a typo cannot ask for millions.
inline constexpr std::int64_t kMaxTrials = 100000;

/// Reads and checks a sweep file. Throws core::InputError naming file:line:col and the key.
SweepSpec parse_sweep(const std::string& path);
/// The same from text; `path` names the file in messages and anchors the scenario path.
SweepSpec parse_sweep_string(const std::string& text, const std::string& path);

/// The cross product of the varied keys, in configuration order.
std::vector<Configuration> configurations(const SweepSpec& spec);

}  // namespace fieldcov::study
