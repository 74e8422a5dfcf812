// `train` interrupted and resumed through the built binary (app/resume.h, docs/cli.md
// "Checkpoints and --resume"): SIGINT and SIGTERM stop it after a checkpoint with exit 130 / 143
// and an interrupted run.json; kill -9 at a few moments, each followed by --resume, ends with the
// files of the run that was never stopped (timings aside), also across layouts; a resume with
// another scenario or other flags is refused. The 20-kill versions are in
// resume_cli_slow_test.cpp.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"
#include "support/expect.h"
#include "support/spawn.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::Child;
using testing::expect_bad_input;
using testing::kPaper;
using testing::quote;
using testing::read_json;
using testing::run;
using testing::slurp;
using testing::spit;
using testing::TestDir;

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A long training run into `dir`/run, stopped by `sig` once its first checkpoint is written.
void expect_stopped_by(int sig, int status) {
  TestDir dir;
  Child child(dir, {"train", kPaper, "--episodes", "1000000", "--checkpoint-every", "1",
                    "--no-figures", "--quiet", "--out", "run"});
  ASSERT_TRUE(wait_for_file(child, dir / "run" / "checkpoint.bin", 10.0)) << child.err();
  child.signal(sig);
  EXPECT_EQ(child.wait(), status) << child.err();
  EXPECT_TRUE(fs::exists(dir / "run" / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(dir / "run" / "episodes.csv"));
  const nlohmann::json m = read_json(dir / "run" / "run.json");
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_TRUE(m["files"].contains("checkpoint.bin")) << m.dump(2);
  EXPECT_HAS(child.err(), sig == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM");
  EXPECT_HAS(child.err(), "--resume run");
}

TEST(ResumeCli, SigintStopsWithACheckpointAndExit130) { expect_stopped_by(SIGINT, 130); }
TEST(ResumeCli, SigtermStopsWithACheckpointAndExit143) { expect_stopped_by(SIGTERM, 143); }

TEST(ResumeCli, ResumeWithOtherFlagsOrAnotherScenarioIsRefused) {
  TestDir dir;
  const std::string scenario = (dir / "field.toml").string();
  spit(scenario, slurp(kPaper));
  {
    Child child(dir, {"train", scenario, "--episodes", "1000000", "--checkpoint-every", "1",
                      "--no-figures", "--quiet", "--out", "run"});
    ASSERT_TRUE(wait_for_file(child, dir / "run" / "checkpoint.bin", 10.0)) << child.err();
    child.signal(SIGINT);
    ASSERT_EQ(child.wait(), 130) << child.err();
  }
  const std::string base = "train " + quote(scenario) + " --episodes 1000000 --no-figures --quiet";
  expect_bad_input(run(dir, base + " --seed 2 --resume run"), {"checkpoint", "seed 1", "seed 2"});
  expect_bad_input(run(dir, base + " --robots 2 --resume run"), {"checkpoint", "robots"});
  expect_bad_input(run(dir, "train " + quote(scenario) + " --episodes 999 --no-figures --resume run"),
                   {"checkpoint", "episodes"});
  spit(scenario, slurp(kPaper) + "\n# edited\n");
  expect_bad_input(run(dir, base + " --resume run"), {"checkpoint", "scenario digest"});
  // The refusals left the folder as it was: still interrupted, still resumable.
  EXPECT_EQ(read_json(dir / "run" / "run.json")["status"], "interrupted");
  EXPECT_TRUE(fs::exists(dir / "run" / "checkpoint.bin"));
  // --resume with --out or --overwrite is a usage error.
  EXPECT_EQ(run(dir, base + " --resume run --out other").status, 2);
  EXPECT_EQ(run(dir, base + " --resume run --overwrite").status, 2);
  // A damaged checkpoint is refused with one line naming it.
  std::string bytes = slurp(dir / "run" / "checkpoint.bin");
  bytes.resize(bytes.size() / 2);
  spit(dir / "run" / "checkpoint.bin", bytes);
  spit(scenario, slurp(kPaper));
  expect_bad_input(run(dir, base + " --resume run"), {"checkpoint.bin", "bytes"});
}

// Trains `args` into `dir`/run: started with --resume on the empty folder, killed (SIGKILL) after
// each of `delays` seconds and resumed, then run to its end; returns the last exit status.
int train_with_kills(const fs::path& dir, const std::vector<std::string>& args,
                     const std::vector<double>& delays) {
  const std::vector<std::string> resume = join(args, {"--resume", "run"});
  for (const double delay : delays) {
    if (testing::run_complete(dir / "run")) return 0;  // a kill came after the end
    Child child(dir, resume);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    child.signal(SIGKILL);
    const int status = child.wait();
    EXPECT_TRUE(status == -SIGKILL || status == 0) << status << " " << child.err();
  }
  if (testing::run_complete(dir / "run")) return 0;
  Child last(dir, resume);
  return last.wait();
}

TEST(ResumeCli, KilledAndResumedTrainingEndsWithTheSameFiles) {
  TestDir dir;
  const std::vector<std::string> args = {"train",  kPaper,   "--episodes", "300", "--seed", "4",
                                         "--checkpoint-every", "25", "--no-figures", "--quiet"};
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(dir, "train " + quote(kPaper) +
                         " --episodes 300 --seed 4 --no-figures --quiet --out ref")
                .status,
            0);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(train_with_kills(dir, args, {0.2 * t, 0.3 * t, 0.25 * t}), 0);
  testing::expect_same_training(dir / "run", dir / "ref");
  EXPECT_EQ(read_json(dir / "run" / "run.json")["status"], "complete");
}

TEST(ResumeCli, ResumedLayoutCyclesContinueAtTheRightLayout) {
  TestDir dir;
  const std::string random = std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/random-12x12.toml";
  ASSERT_EQ(run(dir, "train " + quote(random) +
                         " --layouts 7 --episodes 400 --no-figures --quiet --out ref")
                .status,
            0);
  // Stopped by SIGINT at a checkpoint of every 40 episodes (mid-cycle: 40 = 5 x 7 + 5), resumed.
  const std::vector<std::string> args = {"train",      random, "--layouts", "7", "--episodes",
                                         "400",         "--no-figures", "--quiet",
                                         "--checkpoint-every", "40"};
  {
    Child child(dir, join(args, {"--out", "run"}));
    ASSERT_TRUE(wait_for_file(child, dir / "run" / "checkpoint.bin", 10.0)) << child.err();
    child.signal(SIGINT);
    const int status = child.wait();
    ASSERT_TRUE(status == 130 || status == 0) << status;
  }
  if (!testing::run_complete(dir / "run")) {  // (the signal may come after the last episode)
    Child last(dir, join(args, {"--resume", "run"}));
    ASSERT_EQ(last.wait(), 0) << last.err();
  }
  testing::expect_same_training(dir / "run", dir / "ref");
}

TEST(ResumeCli, ACompleteRunHasNothingToResumeAndNoCheckpointLeft) {
  TestDir dir;
  const std::string base = "train " + quote(kPaper) + " --episodes 20 --no-figures --quiet";
  ASSERT_EQ(run(dir, base + " --checkpoint-every 3 --out run").status, 0);
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoint.bin"));
  EXPECT_FALSE(read_json(dir / "run" / "run.json")["files"].contains("checkpoint.bin"));
  expect_bad_input(run(dir, base + " --resume run"), {"nothing to resume"});
  // --checkpoint-every is checked.
  expect_bad_input(run(dir, base + " --checkpoint-every 0 --out bad"), {"--checkpoint-every"});
  expect_bad_input(run(dir, base + " --checkpoint-every 5m --out bad"), {"--checkpoint-every"});
}

}  // namespace
}  // namespace fieldcov::app
