#pragma once
// Training checkpoints: everything learner::train_with carries between two episodes
// (TrainProgress: the episodes done with their stats, epsilon, the exploration stream's exact
// state, the robot-move count) plus the Q-table, in one versioned binary file, so a run continued
// from it (TrainControl::resume) ends exactly as the uninterrupted run. The key makers and the
// worlds carry nothing between episodes (every episode starts from reset(): the grid world copies
// its initial state, the physics world builds a fresh Box2D world, the key makers recompute from
// the state at joint step 0), so they are not stored.
//
// Format (version 2, little-endian; version 1 had no turning or study figures in its episode
// records and is refused, naming both versions):
//   "FCOVCKPT"  8 bytes
//   u32 version, u64 file size (every byte, trailer included), u64 run digest
//   u32 n + n bytes: the run's description (what the digest is of; shown when they differ)
//   u32 episodes done, f64 epsilon, i64 moves, f64 train seconds
//   u32 n + n bytes: the exploration stream (core::Rng::state)
//   u32 bytes of an episode record's fixed part (kEpisodeRecordBytes), then one record per
//   episode: the fixed part (EpisodeStats' scalars), then its study lists (u32 count and the
//   values: per-robot path lengths f64, idle steps i64, the coverage curve's points as i64 step,
//   f64 simulated seconds, i32 covered)
//   u64 n + n bytes: the table (qtable.bin's format, with its own CRC)
//   u64 core::digest64 of every byte before it
// A reader checks the magic, the version and the size in the header against the file's size
// before it reads the rest.
#include <cstdint>
#include <string>

#include "learner/qlearning.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

inline constexpr std::uint32_t kCheckpointVersion = 2;
/// Bytes of the fixed part of one episode's stats in a checkpoint (the lists' counts included).
inline constexpr std::uint32_t kEpisodeRecordBytes =
    (3 + 2) * 4 + (10 + 2 + 8) * 8 + 3 + 3 * 4;  // ints, 64-bit, flags, list counts

/// A checkpoint read back.
struct Checkpoint {
  std::uint64_t run_digest = 0;
  std::string run_text;  ///< the description the digest is of
  TrainProgress progress;
  AnyQTable table = make_qtable(1, 4);
};

/// The bytes of a checkpoint of the training run described by `run_text` at `point`, with the
/// table `table` of that point.
std::string serialize_checkpoint(const std::string& run_text, const TrainPoint& point,
                                 const AnyQTable& table);
/// The same bytes given to `sink` as they are made, the table streamed through a buffer instead
/// of built as one string beside it (what `train` writes its checkpoint files with).
void write_checkpoint(const core::ByteSink& sink, const std::string& run_text,
                      const TrainPoint& point, const AnyQTable& table);
/// Parses checkpoint bytes; throws core::InputError naming `name` when they are not a checkpoint
/// of this format (wrong magic, version or size, a damaged digest, a bad table).
Checkpoint parse_checkpoint(const std::string& bytes, const std::string& name);
/// Reads the checkpoint file `path`: its header first, the rest only when the size it states is
/// the file's (a folder, a FIFO or a device is refused unread).
Checkpoint load_checkpoint(const std::string& path);

}  // namespace fieldcov::learner
