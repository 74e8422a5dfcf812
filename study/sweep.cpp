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
#include "core/run_dir.h"
#include "core/scenario.h"
#include "study/sweep_engine.h"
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

}  // namespace

SweepReport sweep(const SweepOptions& o) { return sweep_with(o, thread_executor(o.jobs)); }

SweepReport sweep_with(const SweepOptions& o, const Executor& executor) {
  if (o.jobs < 1) {
    throw core::InputError({"--jobs", 0, 0}, "jobs", "at least 1 worker thread",
                           std::to_string(o.jobs));
  }
  if (o.shard && o.overwrite) {
    throw core::InputError::message({"--overwrite", 0, 0}, "overwrite",
                                    "not with --shard: a shard cannot replace the folder's run "
                                    "(the other shards' files are in it)");
  }
  const auto t0 = Clock::now();
  const SweepPlan plan = plan_sweep(o.path);

  SweepReport report;
  // The default folder is named by the file's stem (even when `name` is set).
  report.out_dir = o.out.empty() ? (fs::path("sweeps") / fs::path(o.path).stem()).string() : o.out;
  report.trials = static_cast<std::int64_t>(plan.trials.size());
  // A rerun into the folder resumes (unless --overwrite): the trial files are checked one by one.
  core::OpenMode mode{.overwrite = o.overwrite, .resume = !o.overwrite, .resume_complete = true};
  if (o.shard) mode.shard = shard_name(*o.shard);
  core::RunDir run(report.out_dir, core::process_command_line("sweep"), mode);
  {
    std::error_code ec;
    const fs::path file = fs::absolute(o.path, ec);
    run.set_info("sweep_file", (ec ? fs::path(o.path) : file).lexically_normal().string());
  }
  if (o.shard) run.set_info("shard", shard_text(*o.shard));

  FolderScan scan = scan_folder(report.out_dir, plan, o.shard);
  report.reused = scan.reused;
  report.stale = scan.stale;
  if (o.shard) {
    report.shard_trials = 0;
    for (const TrialSpec& t : plan.trials) report.shard_trials += in_shard(t, *o.shard) ? 1 : 0;
  }
  std::vector<const TrialSpec*> pending = scan.pending;
  if (o.max_trials && static_cast<std::int64_t>(pending.size()) > *o.max_trials) {
    pending.resize(static_cast<std::size_t>(std::max<std::int64_t>(0, *o.max_trials)));
  }

  Bar bar(o.progress && !o.on_progress);
  const auto total = static_cast<std::int64_t>(pending.size());
  std::int64_t done = 0;
  auto report_progress = [&](const std::string& status) {
    if (o.on_progress) {
      o.on_progress(done, total, status);
    } else {
      bar.update(done, total, status);
    }
  };
  if (total > 0) report_progress("");
  TrialSink sink;
  sink.store = [&](const TrialSpec& t, const ComputedTrial& c) {
    TrialResult r = store_trial(report.out_dir, t, c);
    ++done;
    report_progress(trial_status(t, r));
    scan.results[static_cast<std::size_t>(t.index)] = std::move(r);
  };
  sink.fail = [&](const TrialSpec& t, const std::string& message) {
    store_failure(report.out_dir, t, message);
  };
  std::exception_ptr error;
  try {
    if (!pending.empty()) executor(plan, pending, sink);
  } catch (...) {
    error = std::current_exception();
  }
  bar.finish();
  if (error) std::rethrow_exception(error);
  report.computed = done;

  if (o.shard) {
    // A shard writes its own trials only; `sweep merge` (or a plain rerun) writes the rest.
    report.complete = true;
    for (const TrialSpec& t : plan.trials) {
      if (in_shard(t, *o.shard) && !scan.results[static_cast<std::size_t>(t.index)]) {
        report.complete = false;
      }
    }
    report.all_trials_done = std::all_of(scan.results.begin(), scan.results.end(),
                                         [](const auto& r) { return r.has_value(); });
  } else {
    report.complete = std::all_of(scan.results.begin(), scan.results.end(),
                                  [](const auto& r) { return r.has_value(); });
    report.all_trials_done = report.complete;
    if (report.complete) write_outputs(report.out_dir, plan, scan.results);
  }
  run.finish(report.complete ? core::RunStatus::Complete : core::RunStatus::Interrupted);
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return report;
}

int run_sweep(const SweepOptions& o) { return print_sweep_report(o, sweep(o)); }

int print_sweep_report(const SweepOptions& o, const SweepReport& r) {
  if (!o.quiet) {
    if (r.complete && !o.shard) {
      std::fputs(core::read_file(r.out_dir + "/table.md", "table").c_str(), stdout);
      std::printf("\n");
    }
    std::string workers = std::to_string(o.jobs) + (o.jobs == 1 ? " job" : " jobs");
    if (r.ranks > 0) {
      workers = std::to_string(r.ranks) + " MPI rank" + (r.ranks == 1 ? "" : "s") + " x " + workers;
    }
    if (o.shard) {
      std::printf("sweep shard %s: %lld of %lld trials (%lld computed, %lld reused) in %.1f s with "
                  "%s; ",
                  shard_text(*o.shard).c_str(), static_cast<long long>(r.shard_trials),
                  static_cast<long long>(r.trials), static_cast<long long>(r.computed),
                  static_cast<long long>(r.reused), r.seconds, workers.c_str());
      if (!r.complete) {
        std::printf("trials so far in %s/trials/\n", r.out_dir.c_str());
      } else if (r.all_trials_done) {
        std::printf("every shard is done: `fieldcov sweep merge %s` writes results.csv\n",
                    r.out_dir.c_str());
      } else {
        std::printf("done; when every shard is, `fieldcov sweep merge %s` writes results.csv\n",
                    r.out_dir.c_str());
      }
    } else {
      std::printf("sweep: %lld trials (%lld computed, %lld reused) in %.1f s with %s; ",
                  static_cast<long long>(r.trials), static_cast<long long>(r.computed),
                  static_cast<long long>(r.reused), r.seconds, workers.c_str());
      if (r.complete) {
        std::printf("results in %s/ (results.csv, table.md, timings.csv)\n", r.out_dir.c_str());
      } else {
        std::printf("trials so far in %s/trials/\n", r.out_dir.c_str());
      }
    }
    if (r.stale > 0) {
      std::printf(
          "note: %s/trials/ also holds %lld trial file%s of no trial of this sweep (from an "
          "earlier version of the sweep file?); they are not in the results\n",
          r.out_dir.c_str(), static_cast<long long>(r.stale), r.stale == 1 ? "" : "s");
    }
  }
  if (!r.complete) {
    const std::int64_t of = o.shard ? r.shard_trials : r.trials;
    std::fprintf(stderr,
                 "fieldcov: sweep%s stopped with %lld of %lld trials finished; run it again to "
                 "resume\n",
                 o.shard ? (" shard " + shard_text(*o.shard)).c_str() : "",
                 static_cast<long long>(r.reused + r.computed), static_cast<long long>(of));
    return 1;
  }
  return 0;
}

}  // namespace fieldcov::study
