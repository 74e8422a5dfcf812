// kill -9 at 20 random moments of a grid-world training run, each followed by `train --resume`,
// ends with episodes.csv, qtable.bin and summary.json (timings aside) of the run that was never
// stopped; the physics world the same at a smaller size with a few kills (issue 14).
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli.h"
#include "support/spawn.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::Child;
using testing::kPaper;
using testing::quote;
using testing::read_json;
using testing::run;
using testing::TestDir;

// The reference run's wall time t, then `kills` runs with --resume, each killed at a random
// moment of its run (uniform in [0, 2 t / kills]), then one to the end; compared with the
// reference.
void expect_kills_resume_exactly(const std::vector<std::string>& args, int kills,
                                 std::uint64_t seed) {
  TestDir dir;
  std::string line;
  for (const std::string& a : args) line += quote(a) + " ";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(dir, line + "--out ref").status, 0);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937_64 random(seed);
  // Moments within a run, spread so that the kills together cover about the whole training
  // (each resumed run starts where the last checkpoint left off).
  std::uniform_real_distribution<double> moment(0.0, 2.0 * t / kills);
  std::vector<std::string> resume = args;
  resume.insert(resume.end(), {"--resume", "run"});
  int killed = 0;
  for (int k = 0; k < kills; ++k) {
    if (testing::run_complete(dir / "run")) break;  // a kill came after the end
    Child child(dir, resume);
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
    child.signal(SIGKILL);
    const int status = child.wait();
    killed += status == -SIGKILL;
    ASSERT_TRUE(status == -SIGKILL || status == 0) << status << " " << child.err();
  }
  EXPECT_GT(killed, kills / 2);  // most kills landed inside a run
  if (!testing::run_complete(dir / "run")) {
    Child last(dir, resume);
    ASSERT_EQ(last.wait(), 0) << last.err();
  }
  testing::expect_same_training(dir / "run", dir / "ref");
  EXPECT_EQ(read_json(dir / "run" / "run.json")["status"], "complete");
}

TEST(ResumeCliSlow, TwentyKillsInTheGridWorld) {
  expect_kills_resume_exactly({"train", kPaper, "--episodes", "600", "--seed", "2", "--delta",
                               "3", "--checkpoint-every", "10", "--no-figures", "--quiet"},
                              20, 14);
}

TEST(ResumeCliSlow, TwentyKillsOfTheTunedLearner) {
  expect_kills_resume_exactly({"train", kPaper, "--learner", "tuned", "--episodes", "300",
                               "--checkpoint-every", "5", "--no-figures", "--quiet"},
                              20, 15);
}

TEST(ResumeCliSlow, KillsInThePhysicsWorld) {
  expect_kills_resume_exactly({"train", kPaper, "--world", "physics", "--episodes", "40", "--set",
                               "learner.max_steps=200", "--checkpoint-every", "2",
                               "--no-figures", "--quiet"},
                              5, 16);
}

}  // namespace
}  // namespace fieldcov::app
