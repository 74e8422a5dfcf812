// Sweeps beyond one machine, in process: --shard K/N and slurm (parsing, the assignment by
// hash), four shards plus a merge giving the results of one job, shards sharing one folder
// (never the same file; a second process of a shard refused; a shard run twice agreeing), a
// plain rerun completing what shards left, `sweep status` counts, and [output] keep.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/run_dir.h"
#include "study/mpi_sweep.h"
#include "study/shard.h"
#include "study/status.h"
#include "study/sweep.h"
#include "study/sweep_engine.h"
#include "study/sweep_file.h"
#include "support/input_error.h"
#include "support/tmpdir.h"

namespace fieldcov::study {
namespace {

namespace fs = std::filesystem;

using testing::input_error;
using testing::slurp;
using testing::spit;

// 2 robot counts x {random, frontier, qlearning (20 episodes)} x 2 seeds = 12 trials.
const char* const kSmall =
    "scenario = \"paper.toml\"\n"
    "seeds = 2\n"
    "[vary]\n"
    "\"robots.count\" = [1, 3]\n"
    "policy = [\"random\", \"frontier\", \"qlearning\"]\n"
    "[set]\n"
    "\"learner.episodes\" = 20\n"
    "[eval]\n"
    "max_steps = 3000\n";

SweepOptions options(const std::string& sweep_file, const fs::path& out, int jobs = 1) {
  SweepOptions o;
  o.path = sweep_file;
  o.out = out.string();
  o.jobs = jobs;
  o.quiet = true;
  return o;
}

SweepReport run_shard(const std::string& sweep_file, const fs::path& out, Shard shard) {
  SweepOptions o = options(sweep_file, out);
  o.shard = shard;
  return sweep(o);
}

EnvReader env_of(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    const auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

// A lock held as another process holds it (flock on a file description of its own), with the
// holder's text in the file.
class HeldLock {
 public:
  HeldLock(const fs::path& path, int how, const std::string& text) {
    fs::create_directories(path.parent_path());
    m_fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    EXPECT_GE(m_fd, 0) << path;
    EXPECT_EQ(::flock(m_fd, how | LOCK_NB), 0) << path;
    if (!text.empty()) {
      EXPECT_EQ(::ftruncate(m_fd, 0), 0);
      EXPECT_EQ(::pwrite(m_fd, text.data(), text.size(), 0), static_cast<ssize_t>(text.size()));
    }
  }
  ~HeldLock() {
    if (m_fd >= 0) ::close(m_fd);
  }
  HeldLock(const HeldLock&) = delete;
  HeldLock& operator=(const HeldLock&) = delete;

 private:
  int m_fd = -1;
};

// --- parsing and the assignment --------------------------------------------------------------

TEST(Shard, ParsesKOfNOneBased) {
  EXPECT_EQ(parse_shard("1/1"), (Shard{0, 1}));
  EXPECT_EQ(parse_shard("2/4"), (Shard{1, 4}));
  EXPECT_EQ(parse_shard("4/4"), (Shard{3, 4}));
  EXPECT_EQ(shard_name(parse_shard("3/8")), "3-of-8");
  EXPECT_EQ(shard_text(parse_shard("3/8")), "3/8");
}

TEST(Shard, RefusesBadTextNamingTheFlag) {
  for (const char* bad : {"0/4", "5/4", "1/0", "a/b", "3", "", "/", "1/", "-1/4", "1/4/2",
                          "1.5/4", "1/100001", " 1/4"}) {
    const std::string e = input_error([&] { parse_shard(bad); });
    EXPECT_NE(e.find("--shard: shard: expected K/N with 1 <= K <= N"), std::string::npos)
        << bad << ": " << e;
  }
}

TEST(Shard, SlurmReadsTheArrayVariables) {
  // --array=5-9:2 gives tasks 5, 7, 9: task 7 is the second of three.
  EXPECT_EQ(parse_shard("slurm", env_of({{"SLURM_ARRAY_TASK_ID", "7"},
                                         {"SLURM_ARRAY_TASK_MIN", "5"},
                                         {"SLURM_ARRAY_TASK_STEP", "2"},
                                         {"SLURM_ARRAY_TASK_COUNT", "3"}})),
            (Shard{1, 3}));
  // STEP unset: 1.
  EXPECT_EQ(parse_shard("slurm", env_of({{"SLURM_ARRAY_TASK_ID", "0"},
                                         {"SLURM_ARRAY_TASK_MIN", "0"},
                                         {"SLURM_ARRAY_TASK_COUNT", "4"}})),
            (Shard{0, 4}));
}

TEST(Shard, SlurmRefusesMissingOrInconsistentVariables) {
  const std::map<std::string, std::string> ok = {{"SLURM_ARRAY_TASK_ID", "3"},
                                                 {"SLURM_ARRAY_TASK_MIN", "1"},
                                                 {"SLURM_ARRAY_TASK_COUNT", "4"}};
  for (const std::string drop :
       {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_COUNT"}) {
    std::map<std::string, std::string> vars = ok;
    vars.erase(drop);
    const std::string e = input_error([&] { parse_shard("slurm", env_of(vars)); });
    EXPECT_NE(e.find("--shard: " + drop + ": expected set by Slurm"), std::string::npos) << e;
    EXPECT_NE(e.find("got not set"), std::string::npos) << e;
  }
  auto with = [&](const std::string& key, const std::string& value) {
    std::map<std::string, std::string> vars = ok;
    vars[key] = value;
    return input_error([&] { parse_shard("slurm", env_of(vars)); });
  };
  EXPECT_NE(with("SLURM_ARRAY_TASK_ID", "5").find("SLURM_ARRAY_TASK_ID: expected a task of an "
                                                  "evenly stepped array"),
            std::string::npos);  // 1 + 4 tasks: 1..4
  EXPECT_NE(with("SLURM_ARRAY_TASK_ID", "0").find("got 0"), std::string::npos);
  // STEP 2 from MIN 1: tasks 1, 3, 5, 7; task 2 is none of them.
  EXPECT_EQ(with("SLURM_ARRAY_TASK_STEP", "2"), "");
  {
    std::map<std::string, std::string> vars = ok;
    vars["SLURM_ARRAY_TASK_STEP"] = "2";
    vars["SLURM_ARRAY_TASK_ID"] = "2";
    EXPECT_NE(input_error([&] { parse_shard("slurm", env_of(vars)); })
                  .find("SLURM_ARRAY_TASK_ID: expected a task of an evenly stepped array MIN, "
                        "MIN+STEP, ... (MIN 1, STEP 2, COUNT 4); give --shard K/N"),
              std::string::npos);
  }
  EXPECT_NE(with("SLURM_ARRAY_TASK_COUNT", "x").find("SLURM_ARRAY_TASK_COUNT: expected a whole "
                                                     "number"),
            std::string::npos);
  EXPECT_NE(with("SLURM_ARRAY_TASK_COUNT", "0").find("SLURM_ARRAY_TASK_COUNT: expected from 1"),
            std::string::npos);
}

TEST(Shard, AssignmentIsTheHashModuloNAndCoversEveryTrialOnce) {
  const testing::TestDir dir = testing::paper_test_dir();
  const SweepPlan plan = plan_sweep(spit(dir / "s.toml", kSmall));
  ASSERT_EQ(plan.trials.size(), 12u);
  for (int n : {1, 2, 3, 4, 7}) {
    std::vector<int> per(static_cast<std::size_t>(n), 0);
    for (const TrialSpec& t : plan.trials) {
      const int k = shard_of(t, n);
      EXPECT_EQ(static_cast<std::uint64_t>(k), std::stoull(t.hash, nullptr, 16) % n) << t.hash;
      int owners = 0;
      for (int j = 0; j < n; ++j) owners += in_shard(t, {j, n}) ? 1 : 0;
      EXPECT_EQ(owners, 1);
      ++per[static_cast<std::size_t>(k)];
    }
  }
  // A pure function of the description: planning again (another process) gives the same split.
  const SweepPlan again = plan_sweep(dir / "s.toml");
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    EXPECT_EQ(shard_of(again.trials[i], 4), shard_of(plan.trials[i], 4));
  }
}

TEST(MpiLaunch, DetectedFromTheLauncherEnvironmentOnly) {
  EXPECT_FALSE(mpi_launched(env_of({})).has_value());
  EXPECT_FALSE(mpi_launched(env_of({{"SLURM_NTASKS", "4"}})).has_value());  // sbatch, no srun
  EXPECT_EQ(mpi_launched(env_of({{"OMPI_COMM_WORLD_SIZE", "3"}})), "OMPI_COMM_WORLD_SIZE=3");
  EXPECT_EQ(mpi_launched(env_of({{"PMI_SIZE", "2"}})), "PMI_SIZE=2");
  EXPECT_EQ(mpi_launched(env_of({{"PMIX_RANK", "0"}})), "PMIX_RANK=0");
}

// --- shards into one folder ------------------------------------------------------------------

TEST(Shards, FourShardsAndAMergeGiveTheResultsOfOneJob) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "s.toml", kSmall);
  ASSERT_TRUE(sweep(options(file, dir / "whole")).complete);

  const fs::path out = dir / "shards";
  std::int64_t computed = 0;
  std::set<std::string> written;
  for (int k = 0; k < 4; ++k) {
    const SweepReport r = run_shard(file, out, {k, 4});
    EXPECT_TRUE(r.complete) << k;
    EXPECT_EQ(r.computed, r.shard_trials) << k;
    computed += r.computed;
    EXPECT_FALSE(fs::exists(out / "results.csv")) << "a shard writes no combined output";
    EXPECT_FALSE(fs::exists(out / "run.json"));
    // The shard's manifest lists what it wrote: none of it written by another shard.
    const nlohmann::json m = nlohmann::json::parse(
        slurp(out / "shards" / (shard_name({k, 4}) + ".json")));
    EXPECT_EQ(m.at("status"), "complete");
    EXPECT_EQ(m.at("shard"), shard_name({k, 4}));
    EXPECT_EQ(m.at("info").at("shard"), shard_text({k, 4}));
    for (const auto& [name, f] : m.at("files").items()) {
      EXPECT_TRUE(written.insert(name).second) << name << " written by two shards";
      EXPECT_TRUE(name.starts_with("trials/")) << name;
    }
  }
  EXPECT_EQ(computed, 12);
  EXPECT_EQ(written.size(), 12u);

  FolderOptions merge;
  merge.dir = out.string();
  merge.quiet = true;
  ASSERT_EQ(run_merge(merge), 0);
  EXPECT_EQ(slurp(out / "results.csv"), slurp(dir / "whole" / "results.csv"));
  EXPECT_TRUE(fs::exists(out / "timings.csv"));
  EXPECT_TRUE(fs::exists(out / "table.md"));
  const std::optional<core::RunManifest> run = core::read_run_manifest(out.string());
  ASSERT_TRUE(run.has_value());
  EXPECT_EQ(run->status, "complete");
  EXPECT_EQ(run->files.count("results.csv"), 1u);
  EXPECT_EQ(run->files.count("shards/1-of-4.json"), 1u);
  // Merging again is allowed and gives the same bytes.
  ASSERT_EQ(run_merge(merge), 0);
  EXPECT_EQ(slurp(out / "results.csv"), slurp(dir / "whole" / "results.csv"));
}

TEST(Shards, MergeOfAnIncompleteFolderWritesNothing) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "s.toml", kSmall);
  const fs::path out = dir / "out";
  for (int k = 0; k < 3; ++k) run_shard(file, out, {k, 4});
  FolderOptions merge;
  merge.dir = out.string();
  merge.quiet = true;
  ::testing::internal::CaptureStderr();
  const int status = run_merge(merge);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 1);
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  EXPECT_FALSE(fs::exists(out / "run.json"));
  const SweepPlan plan = plan_sweep(file);
  const auto missing = std::count_if(plan.trials.begin(), plan.trials.end(),
                                     [](const TrialSpec& t) { return in_shard(t, {3, 4}); });
  ASSERT_GT(missing, 0);
  EXPECT_NE(err.find(std::to_string(missing) + " of 12 trials are missing (by shard: 4/4: " +
                     std::to_string(missing) + ")"),
            std::string::npos)
      << err;

  // A plain rerun computes exactly the missing shard's trials and writes the outputs.
  const SweepReport r = sweep(options(file, out));
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.computed, missing);
  EXPECT_EQ(r.reused, 12 - missing);
  ASSERT_TRUE(sweep(options(file, dir / "whole")).complete);
  EXPECT_EQ(slurp(out / "results.csv"), slurp(dir / "whole" / "results.csv"));
}

TEST(Shards, TheSameShardTwiceIsRefusedWhileRunningAndAgreesAfter) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "s.toml", kSmall);
  const fs::path out = dir / "out";
  {
    // Another process of shard 2/4 holds the folder's lock shared and its own exclusive (a
    // second open file description conflicts with flock even in one process).
    const HeldLock folder(out / ".fieldcov.lock", LOCK_SH, "");
    const HeldLock held(out / "shards" / "2-of-4.lock", LOCK_EX, "pid 4242: fieldcov sweep\n");
    const std::string e = input_error([&] { run_shard(file, out, {1, 4}); });
    EXPECT_NE(e.find("shard 2-of-4 is already running into this folder (pid 4242: fieldcov sweep)"),
              std::string::npos)
        << e;
    // Other shards run beside it.
    EXPECT_TRUE(run_shard(file, out, {0, 4}).complete);
    // A plain sweep or a merge is refused while a shard runs, naming it.
    const std::string plain = input_error([&] { sweep(options(file, out)); });
    EXPECT_NE(plain.find("another fieldcov run is writing into this folder (shard 2-of-4 (pid "
                         "4242: fieldcov sweep)); wait for it to end"),
              std::string::npos)
        << plain;
    FolderOptions merge;
    merge.dir = out.string();
    EXPECT_NE(input_error([&] { run_merge(merge); }).find("shard 2-of-4"), std::string::npos);
  }
  // Run twice, one after the other, a shard agrees with itself: the second run reuses all.
  const SweepReport first = run_shard(file, out, {1, 4});
  const std::map<std::string, std::string> before = testing::files_of(out / "trials");
  const SweepReport second = run_shard(file, out, {1, 4});
  EXPECT_EQ(second.computed, 0);
  EXPECT_EQ(second.reused, first.shard_trials);
  EXPECT_EQ(testing::files_of(out / "trials"), before);
}

TEST(Shards, APlainSweepHoldingTheFolderRefusesShards) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "s.toml", kSmall);
  const fs::path out = dir / "out";
  const HeldLock held(out / ".fieldcov.lock", LOCK_EX, "pid 4343: fieldcov sweep s.toml\n");
  const std::string e = input_error([&] { run_shard(file, out, {0, 2}); });
  EXPECT_NE(e.find("another fieldcov run is writing into this folder (pid 4343: fieldcov sweep "
                   "s.toml)"),
            std::string::npos)
      << e;
  FolderOptions f;
  f.dir = out.string();
  EXPECT_EQ(core::folder_writer(out.string()), "pid 4343: fieldcov sweep s.toml");
}

TEST(Shards, RefuseOverwriteAndAFolderOfAnotherCommand) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "s.toml", kSmall);
  SweepOptions o = options(file, dir / "out");
  o.shard = Shard{0, 2};
  o.overwrite = true;
  EXPECT_NE(input_error([&] { sweep(o); }).find("--overwrite: overwrite: not with --shard"),
            std::string::npos);
  // A train run's folder is not a sweep's.
  const fs::path train = dir / "train";
  {
    core::RunDir r(train.string(), core::CommandLine{"train", {"fieldcov", "train"}}, {});
    r.write("summary.json", "{}\n");
    r.finish(core::RunStatus::Complete);
  }
  const std::string e = input_error([&] { run_shard(file, train, {0, 2}); });
  EXPECT_NE(e.find("the folder holds a `train` run"), std::string::npos) << e;
}

// --- status ----------------------------------------------------------------------------------

TEST(SweepStatusCounts, MatchTheFolder) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "s.toml", kSmall);
  const fs::path out = dir / "out";
  SweepOptions o = options(file, out);
  o.max_trials = 5;
  ASSERT_FALSE(sweep(o).complete);
  const SweepPlan plan = plan_sweep(file);
  // Trials 0..4 are done. Truncate trial 0's file (unusable: failed) and record trial 7 as
  // failed: 4 done, 2 failed, 6 left.
  const std::string t0 = trial_path(out.string(), plan.trials[0]);
  const std::string text = slurp(t0);
  spit(t0, text.substr(0, text.size() / 2));
  store_failure(out.string(), plan.trials[7], "boom");
  FolderOptions f;
  f.dir = out.string();
  const SweepStatus s = sweep_status(f);
  EXPECT_EQ(s.sweep_file, fs::absolute(file).lexically_normal().string());
  EXPECT_EQ(s.trials, 12);
  EXPECT_EQ(s.done, 4);
  EXPECT_EQ(s.failed, 2);
  EXPECT_EQ(s.left, 6);
  EXPECT_FALSE(s.outputs);
  EXPECT_FALSE(s.writer.has_value());
  EXPECT_TRUE(s.shards.empty());
  EXPECT_GT(s.trial_seconds, 0.0);
  EXPECT_GT(s.seconds_left, 0.0);
  const std::string textual = status_text(f, s);
  EXPECT_NE(textual.find("12 trials: 4 done, 2 failed, 6 left"), std::string::npos) << textual;
  EXPECT_NE(textual.find("estimated time to finish: "), std::string::npos) << textual;
  EXPECT_NE(textual.find("running: nothing"), std::string::npos) << textual;

  // The rerun computes the failed and the left trials and removes the failure record.
  const SweepReport r = sweep(options(file, out));
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.computed, 8);
  EXPECT_FALSE(fs::exists(failure_path(out.string(), plan.trials[7])));
  const SweepStatus after = sweep_status(f);
  EXPECT_EQ(after.done, 12);
  EXPECT_EQ(after.failed + after.left, 0);
  EXPECT_TRUE(after.outputs);
  EXPECT_NE(status_text(f, after).find("finished: results.csv"), std::string::npos);
}

TEST(SweepStatusCounts, ShardsAreListedWithTheirState) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "s.toml", kSmall);
  const fs::path out = dir / "out";
  run_shard(file, out, {0, 2});
  FolderOptions f;
  f.dir = out.string();
  {
    core::RunDir held(out.string(), core::CommandLine{"sweep", {"fieldcov", "sweep"}},
                      {.resume = true, .shard = "2-of-2"});
    const SweepStatus s = sweep_status(f);
    const SweepPlan plan = plan_sweep(file);
    const auto first = std::count_if(plan.trials.begin(), plan.trials.end(),
                                     [](const TrialSpec& t) { return in_shard(t, {0, 2}); });
    EXPECT_EQ(s.done, first);
    EXPECT_EQ(s.left, 12 - first);
    EXPECT_EQ(s.shard_status.at("1-of-2"), "complete");
    EXPECT_EQ(s.shards.count("2-of-2"), 1u);
    EXPECT_NE(status_text(f, s).find("shard 2-of-2: running (pid "), std::string::npos);
  }
}

TEST(SweepStatusCounts, AFolderWithoutASweepIsBadInput) {
  const testing::TestDir dir = testing::paper_test_dir();
  fs::create_directories(dir / "empty");
  FolderOptions f;
  f.dir = (dir / "empty").string();
  EXPECT_NE(input_error([&] { sweep_status(f); }).find("no sweep recorded here"),
            std::string::npos);
  f.dir = (dir / "missing").string();
  EXPECT_NE(input_error([&] { sweep_status(f); }).find("no such sweep folder"), std::string::npos);
  EXPECT_NE(input_error([&] { run_merge(f); }).find("no such sweep folder"), std::string::npos);
}

// --- [output] keep ---------------------------------------------------------------------------

TEST(OutputKeep, WritesEachTrialsArtifactsAndLeavesTheResultsAlone) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string plain = spit(dir / "plain.toml", kSmall);
  const std::string kept = spit(dir / "kept.toml", std::string(kSmall) +
                                                       "[output]\nkeep = [\"qtable\", \"curves\"]\n");
  ASSERT_TRUE(sweep(options(plain, dir / "a")).complete);
  ASSERT_TRUE(sweep(options(kept, dir / "b", 2)).complete);
  EXPECT_EQ(slurp(dir / "a" / "results.csv"), slurp(dir / "b" / "results.csv"));
  const SweepPlan plan = plan_sweep(kept);
  EXPECT_TRUE(plan.keep.qtable);
  EXPECT_TRUE(plan.keep.curves);
  for (const TrialSpec& t : plan.trials) {
    const fs::path a = artifact_dir((dir / "b").string(), t);
    const bool q = plan.configs[static_cast<std::size_t>(t.config)].policy == PolicyKind::QLearning;
    EXPECT_EQ(fs::exists(a / "qtable.bin"), q) << t.index;
    EXPECT_EQ(fs::exists(a / "learning-curve.svg"), q) << t.index;
    EXPECT_EQ(fs::exists(a / "learning-curve.png"), q) << t.index;
    ASSERT_TRUE(fs::exists(a / "episodes.csv")) << t.index;
    const std::string csv = slurp(a / "episodes.csv");
    // Training episodes (20) of a qlearning trial, the one evaluation episode of the others.
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), q ? 21 : 2) << t.index;
    EXPECT_TRUE(csv.starts_with("episode,steps,reward,epsilon,covered,free,q_states")) << csv;
    EXPECT_FALSE(fs::exists(artifact_dir((dir / "a").string(), t)));
  }
  // The run's manifest lists the artifacts (so --overwrite removes them).
  const std::optional<core::RunManifest> m = core::read_run_manifest((dir / "b").string());
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->files.count("trials/" + plan.trials[4].hash + "/qtable.bin"), 1u);
  // A folder swept without keep, rerun with it: the trials lacking artifacts are computed again.
  fs::copy_file(kept, dir / "a.toml");
  SweepOptions again = options(kept, dir / "a");
  const SweepReport r = sweep(again);
  EXPECT_EQ(r.computed, 12);
  EXPECT_EQ(slurp(dir / "a" / "results.csv"), slurp(dir / "b" / "results.csv"));
  EXPECT_EQ(slurp(artifact_dir((dir / "a").string(), plan.trials[4]) + "/qtable.bin"),
            slurp(artifact_dir((dir / "b").string(), plan.trials[4]) + "/qtable.bin"));
  EXPECT_EQ(sweep(again).computed, 0);
  // --overwrite removes them with the rest.
  again.overwrite = true;
  again.max_trials = 0;
  sweep(again);
  EXPECT_FALSE(fs::exists(artifact_dir((dir / "a").string(), plan.trials[4])));
}

std::string keep_error(const std::string& output) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path =
      spit(dir / "sweep.toml", "scenario = \"paper.toml\"\n[output]\n" + output);
  return input_error([&] { parse_sweep(path); });
}

TEST(OutputKeep, BadValuesNameFileLineColumnAndKey) {
  EXPECT_NE(keep_error("keep = \"qtable\"\n")
                .find("sweep.toml:3:8: output.keep: expected a list of artifacts to keep per "
                      "trial, e.g. keep = [\"qtable\", \"curves\"], got string \"qtable\""),
            std::string::npos)
      << keep_error("keep = \"qtable\"\n");
  const std::string typo = keep_error("keep = [\"curves\", \"qtabel\"]\n");
  EXPECT_NE(typo.find("sweep.toml:3:19: output.keep: expected \"qtable\" or \"curves\", got "
                      "\"qtabel\"; did you mean 'qtable'?"),
            std::string::npos)
      << typo;
  const std::string dup = keep_error("keep = [\"curves\", \"curves\"]\n");
  EXPECT_NE(dup.find("sweep.toml:3:19: output.keep: duplicate value \"curves\""),
            std::string::npos)
      << dup;
  const std::string number = keep_error("keep = [1]\n");
  EXPECT_NE(number.find("sweep.toml:3:9: output.keep: expected \"qtable\" or \"curves\", got "
                        "integer 1"),
            std::string::npos)
      << number;
  const std::string unknown = keep_error("kept = [\"qtable\"]\n");
  EXPECT_NE(unknown.find("sweep.toml:3:1: output.kept: unknown key; did you mean 'output.keep'?"),
            std::string::npos)
      << unknown;
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "s.toml", "scenario = \"paper.toml\"\noutput = 3\n");
  EXPECT_NE(input_error([&] { parse_sweep(path); })
                .find("s.toml:2:10: output: expected a table ([output]), got integer 3"),
            std::string::npos);
  // An empty list keeps nothing.
  const std::string empty = spit(dir / "e.toml", "scenario = \"paper.toml\"\n[output]\nkeep = []\n");
  EXPECT_FALSE(parse_sweep(empty).keep_qtable || parse_sweep(empty).keep_curves);
}

}  // namespace
}  // namespace fieldcov::study
