#pragma once
// What a sweep writes from its trials: results.csv (deterministic, one row per trial),
// timings.csv (wall times) and table.md (per configuration statistics).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "study/sweep_file.h"
#include "study/trial.h"

namespace fieldcov::study {

/// A finished trial: where it sits in the sweep and what it gave.
struct TrialRecord {
  int index = 0;
  int config = 0;
  std::uint64_t seed = 1;
  TrialResult result;
};

/// Statistics of the evaluation episodes of one configuration's trials.
struct ConfigStats {
  int trials = 0;
  int episodes = 0;   ///< evaluation episodes in all
  int completed = 0;  ///< of them, completed
  /// Over the completed episodes' steps: mean, population standard deviation, min, max.
  std::optional<double> mean, sd, min, max;
  double parity = 0.0;             ///< parity bound (mean over the trials; the same for all)
  std::optional<double> ratio;     ///< mean / parity
  double seconds_per_trial = 0.0;  ///< mean wall time of a trial
};

/// Statistics of `trials` (all of one configuration).
ConfigStats config_stats(const std::vector<const TrialRecord*>& trials);

/// Shortest text that reads back to exactly `v` (std::to_chars).
std::string fmt_number(double v);

/// results.csv: header, then one row per trial in trial order. Columns: trial, config, one per
/// varied scenario key, world, policy, seed, free_cells, bound_counting, bound_parity, steps
/// (mean over completed evaluation episodes; empty when none completed), completed (share of
/// the evaluation episodes: 0 or 1 with one), coverage, train_steps_max, train_steps_min,
/// train_steps_avg_after_500, q_states (qlearning, else empty), sim_time_s (physics, else
/// empty). Then, only when a trial records them (TrialResult::detail, ::turning): the study
/// metrics redundant_cells, path_length, idle_steps, failed_blocked, failed_robot, failed_corner,
/// failed_stalled, failed_timed_out, messages, bytes, failed_robots, lost_cells, and
/// turn_time_s, turn_energy_j, each the mean over the trial's evaluation episodes (empty for a
/// trial without them). No timing: the file is byte-identical whatever --jobs is and after a
/// resume.
std::string results_csv(const SweepSpec& spec, const std::vector<Configuration>& configs,
                        const std::vector<TrialRecord>& trials);

/// timings.csv: trial, config, seed, seconds, train_seconds.
std::string timings_csv(const std::vector<TrialRecord>& trials);

/// table.md: one row per configuration with trials, completed share, steps mean ± sd, min,
/// max, parity bound, mean / parity, mean time per trial; with study metrics, a second table of
/// their mean ± sd over each configuration's trials.
std::string table_markdown(const SweepSpec& spec, const std::vector<Configuration>& configs,
                           const std::vector<TrialRecord>& trials);

}  // namespace fieldcov::study
