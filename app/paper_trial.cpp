#include "app/paper_trial.h"

#include <exception>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/io.h"
#include "core/version.h"

namespace fieldcov::app {

namespace {

constexpr int kFormat = 1;
// A seed-1 table of the paper field is a few MB; a trial file far beyond this is not one of ours.
constexpr std::uint64_t kMaxTrialBytes = 64ull << 20;
constexpr std::uint64_t kMaxTableBytes = 1ull << 30;

std::string stem(int robots, int delta, int seed) {
  return "checkpoint-paper-N" + std::to_string(robots) + "-d" + std::to_string(delta) + "-s" +
         std::to_string(seed);
}

std::string checksum_of(const nlohmann::json& j) { return core::digest_hex(j.dump()); }

}  // namespace

std::string paper_trial_name(int robots, int delta, int seed) {
  return stem(robots, delta, seed) + ".json";
}

std::string paper_trial_table_name(int robots, int delta, int seed) {
  return stem(robots, delta, seed) + ".qtable";
}

std::string paper_trial_description(const std::string& scenario_digest, const std::string& world,
                                    int robots, int delta, int seed, int episodes) {
  return std::string("fieldcov ") + kVersion + "\nscenario " + scenario_digest + "\nworld " +
         world + "\nrobots " + std::to_string(robots) + "\ndelta " + std::to_string(delta) +
         "\nseed " + std::to_string(seed) + "\nepisodes " + std::to_string(episodes) + "\n";
}

std::string paper_trial_json(const std::string& description, const PaperTrial& t,
                             std::string* table_bytes) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["description"] = description;
  j["steps"] = t.steps;
  j["steps_max"] = t.smax;
  j["steps_min"] = t.smin;
  j["steps_avg_after_500"] = t.avg_after;
  j["greedy_completed"] = t.greedy_done;
  j["greedy_steps"] = t.greedy_steps;
  j["greedy_coverage"] = t.greedy_coverage;
  j["q_states"] = t.q_states;
  j["seconds"] = t.seconds;
  if (t.table && table_bytes != nullptr) {
    *table_bytes = learner::serialize_qtable(*t.table);
    j["table_digest"] = core::digest_hex(*table_bytes);
  }
  j["checksum"] = checksum_of(j);
  return j.dump() + "\n";
}

std::optional<PaperTrial> read_paper_trial(const std::string& json_path,
                                           const std::string& table_path,
                                           const std::string& description, std::string* why) {
  why->clear();
  std::error_code ec;
  if (!std::filesystem::exists(json_path, ec)) return std::nullopt;
  try {
    nlohmann::json j = nlohmann::json::parse(
        core::read_file_bounded(json_path, kMaxTrialBytes, "paper trial file"));
    if (!j.is_object() || !j.contains("checksum") || !j.at("checksum").is_string()) {
      *why = "it has no checksum";
      return std::nullopt;
    }
    const std::string checksum = j.at("checksum").get<std::string>();
    j.erase("checksum");
    if (checksum != checksum_of(j)) {
      *why = "its checksum does not match its contents (edited or truncated)";
      return std::nullopt;
    }
    if (j.value("format", 0) != kFormat) {
      *why = "it is of another format";
      return std::nullopt;
    }
    if (j.at("description").get<std::string>() != description) {
      *why = "it was written for another run (scenario, world, learner or fieldcov version)";
      return std::nullopt;
    }
    PaperTrial t;
    t.steps = j.at("steps").get<std::vector<std::int64_t>>();
    t.smax = j.at("steps_max").get<std::int64_t>();
    t.smin = j.at("steps_min").get<std::int64_t>();
    t.avg_after = j.at("steps_avg_after_500").get<double>();
    t.greedy_done = j.at("greedy_completed").get<bool>();
    t.greedy_steps = j.at("greedy_steps").get<std::int64_t>();
    t.greedy_coverage = j.at("greedy_coverage").get<double>();
    t.q_states = j.at("q_states").get<std::size_t>();
    t.seconds = j.at("seconds").get<double>();
    if (j.contains("table_digest")) {
      const std::string bytes = core::read_file_bounded(table_path, kMaxTableBytes, "table");
      if (core::digest_hex(bytes) != j.at("table_digest").get<std::string>()) {
        *why = "its table file does not match it";
        return std::nullopt;
      }
      t.table.emplace(learner::load_qtable_bytes(bytes, table_path));
    }
    return t;
  } catch (const std::exception& e) {
    *why = std::string("it cannot be read: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace fieldcov::app
