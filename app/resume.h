#pragma once
// `train`'s checkpoints, interruption and `--resume` (the parts that are not templates):
//   - signals: while a StopSignals is alive, the first SIGINT or SIGTERM only sets a flag that
//     the training loop reads between episodes (it finishes the episode, writes a checkpoint and
//     an interrupted run.json, and exits 128 + the signal: 130 / 143); a second one ends the
//     process at once with that status;
//   - --checkpoint-every N (episodes) or Ns (seconds of training), default every 60 s;
//   - the run description a checkpoint is tied to: the scenario file's digest, the field's
//     raster, the world, the flags that shape training and the fieldcov version; `--resume` with
//     any of them changed is refused (exit 2) naming what differs;
//   - Checkpointer: decides between episodes whether a checkpoint is due and writes it
//     atomically as DIR/checkpoint.bin (learner/checkpoint.h); removed when the run completes.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "app/commands.h"
#include "learner/checkpoint.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"

namespace fieldcov::core {
class RunDir;
}

namespace fieldcov::app {

/// The checkpoint's name in a run folder.
inline constexpr const char* kCheckpointFile = "checkpoint.bin";
/// Seconds of training between checkpoints when --checkpoint-every is not given.
inline constexpr double kDefaultCheckpointSeconds = 60.0;

/// SIGINT and SIGTERM handled for the object's lifetime (see the top of this file); the
/// previous handlers are restored after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// The first signal received (SIGINT or SIGTERM), or 0.
  static int received();
};

/// The exit status of a run stopped by `signal`: 128 + signal (130 SIGINT, 143 SIGTERM).
inline int stopped_exit_status(int signal) { return 128 + signal; }

/// When checkpoints are written: every `episodes` episodes, or every `seconds` of training.
struct CheckpointEvery {
  int episodes = 0;
  double seconds = kDefaultCheckpointSeconds;
};
/// Parses --checkpoint-every: "N" (episodes, N >= 1) or "Ns" (seconds, > 0). Throws InputError.
CheckpointEvery parse_checkpoint_every(const std::string& text);

/// The description of a training run that its checkpoint is tied to (lines "key value").
std::string train_run_text(const RunOptions& o, std::uint64_t field_hash);

/// The description of an evaluation run (eval --out) that its checkpoint is tied to: the
/// version, the scenario file's and the policy's digests, the field's raster and the flags that
/// shape the episodes.
std::string eval_run_text(const RunOptions& o, const std::string& policy, double epsilon,
                          const std::optional<std::int64_t>& max_steps, std::uint64_t field_hash);

/// The checkpoint to resume from in `dir`, checked against `run_text`: nullopt when the folder
/// holds none (the run starts from episode 1). Throws InputError (exit 2) when the checkpoint
/// is damaged or was written for another run, naming what differs.
std::optional<learner::Checkpoint> checkpoint_to_resume(const std::string& dir,
                                                        const std::string& run_text);

/// Removes DIR/checkpoint.bin: the run completed (its files are written, run.json comes next).
void remove_checkpoint(core::RunDir& dir);

/// Writes the checkpoints of one training run and watches for a stop signal.
class Checkpointer {
 public:
  Checkpointer(core::RunDir& dir, std::string run_text, CheckpointEvery every,
               const learner::AnyQTable& table);
  /// TrainControl::at_boundary: writes a checkpoint when one is due or a signal came; returns
  /// true (stop) after a signal.
  bool at_boundary(const learner::TrainPoint& point);
  /// The signal that stopped the run (0: none).
  int signal() const { return m_signal; }
  /// Checkpoints written.
  int written() const { return m_written; }

 private:
  core::RunDir& m_dir;
  std::string m_run_text;
  CheckpointEvery m_every;
  const learner::AnyQTable& m_table;
  std::chrono::steady_clock::time_point m_last;
  int m_signal = 0;
  int m_written = 0;
};

}  // namespace fieldcov::app
