#include "study/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/io.h"
#include "core/movingai.h"
#include "core/run_dir.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "study/sweep_file.h"
#include "study/table.h"
#include "study/trial.h"

namespace fieldcov::study {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// A one-line progress bar on stderr, redrawn at most ten times a second.
class Bar {
 public:
  explicit Bar(bool enabled) : m_enabled(enabled), m_start(Clock::now()) {}
  Bar(const Bar&) = delete;
  Bar& operator=(const Bar&) = delete;
  ~Bar() { finish(); }

  void update(std::int64_t done, std::int64_t total, const std::string& status) {
    if (!m_enabled) return;
    const auto now = Clock::now();
    if (m_drawn && done < total && now - m_last < std::chrono::milliseconds(100)) return;
    m_last = now;
    constexpr int kWidth = 30;
    const int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    std::string eta;
    if (done > 0 && done < total) {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "  eta %.0f s", elapsed / done * (total - done));
      eta = buffer;
    }
    std::fprintf(stderr, "\r\033[Ksweep [%s] %lld/%lld%s  %s", bar.c_str(),
                 static_cast<long long>(done), static_cast<long long>(total), eta.c_str(),
                 status.c_str());
    std::fflush(stderr);
    m_drawn = true;
  }

  void finish() {
    if (!m_drawn) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    m_drawn = false;
  }

 private:
  bool m_enabled;
  bool m_drawn = false;
  Clock::time_point m_start;
  Clock::time_point m_last;
};

std::string trial_path(const std::string& dir, const TrialSpec& t) {
  return (fs::path(dir) / "trials" / (t.hash + ".json")).string();
}

// The trial file's result if it holds this trial. A file that does not (edited, truncated,
// another description) is computed again, with a warning.
std::optional<TrialResult> read_existing(const std::string& path, const TrialSpec& t) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::string problem;
  try {
    const nlohmann::json j =
        nlohmann::json::parse(core::read_file_bounded(path, core::limits::kMaxFileBytes, "trial"));
    problem = trial_file_mismatch(j, t);
    if (problem.empty()) {
      if (std::optional<TrialResult> r = read_trial_json(j, t)) return r;
      problem = "its result is incomplete";
    }
  } catch (const nlohmann::json::exception&) {
    problem = "it is not JSON (truncated?)";
  } catch (const core::InputError& e) {
    problem = e.what();
  }
  std::fprintf(stderr, "fieldcov: warning: %s: %s; the trial is computed again\n", path.c_str(),
               problem.c_str());
  return std::nullopt;
}

std::string status_of(const TrialSpec& t, const TrialResult& r) {
  const auto steps = r.steps();
  return "trial " + std::to_string(t.index) + " (config " + std::to_string(t.config) + ", seed " +
         std::to_string(t.seed) +
         "): " + (steps ? "steps " + fmt_number(*steps) : std::string("did not finish"));
}

}  // namespace

SweepReport sweep(const SweepOptions& o) {
  if (o.jobs < 1) {
    throw core::InputError({"--jobs", 0, 0}, "jobs", "at least 1 worker thread",
                           std::to_string(o.jobs));
  }
  const auto t0 = Clock::now();
  const SweepSpec spec = parse_sweep(o.path);
  const std::vector<Configuration> configs = configurations(spec);

  // Every configuration's scenario is loaded, and its world built once, before any trial runs:
  // bad keys and values fail here, naming the sweep file's line.
  const std::string scenario_text = core::read_input_file(spec.scenario_path, "scenario");
  std::vector<core::Scenario> scenarios;
  std::vector<std::string> digests;
  scenarios.reserve(configs.size());
  for (const Configuration& c : configs) {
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
    scenarios.push_back(std::move(s));
  }

  std::vector<TrialSpec> trials;
  for (const Configuration& c : configs) {
    for (std::uint64_t seed : spec.seeds) {
      TrialSpec t;
      t.index = static_cast<int>(trials.size());
      t.config = c.index;
      t.seed = seed;
      t.description = trial_description(spec, c, seed, digests[static_cast<std::size_t>(c.index)],
                                        scenarios[static_cast<std::size_t>(c.index)]);
      t.hash = digest(t.description.dump());
      trials.push_back(std::move(t));
    }
  }

  SweepReport report;
  // The default folder is named by the file's stem (even when `name` is set).
  report.out_dir = o.out.empty() ? (fs::path("sweeps") / fs::path(o.path).stem()).string() : o.out;
  report.trials = static_cast<std::int64_t>(trials.size());
  // A rerun into the folder resumes (unless --overwrite): the trial files are checked one by one.
  core::RunDir run(report.out_dir, core::process_command_line("sweep"),
                   {.overwrite = o.overwrite, .resume = !o.overwrite, .resume_complete = true});

  // Finished trials of an earlier run.
  std::vector<std::optional<TrialResult>> results(trials.size());
  std::vector<const TrialSpec*> pending;
  std::set<std::string> hashes;
  for (const TrialSpec& t : trials) {
    hashes.insert(t.hash);
    results[static_cast<std::size_t>(t.index)] = read_existing(trial_path(report.out_dir, t), t);
    if (results[static_cast<std::size_t>(t.index)]) {
      ++report.reused;
    } else {
      pending.push_back(&t);
    }
  }
  {
    std::error_code ec;
    const fs::path dir = fs::path(report.out_dir) / "trials";
    if (fs::is_directory(dir, ec)) {
      for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const fs::path& p = entry.path();
        if (p.extension() == ".json" && hashes.count(p.stem().string()) == 0) ++report.stale;
      }
    }
  }
  if (o.max_trials && static_cast<std::int64_t>(pending.size()) > *o.max_trials) {
    pending.resize(static_cast<std::size_t>(std::max<std::int64_t>(0, *o.max_trials)));
  }

  // The workers: each takes the next pending trial until none is left or one failed.
  Bar bar(o.progress && !o.on_progress);
  const auto total = static_cast<std::int64_t>(pending.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr error;
  std::int64_t done = 0;
  auto report_progress = [&](const std::string& status) {
    if (o.on_progress) {
      o.on_progress(done, total, status);
    } else {
      bar.update(done, total, status);
    }
  };
  if (total > 0) report_progress("");
  auto work = [&] {
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      const TrialSpec& t = *pending[i];
      try {
        const Configuration& c = configs[static_cast<std::size_t>(t.config)];
        const TrialResult r = run_trial(scenarios[static_cast<std::size_t>(t.config)], c, t.seed,
                                        spec.eval_episodes, spec.eval_max_steps);
        const std::string text = trial_json(t, r).dump(2) + "\n";
        core::write_file_atomic(trial_path(report.out_dir, t), text);
        // The results are read back from the file's text, so a computed trial and a resumed
        // one give the same bytes in results.csv.
        std::optional<TrialResult> back = read_trial_json(nlohmann::json::parse(text), t);
        FIELDCOV_ASSERT(back.has_value());
        results[static_cast<std::size_t>(t.index)] = std::move(back);
        const std::lock_guard lock(mutex);
        ++done;
        report_progress(status_of(t, r));
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  {
    std::vector<std::jthread> workers;
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(o.jobs), pending.size());
    for (std::size_t k = 0; k < n; ++k) workers.emplace_back(work);
  }
  bar.finish();
  if (error) std::rethrow_exception(error);
  report.computed = done;

  report.complete =
      std::all_of(results.begin(), results.end(), [](const auto& r) { return r.has_value(); });
  if (report.complete) {
    std::vector<TrialRecord> records;
    records.reserve(trials.size());
    for (const TrialSpec& t : trials) {
      records.push_back({t.index, t.config, t.seed, *results[static_cast<std::size_t>(t.index)]});
    }
    const fs::path dir(report.out_dir);
    core::write_file_atomic((dir / "results.csv").string(), results_csv(spec, configs, records));
    core::write_file_atomic((dir / "timings.csv").string(), timings_csv(records));
    core::write_file_atomic((dir / "table.md").string(), table_markdown(spec, configs, records));
  }
  run.finish(report.complete ? core::RunStatus::Complete : core::RunStatus::Interrupted);
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return report;
}

int run_sweep(const SweepOptions& o) {
  const SweepReport r = sweep(o);
  if (!o.quiet) {
    if (r.complete) {
      std::fputs(core::read_file(r.out_dir + "/table.md", "table").c_str(), stdout);
      std::printf("\n");
    }
    std::printf("sweep: %lld trials (%lld computed, %lld reused) in %.1f s with %d job%s; ",
                static_cast<long long>(r.trials), static_cast<long long>(r.computed),
                static_cast<long long>(r.reused), r.seconds, o.jobs, o.jobs == 1 ? "" : "s");
    if (r.complete) {
      std::printf("results in %s/ (results.csv, table.md, timings.csv)\n", r.out_dir.c_str());
    } else {
      std::printf("trials so far in %s/trials/\n", r.out_dir.c_str());
    }
    if (r.stale > 0) {
      std::printf(
          "note: %s/trials/ also holds %lld trial file%s of no trial of this sweep (from an "
          "earlier version of the sweep file?); they are not in the results\n",
          r.out_dir.c_str(), static_cast<long long>(r.stale), r.stale == 1 ? "" : "s");
    }
  }
  if (!r.complete) {
    std::fprintf(stderr,
                 "fieldcov: sweep stopped with %lld of %lld trials finished; run it again to "
                 "resume\n",
                 static_cast<long long>(r.reused + r.computed), static_cast<long long>(r.trials));
    return 1;
  }
  return 0;
}

}  // namespace fieldcov::study
