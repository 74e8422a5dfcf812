#pragma once
// `fieldcov paper`'s trials as files, so that an interrupted paper run resumes (docs/cli.md,
// "paper: interruption and --resume"). A trial is one training run of one configuration of the
// paper's tables (robots, delta) with one exploration seed. Each finished trial is written to the
// run folder as `checkpoint-paper-N<robots>-d<delta>-s<seed>.json` (its description, its results,
// a checksum of the rest) and, for seed 1 (whose table draws the coverage figures), its table as
// `checkpoint-paper-N<robots>-d<delta>-s1.qtable` (`qtable.bin`'s format, its digest in the
// JSON). A rerun with `--resume` takes every trial whose file holds the same description and
// checks out; any other trial is computed again (a damaged or edited file with a warning). When
// the run completes, the files are removed: a complete paper folder holds what it always held.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "learner/qtable.h"

namespace fieldcov::app {

/// One training run of the paper's experiments and what its tables and figures need of it.
struct PaperTrial {
  std::vector<std::int64_t> steps;  ///< joint steps per training episode
  std::int64_t smax = 0, smin = 0;
  double avg_after = 0.0;
  bool greedy_done = false;
  std::int64_t greedy_steps = 0;
  double greedy_coverage = 0.0;
  std::size_t q_states = 0;
  double seconds = 0.0;                    ///< training wall time (not in runs.csv)
  std::optional<learner::AnyQTable> table; ///< seed 1's table (the coverage figures)
};

/// Where trial (robots, delta, seed) is kept in a run folder: the JSON file's name.
std::string paper_trial_name(int robots, int delta, int seed);
/// The name of its table file (seed 1).
std::string paper_trial_table_name(int robots, int delta, int seed);

/// The description a trial file is tied to: the fieldcov version, the scenario file's digest,
/// the world, robots, delta, seed and the learner's settings (lines "key value").
std::string paper_trial_description(const std::string& scenario_digest, const std::string& world,
                                    int robots, int delta, int seed, int episodes);

/// The trial file's bytes (and, through `table_bytes`, the table file's when the trial has one).
std::string paper_trial_json(const std::string& description, const PaperTrial& trial,
                             std::string* table_bytes);

/// Reads trial file `json_path` (and its table file next to it when the JSON names one).
/// Returns nullopt, with the reason in `why`, when there is no file (why empty) or when it is
/// not a usable trial of `description` (damaged, edited, written for another run: why says
/// which); never throws for a bad file.
std::optional<PaperTrial> read_paper_trial(const std::string& json_path,
                                           const std::string& table_path,
                                           const std::string& description, std::string* why);

}  // namespace fieldcov::app
