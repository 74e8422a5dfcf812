// `fieldcov sweep --shard`, `sweep merge`, `sweep status` and [output] keep through the built
// binary: a Slurm job array's four tasks (--shard slurm, the array variables set as Slurm sets
// them) and a merge give the results.csv of --jobs 1; status prints the folder's counts; the
// kept qtable.bin and episodes.csv are `fieldcov train`'s; one-line errors for bad input.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::expect_bad_input;
using testing::kPaper;
using testing::lines;
using testing::quote;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::spit;
using testing::TestDir;

std::string small_sweep(const TestDir& dir) {
  return spit(dir / "s.toml", "scenario = \"" + kPaper +
                                  "\"\nseeds = 2\n[vary]\n\"robots.count\" = [1, 2]\n"
                                  "policy = [\"qlearning\", \"frontier\", \"random\"]\n[set]\n"
                                  "\"learner.episodes\" = 20\n");
}

// Slurm's variables for task `id` of `--array=10-16:2` (4 tasks: 10, 12, 14, 16).
std::string slurm_env(int id) {
  return "SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
         " SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_STEP=2 SLURM_ARRAY_TASK_COUNT=4 ";
}

TEST(SweepClusterCli, SlurmArrayTasksAndAMergeGiveTheResultsOfOneJob) {
  const TestDir dir;
  const std::string file = small_sweep(dir);
  Result r = run(dir, "sweep " + quote(file) + " --jobs 1 --quiet --out one");
  ASSERT_EQ(r.status, 0) << r.err;
  for (int task = 0; task < 4; ++task) {
    // The shell applies the variables to the binary: run() puts them before its path.
    const std::string cmd = "cd " + quote(dir.path()) + " && " + slurm_env(10 + 2 * task) +
                            quote(testing::kBinary) + " sweep " + quote(file) +
                            " --shard slurm --out arr >" + quote(dir / "o.txt") + " 2>" +
                            quote(dir / "e.txt");
    ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "e.txt");
    const std::string out = slurp(dir / "o.txt");
    EXPECT_NE(out.find("sweep shard " + std::to_string(task + 1) + "/4: "), std::string::npos)
        << out;
    EXPECT_NE(out.find(task < 3 ? "done; when every shard is" : "every shard is done"),
              std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(dir / "arr" / "results.csv"));
    EXPECT_TRUE(fs::exists(dir / "arr" / "shards" / (std::to_string(task + 1) + "-of-4.json")));
  }
  r = run(dir, "sweep status arr");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("12 trials: 12 done, 0 failed, 0 left"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shard 3-of-4: complete"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("`fieldcov sweep merge arr` writes results.csv"), std::string::npos)
      << r.out;

  r = run(dir, "sweep merge arr");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| frontier |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sweep merge: 12 trials from 4 shard manifests"), std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(dir / "arr" / "results.csv"), slurp(dir / "one" / "results.csv"));
  r = run(dir, "sweep status arr");
  EXPECT_NE(r.out.find("finished: results.csv, timings.csv and table.md are written"),
            std::string::npos)
      << r.out;
}

TEST(SweepClusterCli, StatusOfAnInterruptedSweep) {
  const TestDir dir;
  const std::string file = small_sweep(dir);
  // Two of four shards: their trials are done, the rest left.
  for (const char* k : {"1/4", "3/4"}) {
    ASSERT_EQ(run(dir, "sweep " + quote(file) + " --shard " + k + " --quiet --out s").status, 0);
  }
  std::size_t done = 0;
  for (const auto& e : fs::directory_iterator(dir / "s" / "trials")) {
    done += e.path().extension() == ".json" ? 1 : 0;
  }
  ASSERT_GT(done, 0u);
  const Result r = run(dir, "sweep status s");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("12 trials: " + std::to_string(done) + " done, 0 failed, " +
                       std::to_string(12 - done) + " left"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("running: nothing"), std::string::npos) << r.out;
  if (done < 12) {
    EXPECT_NE(r.out.find("estimated time to finish: "), std::string::npos) << r.out;
    // merge refuses, naming what is missing, and writes nothing.
    const Result m = run(dir, "sweep merge s");
    EXPECT_EQ(m.status, 1) << m.err;
    EXPECT_NE(m.err.find(std::to_string(12 - done) + " of 12 trials are missing (by shard: 2/4"),
              std::string::npos)
        << m.err;
    EXPECT_FALSE(fs::exists(dir / "s" / "results.csv"));
  }
  // A plain rerun completes the folder.
  const Result plain = run(dir, "sweep " + quote(file) + " --quiet --out s");
  EXPECT_EQ(plain.status, 0) << plain.err;
  EXPECT_TRUE(fs::exists(dir / "s" / "results.csv"));
}

TEST(SweepClusterCli, KeptArtifactsAreTrainsFiles) {
  const TestDir dir;
  const std::string file = spit(dir / "k.toml", "scenario = \"" + kPaper +
                                                    "\"\nseeds = [3]\n[set]\n"
                                                    "\"robots.count\" = 2\n"
                                                    "\"learner.episodes\" = 40\n[output]\n"
                                                    "keep = [\"qtable\", \"curves\"]\n");
  Result r = run(dir, "sweep " + quote(file) + " --quiet --out k");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run(dir, "train " + quote(kPaper) + " --robots 2 --episodes 40 --seed 3 --quiet --out t");
  ASSERT_EQ(r.status, 0) << r.err;
  fs::path trial;
  for (const auto& e : fs::directory_iterator(dir / "k" / "trials")) {
    if (e.is_directory()) trial = e.path();
  }
  ASSERT_FALSE(trial.empty());
  EXPECT_TRUE(slurp(trial / "qtable.bin") == slurp(dir / "t" / "qtable.bin"));
  EXPECT_EQ(slurp(trial / "episodes.csv"), slurp(dir / "t" / "episodes.csv"));
  EXPECT_EQ(slurp(trial / "learning-curve.svg").substr(0, 5), "<?xml");
  EXPECT_EQ(slurp(trial / "learning-curve.png").substr(1, 3), "PNG");
  // The kept table evaluates as train's does.
  r = run(dir, "eval " + quote(kPaper) + " --robots 2 --policy " + quote(trial / "qtable.bin"));
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(SweepClusterCli, BadInputIsOneLine) {
  const TestDir dir;
  const std::string file = small_sweep(dir);
  for (const char* bad : {"0/4", "5/4", "x", "2"}) {
    expect_bad_input(run(dir, "sweep " + quote(file) + " --shard " + bad + " --out o"),
                     {"--shard: shard: expected K/N with 1 <= K <= N"});
  }
  // --shard slurm outside a job array.
  const std::string cmd = "cd " + quote(dir.path()) +
                          " && env -u SLURM_ARRAY_TASK_ID " + quote(testing::kBinary) +
                          " sweep " + quote(file) + " --shard slurm --out o >" +
                          quote(dir / "o.txt") + " 2>" + quote(dir / "e.txt");
  const int raw = std::system(cmd.c_str());
  Result slurm;
  slurm.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  slurm.err = slurp(dir / "e.txt");
  expect_bad_input(slurm, {"--shard: SLURM_ARRAY_TASK_ID: expected set by Slurm"});
  expect_bad_input(run(dir, "sweep " + quote(file) + " --shard 1/2 --overwrite --out o"),
                   {"--overwrite: overwrite: not with --shard"});
  expect_bad_input(run(dir, "sweep"), {"sweep: sweep_file: expected a sweep file"});
  expect_bad_input(run(dir, "sweep merge nowhere"), {"nowhere: no such sweep folder"});
  expect_bad_input(run(dir, "sweep status nowhere"), {"nowhere: no such sweep folder"});
  fs::create_directories(dir / "empty");
  expect_bad_input(run(dir, "sweep status empty"), {"empty: no sweep recorded here"});
  spit(dir / "keep.toml",
       "scenario = \"" + kPaper + "\"\n[output]\nkeep = [\"curve\"]\n");
  expect_bad_input(run(dir, "sweep keep.toml --out o"),
                   {"keep.toml:3:9: output.keep: expected \"qtable\" or \"curves\", got "
                    "\"curve\"; did you mean 'curves'?"});
}

}  // namespace
}  // namespace fieldcov::app
