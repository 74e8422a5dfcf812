#pragma once
// `fieldcov sweep merge DIR` and `fieldcov sweep status DIR`: a sweep's folder, read back.
//
// Both find the sweep file in the folder's manifests (run.json or shards/*.json record it as
// info.sweep_file, absolute) unless one is given (--sweep FILE), and plan it as a sweep does, so
// the trials are those of the sweep file as it is now.
//
//   merge   takes the folder's lock exclusive (refused while a shard or a sweep writes into it),
//           reads every trial file, and when every trial is there writes results.csv,
//           timings.csv and table.md (the same bytes as one `sweep --jobs 1`) and run.json;
//           else it names what is missing, per shard, and writes nothing
//   status  reads without locking: trials done, failed (trials/<hash>.failed, or a trial file
//           that is unusable) and left, the writers running now, trial time so far and the
//           estimated time to finish
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fieldcov::study {

/// What `merge` and `status` read.
struct FolderOptions {
  std::string dir;         ///< the sweep's output folder
  std::string sweep_file;  ///< "" = the one the folder's manifests record
  bool quiet = false;      ///< merge: no table on stdout
};

/// The sweep file `dir`'s manifests record (the newest manifest's). Throws core::InputError
/// when none does (not a sweep folder) and `given` is empty; returns `given` when set.
std::string recorded_sweep_file(const std::string& dir, const std::string& given = "");

/// A sweep folder's state.
struct SweepStatus {
  std::string sweep_file;
  std::int64_t trials = 0;
  std::int64_t done = 0;    ///< a usable trial file (and its kept artifacts)
  std::int64_t failed = 0;  ///< not done, and a failure record or an unusable trial file
  std::int64_t left = 0;    ///< neither
  std::int64_t stale = 0;   ///< trial files of no trial of the sweep
  bool outputs = false;     ///< results.csv is there and up to date (every trial done)
  double trial_seconds = 0.0;  ///< wall time of the done trials, summed
  /// The done trials' times per configuration applied to the others: trial seconds still to go.
  double seconds_left = 0.0;
  /// Trials per second over the most recent done trials (by file time), when two or more.
  std::optional<double> recent_rate;
  int recent_trials = 0;                      ///< how many trials recent_rate is measured on
  std::optional<std::string> writer;          ///< a plain sweep or merge holding the folder
  std::map<std::string, std::string> shards;  ///< running shards (name: holder)
  std::map<std::string, std::string> shard_status;  ///< every shard manifest: name: status
};

/// Reads `options.dir`. Throws core::InputError (not a sweep folder, bad sweep file).
SweepStatus sweep_status(const FolderOptions& options);
/// The text `sweep status` prints.
std::string status_text(const FolderOptions& options, const SweepStatus& s);
/// `sweep status`: prints status_text; returns 0.
int run_status(const FolderOptions& options);

/// `sweep merge`: returns 0 when the outputs are written, 1 when trials are missing (named on
/// stderr). Throws core::InputError (another writer holds the folder, not a sweep folder, ...).
int run_merge(const FolderOptions& options);

}  // namespace fieldcov::study
