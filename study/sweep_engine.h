#pragma once
// The parts of a sweep that every way of running one shares (threads, MPI ranks, Slurm shards,
// merge, status): the plan (the sweep file's trials, each configuration's scenario), reading a
// folder's trial files, computing one trial to the text of its file, storing it, and writing the
// combined outputs. study/sweep.h says what the files hold.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "study/shard.h"
#include "study/sweep.h"
#include "study/sweep_file.h"
#include "study/trial.h"

namespace fieldcov::study {

/// A sweep file's trials, ready to run.
struct SweepPlan {
  SweepSpec spec;
  std::vector<Configuration> configs;
  std::vector<core::Scenario> scenarios;  ///< per configuration, its overrides applied
  std::vector<TrialSpec> trials;          ///< in trial order
  KeepOptions keep;                       ///< [output] keep
};

/// Reads the sweep file, loads every configuration's scenario and builds its world once (so bad
/// keys and values fail here, naming the sweep file's line), and describes every trial. Throws
/// core::InputError.
SweepPlan plan_sweep(const std::string& sweep_file);

/// DIR/trials/<hash>.json.
std::string trial_path(const std::string& dir, const TrialSpec& t);
/// DIR/trials/<hash>.failed: the error of a trial that threw.
std::string failure_path(const std::string& dir, const TrialSpec& t);
/// DIR/trials/<hash>/: the trial's kept artifacts.
std::string artifact_dir(const std::string& dir, const TrialSpec& t);

/// Why a trial file is not usable ("" when it is, and `result` is set): missing, not JSON,
/// another trial's, incomplete.
std::string read_trial_file(const std::string& path, const TrialSpec& t,
                            std::optional<TrialResult>& result);

/// What a folder holds for a plan.
struct FolderScan {
  std::vector<std::optional<TrialResult>> results;  ///< per trial: its file's result
  std::vector<const TrialSpec*> pending;            ///< to compute (of the shard, if given)
  std::int64_t reused = 0;  ///< finished trials (of the shard, if given)
  std::int64_t stale = 0;   ///< trial files of no trial of the plan
};

/// Reads the trial files of `plan` in `dir`. A trial is pending (when in `shard`) if its file is
/// missing or unusable (a warning on stderr names the file and why, unless `quiet`), or when
/// the plan keeps artifacts and one of its artifacts is missing.
FolderScan scan_folder(const std::string& dir, const SweepPlan& plan,
                       const std::optional<Shard>& shard, bool quiet = false);

/// A computed trial: its file's text and its kept artifacts.
struct ComputedTrial {
  std::string text;  ///< trial_json(...).dump(2) + "\n"
  std::vector<TrialArtifact> artifacts;
  double seconds = 0.0;
};

/// Runs trial `t` of `plan` (with the plan's keep options).
ComputedTrial compute_trial(const SweepPlan& plan, const TrialSpec& t);

/// Writes a computed trial into `dir`: its artifacts, then its file (so a trial file means its
/// artifacts are there), and removes an earlier failure record. Returns the result read back
/// from the text (so computed and resumed trials give the same results.csv bytes). Throws
/// std::runtime_error when the text is not a trial file of `t` (a worker with another plan).
TrialResult store_trial(const std::string& dir, const TrialSpec& t, const ComputedTrial& c);

/// Records that trial `t` threw `message` (trials/<hash>.failed; `sweep status` counts it).
void store_failure(const std::string& dir, const TrialSpec& t, const std::string& message);

/// results.csv, timings.csv and table.md of a complete set of results.
void write_outputs(const std::string& dir, const SweepPlan& plan,
                   const std::vector<std::optional<TrialResult>>& results);

/// The status text of a finished trial for the progress bar.
std::string trial_status(const TrialSpec& t, const TrialResult& r);

/// Runs trials: computes each of `pending` and hands it to `store` (one call at a time), until
/// all are done or one threw; returns the number stored. Throws the first trial's error, after
/// `fail` recorded it and the trials running then finished.
struct TrialSink {
  std::function<void(const TrialSpec&, const ComputedTrial&)> store;
  std::function<void(const TrialSpec&, const std::string&)> fail;
};
using Executor = std::function<std::int64_t(const SweepPlan& plan,
                                            const std::vector<const TrialSpec*>& pending,
                                            const TrialSink& sink)>;

/// The executor of one machine: `jobs` threads, each taking the next pending trial.
Executor thread_executor(int jobs);

/// sweep() with the trials computed by `executor` (sweep() passes thread_executor(jobs); rank 0
/// of an MPI sweep its dispatcher).
SweepReport sweep_with(const SweepOptions& options, const Executor& executor);

}  // namespace fieldcov::study
