#pragma once
// Shards of a sweep (`fieldcov sweep SWEEP.toml --shard K/N`): N processes that share a sweep's
// trials without talking, e.g. the tasks of a Slurm job array. Trial t belongs to shard K (1..N)
// when the 64-bit hash that names its file (trials/<hash>.json, a hash of the trial's
// description) is K - 1 modulo N: a pure function of the description, so every shard, on any
// machine, agrees on the split, and a changed sweep file moves only the trials that changed.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "study/trial.h"

namespace fieldcov::study {

/// One shard: `index` in 0..count-1 (shown 1-based: "K/N").
struct Shard {
  int index = 0;
  int count = 1;
  bool operator==(const Shard&) const = default;
};

/// Most shards of a sweep.
inline constexpr int kMaxShards = 100000;

/// Reads an environment variable (std::getenv by default; tests pass a map).
using EnvReader = std::function<std::optional<std::string>(const std::string&)>;
/// std::getenv as an EnvReader.
std::optional<std::string> process_env(const std::string& name);

/// `--shard K/N` (1 <= K <= N <= kMaxShards) or `--shard slurm`: the shard of this task of a
/// Slurm job array, from SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT, SLURM_ARRAY_TASK_MIN and
/// SLURM_ARRAY_TASK_STEP (1 when unset): K - 1 = (ID - MIN) / STEP, N = COUNT. Throws
/// core::InputError naming --shard (or the variable) for anything else.
Shard parse_shard(const std::string& text, const EnvReader& env = process_env);

/// "K-of-N" (1-based): the shard's name in the folder (shards/K-of-N.json, .lock).
std::string shard_name(const Shard& s);
/// "K/N".
std::string shard_text(const Shard& s);

/// The shard (0-based index) of `count` a trial belongs to: its hash modulo count.
int shard_of(const TrialSpec& t, int count);
inline bool in_shard(const TrialSpec& t, const Shard& s) { return shard_of(t, s.count) == s.index; }

}  // namespace fieldcov::study
