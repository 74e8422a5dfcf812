#pragma once
// `fieldcov sweep SWEEP.toml [--jobs J] [--out DIR]`: many trials, one table.
//
// The sweep file (study/sweep_file.h, study/README.md) names a scenario, lists of values for any
// keys and a number of seeds. Every configuration (one value per varied key) x seed is a trial,
// run in a world of its own with its own table and random streams, so its result does not depend
// on the number of threads. Output folder (default sweeps/<sweep-file-stem>/):
//   trials/<hash>.json  one file per finished trial, named by a hash of the trial's description
//                       (scenario text digest, overrides, world, policy, seed, eval settings,
//                       fieldcov version), written atomically
//   results.csv         one row per trial, in trial order; no timing, so byte-identical whatever
//                       --jobs is and after an interrupted sweep is resumed
//   timings.csv         wall time per trial (and training time)
//   table.md            per configuration statistics
// Resume: a rerun into the same folder skips every trial whose file exists and holds the same
// description; results.csv, timings.csv and table.md are assembled from the trial files of the
// current sweep only. A changed sweep file therefore reuses exactly the trials it shares with
// the old one and computes the rest; trial files of the old sweep that the new one does not
// have are left alone, never read into the results (the summary line counts them).
//
// Beyond one machine (docs/cluster.md):
//   --shard K/N | slurm  runs only the trials of shard K (study/shard.h: the trial's hash modulo
//                        N) into a folder shared with the other shards, and writes no combined
//                        output; its manifest is shards/K-of-N.json (core/run_dir.h: shards lock
//                        the folder shared, each its own name exclusive)
//   sweep merge DIR      (study/status.h) writes results.csv, timings.csv and table.md once every
//                        trial is there; a rerun without --shard does the same, computing what
//                        is missing
//   mpirun -np P         (study/mpi_sweep.h) rank 0 hands out trials on demand and writes every
//                        file; the other ranks compute
//   [output] keep        trials/<hash>/qtable.bin, episodes.csv, learning-curve.svg / .png
//   trials/<hash>.failed the error of a trial that threw (computed again on a rerun)
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "study/shard.h"

namespace fieldcov::study {

/// Progress report: trials finished so far (of those to compute in this run), total to compute,
/// and a short status text. Called once with done 0 before the first trial starts (so a bar
/// that needs its total up front can be made then), then after every trial from the worker
/// threads, one call at a time. Not called when nothing is left to compute.
using ProgressCallback =
    std::function<void(std::int64_t done, std::int64_t total, const std::string& status)>;

/// How to run a sweep.
struct SweepOptions {
  std::string path;       ///< the sweep file
  int jobs = 1;           ///< worker threads (>= 1)
  std::string out;        ///< output folder; "" = sweeps/<sweep-file-stem>
  bool quiet = false;     ///< no summary and table on stdout
  bool overwrite = false; ///< --overwrite: remove an earlier run's files first (no resume)
  bool progress = false;  ///< draw a progress bar on stderr (the CLI: stderr is a terminal)
  /// Replaces the built-in bar when set (the CLI may pass its own app::Progress).
  ProgressCallback on_progress;
  /// Stop after computing this many trials (tests: an interrupted sweep); nullopt: no limit.
  std::optional<std::int64_t> max_trials;
  /// --shard: run only this shard's trials (no combined outputs; study/shard.h).
  std::optional<Shard> shard;
};

/// What a sweep did.
struct SweepReport {
  std::string out_dir;
  std::int64_t trials = 0;    ///< trials of the sweep
  std::int64_t computed = 0;  ///< computed in this run
  std::int64_t reused = 0;    ///< found finished in the output folder
  std::int64_t stale = 0;     ///< trial files in the folder that belong to no trial of this sweep
  /// Every trial finished and results.csv and table.md written; for a shard: every trial of the
  /// shard finished (nothing combined is written).
  bool complete = false;
  bool all_trials_done = false;   ///< every trial of the sweep has its file now
  std::int64_t shard_trials = 0;  ///< with a shard: its trials
  int ranks = 0;                  ///< MPI ranks that ran it (0: no MPI)
  double seconds = 0.0;       ///< wall time of this run
};

/// Runs a sweep. Throws core::InputError for bad input (sweep file, scenario keys, jobs), before
/// any trial runs; rethrows the first error of a trial after the other workers stopped (trials
/// finished by then keep their files, so a rerun resumes).
SweepReport sweep(const SweepOptions& options);

/// Runs a sweep and prints a summary (unless quiet). Returns the exit status: 0 when complete,
/// 1 when stopped early (max_trials). Throws as sweep() does.
int run_sweep(const SweepOptions& options);

/// The summary run_sweep prints for `report`, and its exit status.
int print_sweep_report(const SweepOptions& options, const SweepReport& report);

}  // namespace fieldcov::study
