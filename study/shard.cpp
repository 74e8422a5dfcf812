#include "study/shard.h"

#include <charconv>
#include <cstdlib>
#include <system_error>

#include "core/error.h"

namespace fieldcov::study {

namespace {

// A whole decimal integer (digits only), or nullopt.
std::optional<std::int64_t> whole_number(const std::string& text) {
  if (text.empty() || text.size() > 12) return std::nullopt;
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || v < 0) return std::nullopt;
  return v;
}

core::InputError shard_error(const std::string& expected, const std::string& got) {
  return core::InputError({"--shard", 0, 0}, "shard", expected, got);
}

std::int64_t slurm_variable(const EnvReader& env, const std::string& name,
                            std::optional<std::int64_t> fallback) {
  const std::optional<std::string> text = env(name);
  if (!text) {
    if (fallback) return *fallback;
    throw core::InputError({"--shard", 0, 0}, name,
                           "set by Slurm in a job array task (sbatch --array=...); --shard slurm "
                           "reads it",
                           "not set");
  }
  const std::optional<std::int64_t> v = whole_number(*text);
  if (!v) throw core::InputError({"--shard", 0, 0}, name, "a whole number >= 0", "\"" + *text + "\"");
  return *v;
}

}  // namespace

std::optional<std::string> process_env(const std::string& name) {
  const char* v = std::getenv(name.c_str());
  if (v == nullptr) return std::nullopt;
  return std::string(v);
}

Shard parse_shard(const std::string& text, const EnvReader& env) {
  if (text == "slurm") {
    const std::int64_t id = slurm_variable(env, "SLURM_ARRAY_TASK_ID", std::nullopt);
    const std::int64_t count = slurm_variable(env, "SLURM_ARRAY_TASK_COUNT", std::nullopt);
    const std::int64_t min = slurm_variable(env, "SLURM_ARRAY_TASK_MIN", std::nullopt);
    const std::int64_t step = slurm_variable(env, "SLURM_ARRAY_TASK_STEP", 1);
    if (count < 1 || count > kMaxShards) {
      throw core::InputError({"--shard", 0, 0}, "SLURM_ARRAY_TASK_COUNT",
                             "from 1 to " + std::to_string(kMaxShards) + " tasks",
                             std::to_string(count));
    }
    if (step < 1) {
      throw core::InputError({"--shard", 0, 0}, "SLURM_ARRAY_TASK_STEP", "at least 1",
                             std::to_string(step));
    }
    if (id < min || (id - min) % step != 0 || (id - min) / step >= count) {
      throw core::InputError(
          {"--shard", 0, 0}, "SLURM_ARRAY_TASK_ID",
          "a task of an evenly stepped array MIN, MIN+STEP, ... (MIN " + std::to_string(min) +
              ", STEP " + std::to_string(step) + ", COUNT " + std::to_string(count) +
              "); give --shard K/N for an array of other task ids",
          std::to_string(id));
    }
    return {static_cast<int>((id - min) / step), static_cast<int>(count)};
  }
  const std::size_t slash = text.find('/');
  const std::string expected = "K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) +
                               " (e.g. 2/8), or slurm";
  if (slash == std::string::npos) throw shard_error(expected, "\"" + text + "\"");
  const std::optional<std::int64_t> k = whole_number(text.substr(0, slash));
  const std::optional<std::int64_t> n = whole_number(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *n > kMaxShards || *k < 1 || *k > *n) {
    throw shard_error(expected, "\"" + text + "\"");
  }
  return {static_cast<int>(*k - 1), static_cast<int>(*n)};
}

std::string shard_name(const Shard& s) {
  return std::to_string(s.index + 1) + "-of-" + std::to_string(s.count);
}

std::string shard_text(const Shard& s) {
  return std::to_string(s.index + 1) + "/" + std::to_string(s.count);
}

int shard_of(const TrialSpec& t, int count) {
  FIELDCOV_ASSERT(count >= 1);
  std::uint64_t h = 0;
  const auto [ptr, ec] = std::from_chars(t.hash.data(), t.hash.data() + t.hash.size(), h, 16);
  FIELDCOV_ASSERT(ec == std::errc() && ptr == t.hash.data() + t.hash.size());
  return static_cast<int>(h % static_cast<std::uint64_t>(count));
}

}  // namespace fieldcov::study
