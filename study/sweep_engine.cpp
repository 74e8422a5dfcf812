#include "study/sweep_engine.h"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/io.h"
#include "core/movingai.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "study/table.h"

namespace fieldcov::study {

namespace fs = std::filesystem;

SweepPlan plan_sweep(const std::string& sweep_file) {
  SweepPlan plan;
  plan.spec = parse_sweep(sweep_file);
  plan.keep = {plan.spec.keep_qtable, plan.spec.keep_curves};
  plan.configs = configurations(plan.spec);

  // Every configuration's scenario is loaded, and its world built once, before any trial runs:
  // bad keys and values fail here, naming the sweep file's line.
  const SweepSpec& spec = plan.spec;
  const std::string scenario_text = core::read_input_file(spec.scenario_path, "scenario");
  std::vector<std::string> digests;
  plan.scenarios.reserve(plan.configs.size());
  for (const Configuration& c : plan.configs) {
    core::Scenario s = core::load_scenario(spec.scenario_path, c.overrides);
    if (c.world == WorldKind::Physics) {
      const env::PhysicsCoverageWorld check(s);
    } else {
      const env::GridWorld check(s);
    }
    std::string digested = scenario_text;
    if (!s.field.map_file.empty()) {
      digested += "\n# map file\n" + core::read_input_file(s.field.map_file, "map");
    }
    digests.push_back(digest(digested));
    plan.scenarios.push_back(std::move(s));
  }

  for (const Configuration& c : plan.configs) {
    for (std::uint64_t seed : spec.seeds) {
      TrialSpec t;
      t.index = static_cast<int>(plan.trials.size());
      t.config = c.index;
      t.seed = seed;
      t.description =
          trial_description(spec, c, seed, digests[static_cast<std::size_t>(c.index)],
                            plan.scenarios[static_cast<std::size_t>(c.index)]);
      t.hash = digest(t.description.dump());
      plan.trials.push_back(std::move(t));
    }
  }
  return plan;
}

std::string trial_path(const std::string& dir, const TrialSpec& t) {
  return (fs::path(dir) / "trials" / (t.hash + ".json")).string();
}

std::string failure_path(const std::string& dir, const TrialSpec& t) {
  return (fs::path(dir) / "trials" / (t.hash + ".failed")).string();
}

std::string artifact_dir(const std::string& dir, const TrialSpec& t) {
  return (fs::path(dir) / "trials" / t.hash).string();
}

std::string read_trial_file(const std::string& path, const TrialSpec& t,
                            std::optional<TrialResult>& result) {
  result.reset();
  std::error_code ec;
  if (!fs::exists(path, ec)) return "missing";
  try {
    const nlohmann::json j =
        nlohmann::json::parse(core::read_file_bounded(path, core::limits::kMaxFileBytes, "trial"));
    std::string problem = trial_file_mismatch(j, t);
    if (!problem.empty()) return problem;
    result = read_trial_json(j, t);
    return result ? "" : "its result is incomplete";
  } catch (const nlohmann::json::exception&) {
    return "it is not JSON (truncated?)";
  } catch (const core::InputError& e) {
    return e.what();
  }
}

FolderScan scan_folder(const std::string& dir, const SweepPlan& plan,
                       const std::optional<Shard>& shard, bool quiet) {
  FolderScan scan;
  scan.results.resize(plan.trials.size());
  std::set<std::string> hashes;
  for (const TrialSpec& t : plan.trials) {
    hashes.insert(t.hash);
    if (shard && !in_shard(t, *shard)) {
      // Another shard's trial: read when it is there (never computed here).
      std::optional<TrialResult>& r = scan.results[static_cast<std::size_t>(t.index)];
      read_trial_file(trial_path(dir, t), t, r);
      continue;
    }
    const std::string path = trial_path(dir, t);
    std::optional<TrialResult>& r = scan.results[static_cast<std::size_t>(t.index)];
    const std::string problem = read_trial_file(path, t, r);
    if (problem.empty()) {
      // A kept artifact that is missing (an earlier run without [output] keep): computed again.
      std::error_code ec;
      for (const std::string& name :
           artifact_names(plan.keep, plan.configs[static_cast<std::size_t>(t.config)])) {
        if (!fs::is_regular_file(fs::path(artifact_dir(dir, t)) / name, ec)) {
          r.reset();
          break;
        }
      }
      if (r) {
        ++scan.reused;
        continue;
      }
    } else if (problem != "missing" && !quiet) {
      std::fprintf(stderr, "fieldcov: warning: %s: %s; the trial is computed again\n",
                   path.c_str(), problem.c_str());
    }
    scan.pending.push_back(&t);
  }
  std::error_code ec;
  const fs::path trials = fs::path(dir) / "trials";
  if (fs::is_directory(trials, ec)) {
    for (const auto& entry : fs::directory_iterator(trials, ec)) {
      const fs::path& p = entry.path();
      if (p.extension() == ".json" && !core::is_atomic_temporary(p.filename().string()) &&
          hashes.count(p.stem().string()) == 0) {
        ++scan.stale;
      }
    }
  }
  return scan;
}

ComputedTrial compute_trial(const SweepPlan& plan, const TrialSpec& t) {
  const Configuration& c = plan.configs[static_cast<std::size_t>(t.config)];
  ComputedTrial out;
  const TrialResult r =
      run_trial(plan.scenarios[static_cast<std::size_t>(t.config)], c, t.seed,
                plan.spec.eval_episodes, plan.spec.eval_max_steps, plan.keep, &out.artifacts);
  out.text = trial_json(t, r).dump(2) + "\n";
  out.seconds = r.seconds;
  return out;
}

TrialResult store_trial(const std::string& dir, const TrialSpec& t, const ComputedTrial& c) {
  std::optional<TrialResult> back;
  try {
    back = read_trial_json(nlohmann::json::parse(c.text), t);
  } catch (const nlohmann::json::exception&) {
  }
  if (!back) {
    throw std::runtime_error("trial " + std::to_string(t.index) +
                             ": the computed trial file is not this trial's (does every process "
                             "read the same sweep file, scenario and fieldcov version?)");
  }
  for (const TrialArtifact& a : c.artifacts) {
    core::write_file_atomic((fs::path(artifact_dir(dir, t)) / a.name).string(), a.bytes);
  }
  core::write_file_atomic(trial_path(dir, t), c.text);
  std::error_code ec;
  fs::remove(failure_path(dir, t), ec);
  return *back;
}

void store_failure(const std::string& dir, const TrialSpec& t, const std::string& message) {
  nlohmann::ordered_json j;
  j["hash"] = t.hash;
  j["trial"] = t.index;
  j["error"] = message;
  try {
    core::write_file_atomic(failure_path(dir, t), j.dump(2) + "\n");
  } catch (const std::exception&) {  // the error itself is what the user sees
  }
}

void write_outputs(const std::string& dir, const SweepPlan& plan,
                   const std::vector<std::optional<TrialResult>>& results) {
  std::vector<TrialRecord> records;
  records.reserve(plan.trials.size());
  for (const TrialSpec& t : plan.trials) {
    const auto& r = results[static_cast<std::size_t>(t.index)];
    FIELDCOV_ASSERT(r.has_value());
    records.push_back({t.index, t.config, t.seed, *r});
  }
  const fs::path d(dir);
  core::write_file_atomic((d / "results.csv").string(),
                          results_csv(plan.spec, plan.configs, records));
  core::write_file_atomic((d / "timings.csv").string(), timings_csv(records));
  core::write_file_atomic((d / "table.md").string(),
                          table_markdown(plan.spec, plan.configs, records));
}

std::string trial_status(const TrialSpec& t, const TrialResult& r) {
  const auto steps = r.steps();
  return "trial " + std::to_string(t.index) + " (config " + std::to_string(t.config) + ", seed " +
         std::to_string(t.seed) +
         "): " + (steps ? "steps " + fmt_number(*steps) : std::string("did not finish"));
}

Executor thread_executor(int jobs) {
  return [jobs](const SweepPlan& plan, const std::vector<const TrialSpec*>& pending,
                const TrialSink& sink) -> std::int64_t {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::exception_ptr error;
    std::int64_t stored = 0;
    auto work = [&] {
      while (!stop.load()) {
        const std::size_t i = next.fetch_add(1);
        if (i >= pending.size()) return;
        const TrialSpec& t = *pending[i];
        try {
          const ComputedTrial c = compute_trial(plan, t);
          const std::lock_guard lock(mutex);
          sink.store(t, c);
          ++stored;
        } catch (const std::exception& e) {
          const std::lock_guard lock(mutex);
          if (!error) error = std::current_exception();
          if (sink.fail) sink.fail(t, e.what());
          stop = true;
        } catch (...) {
          const std::lock_guard lock(mutex);
          if (!error) error = std::current_exception();
          stop = true;
        }
      }
    };
    {
      std::vector<std::jthread> workers;
      const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(jobs), pending.size());
      for (std::size_t k = 0; k < n; ++k) workers.emplace_back(work);
    }
    if (error) std::rethrow_exception(error);
    return stored;
  };
}

}  // namespace fieldcov::study
