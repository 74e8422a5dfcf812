#include "study/status.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.h"
#include "core/io.h"
#include "core/run_dir.h"
#include "study/shard.h"
#include "study/sweep_engine.h"

namespace fieldcov::study {

namespace {

namespace fs = std::filesystem;

std::string seconds_text(double s) {
  char buffer[64];
  if (s < 120) {
    std::snprintf(buffer, sizeof(buffer), "%.1f s", s);
  } else if (s < 7200) {
    std::snprintf(buffer, sizeof(buffer), "%.1f min", s / 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.1f h", s / 3600);
  }
  return buffer;
}

void require_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw core::InputError::message({dir, 0, 0}, "", "no such sweep folder");
  }
}

// The shard counts the folder's shard manifests name ("K/N" in info.shard), largest first.
std::vector<int> shard_counts(const std::map<std::string, core::RunManifest>& shards) {
  std::set<int> counts;
  for (const auto& [name, m] : shards) {
    const auto it = m.info.find("shard");
    if (it == m.info.end()) continue;
    try {
      counts.insert(parse_shard(it->second).count);
    } catch (const core::InputError&) {  // a manifest from elsewhere: not a shard count
    }
  }
  return {counts.rbegin(), counts.rend()};
}

}  // namespace

std::string recorded_sweep_file(const std::string& dir, const std::string& given) {
  if (!given.empty()) return given;
  require_folder(dir);
  if (const std::optional<core::RunManifest> run = core::read_run_manifest(dir)) {
    const auto it = run->info.find("sweep_file");
    if (run->command == "sweep" && it != run->info.end()) return it->second;
  }
  const std::map<std::string, core::RunManifest> shards = core::read_shard_manifests(dir);
  const core::RunManifest* newest = nullptr;
  for (const auto& [name, m] : shards) {
    if (m.command == "sweep" && m.info.count("sweep_file") > 0 &&
        (newest == nullptr || m.started > newest->started)) {
      newest = &m;
    }
  }
  if (newest != nullptr) return newest->info.at("sweep_file");
  throw core::InputError::message(
      {dir, 0, 0}, "",
      "no sweep recorded here (no run.json or shards/*.json of a `fieldcov sweep` naming its "
      "sweep file); give the sweep file with --sweep FILE");
}

SweepStatus sweep_status(const FolderOptions& o) {
  require_folder(o.dir);
  SweepStatus s;
  s.sweep_file = recorded_sweep_file(o.dir, o.sweep_file);
  const SweepPlan plan = plan_sweep(s.sweep_file);
  const FolderScan scan = scan_folder(o.dir, plan, std::nullopt, /*quiet=*/true);
  s.trials = static_cast<std::int64_t>(plan.trials.size());
  s.stale = scan.stale;

  std::vector<double> config_sum(plan.configs.size(), 0.0);
  std::vector<int> config_n(plan.configs.size(), 0);
  std::vector<fs::file_time_type> times;
  std::error_code ec;
  for (const TrialSpec& t : plan.trials) {
    const auto& r = scan.results[static_cast<std::size_t>(t.index)];
    if (r) {
      ++s.done;
      s.trial_seconds += r->seconds;
      config_sum[static_cast<std::size_t>(t.config)] += r->seconds;
      ++config_n[static_cast<std::size_t>(t.config)];
      const auto time = fs::last_write_time(trial_path(o.dir, t), ec);
      if (!ec) times.push_back(time);
      continue;
    }
    std::optional<TrialResult> unused;
    const bool unusable = read_trial_file(trial_path(o.dir, t), t, unused) != "missing";
    if (unusable || fs::exists(failure_path(o.dir, t), ec)) {
      ++s.failed;
    } else {
      ++s.left;
    }
  }
  // Trial seconds still to go: each remaining trial at its configuration's mean (the overall
  // mean for a configuration with none done yet).
  const double overall = s.done > 0 ? s.trial_seconds / static_cast<double>(s.done) : 0.0;
  for (const TrialSpec& t : plan.trials) {
    if (scan.results[static_cast<std::size_t>(t.index)]) continue;
    const auto c = static_cast<std::size_t>(t.config);
    s.seconds_left += config_n[c] > 0 ? config_sum[c] / config_n[c] : overall;
  }
  // The recent rate: the last (at most) 20 trial files by time.
  std::sort(times.begin(), times.end());
  const std::size_t k = std::min<std::size_t>(times.size(), 20);
  if (k >= 2) {
    const double span =
        std::chrono::duration<double>(times.back() - times[times.size() - k]).count();
    if (span > 0) {
      s.recent_rate = static_cast<double>(k - 1) / span;
      s.recent_trials = static_cast<int>(k);
    }
  }
  s.outputs = s.done == s.trials && fs::exists(fs::path(o.dir) / "results.csv", ec);
  s.writer = core::folder_writer(o.dir);
  s.shards = core::running_shards(o.dir);
  for (const auto& [name, m] : core::read_shard_manifests(o.dir)) {
    s.shard_status[name] = s.shards.count(name) > 0 ? "running" : m.status;
  }
  for (const auto& [name, holder] : s.shards) s.shard_status[name] = "running";
  return s;
}

std::string status_text(const FolderOptions& o, const SweepStatus& s) {
  std::string out = "sweep " + o.dir + " (" + s.sweep_file + "): " + std::to_string(s.trials) +
                    " trials: " + std::to_string(s.done) + " done, " + std::to_string(s.failed) +
                    " failed, " + std::to_string(s.left) + " left\n";
  if (s.writer) out += "running: " + *s.writer + "\n";
  for (const auto& [name, status] : s.shard_status) {
    out += "shard " + name + ": " + status;
    const auto it = s.shards.find(name);
    if (it != s.shards.end()) out += " (" + it->second + ")";
    out += "\n";
  }
  if (!s.writer && s.shards.empty()) out += "running: nothing\n";
  if (s.done > 0) {
    out += "trial time so far: " + seconds_text(s.trial_seconds) + " over " +
           std::to_string(s.done) + " trials, " +
           seconds_text(s.trial_seconds / static_cast<double>(s.done)) + " per trial\n";
  }
  if (s.done == s.trials) {
    out += s.outputs ? "finished: results.csv, timings.csv and table.md are written\n"
                     : "every trial is done: `fieldcov sweep merge " + o.dir +
                           "` writes results.csv\n";
  } else if (s.done > 0) {
    out += "estimated time to finish: " + seconds_text(s.seconds_left) +
           " of trial time left (at the mean time of each configuration's done trials)";
    if (s.recent_rate) {
      char rate[64];
      std::snprintf(rate, sizeof(rate), "%.3g", *s.recent_rate);
      out += "; " + seconds_text(static_cast<double>(s.trials - s.done) / *s.recent_rate) +
             " at the recent rate (" + rate + " trials/s over the last " +
             std::to_string(s.recent_trials) + " trials)";
    }
    out += "\n";
  } else {
    out += "estimated time to finish: unknown until a trial is done\n";
  }
  if (s.failed > 0) {
    out += "failed trials (trials/<hash>.failed, or an unusable trial file) are computed again "
           "by a rerun\n";
  }
  if (s.stale > 0) {
    out += "note: " + std::to_string(s.stale) +
           " trial files in trials/ belong to no trial of the sweep file as it is now\n";
  }
  return out;
}

int run_status(const FolderOptions& o) {
  const SweepStatus s = sweep_status(o);
  std::fputs(status_text(o, s).c_str(), stdout);
  return 0;
}

int run_merge(const FolderOptions& o) {
  require_folder(o.dir);
  const std::string sweep_file = recorded_sweep_file(o.dir, o.sweep_file);
  const SweepPlan plan = plan_sweep(sweep_file);
  // Exclusive: no shard or sweep writes while the outputs are assembled.
  core::RunDir run(o.dir, core::process_command_line("sweep"),
                   {.overwrite = false, .resume = true, .resume_complete = true});
  const std::map<std::string, core::RunManifest> shards = core::read_shard_manifests(o.dir);
  const FolderScan scan = scan_folder(o.dir, plan, std::nullopt);
  std::vector<const TrialSpec*> missing;
  for (const TrialSpec& t : plan.trials) {
    if (!scan.results[static_cast<std::size_t>(t.index)]) missing.push_back(&t);
  }
  if (!missing.empty()) {
    std::string by_shard;
    const std::vector<int> counts = shard_counts(shards);
    if (!counts.empty()) {
      const int n = counts.front();
      std::vector<int> per(static_cast<std::size_t>(n), 0);
      for (const TrialSpec* t : missing) ++per[static_cast<std::size_t>(shard_of(*t, n))];
      for (int k = 0; k < n; ++k) {
        if (per[static_cast<std::size_t>(k)] == 0) continue;
        by_shard += (by_shard.empty() ? "" : ", ") + shard_text({k, n}) + ": " +
                    std::to_string(per[static_cast<std::size_t>(k)]);
      }
      by_shard = " (by shard: " + by_shard + ")";
    }
    std::fprintf(stderr,
                 "fieldcov: sweep merge: %zu of %zu trials are missing%s; run the missing shards "
                 "again, or `fieldcov sweep %s --out %s` to compute them here\n",
                 missing.size(), plan.trials.size(), by_shard.c_str(), sweep_file.c_str(),
                 o.dir.c_str());
    return 1;  // nothing written: the RunDir leaves the folder as it was
  }
  run.set_info("sweep_file", sweep_file);
  write_outputs(o.dir, plan, scan.results);
  run.finish(core::RunStatus::Complete);
  if (!o.quiet) {
    std::fputs(core::read_file(o.dir + "/table.md", "table").c_str(), stdout);
    std::printf("\nsweep merge: %zu trials from %zu shard manifest%s; results in %s/ "
                "(results.csv, table.md, timings.csv)\n",
                plan.trials.size(), shards.size(), shards.size() == 1 ? "" : "s", o.dir.c_str());
  }
  return 0;
}

}  // namespace fieldcov::study
