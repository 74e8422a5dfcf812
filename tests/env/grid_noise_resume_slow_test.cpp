// A noisy grid-world training run ([noise.sensing] and slip, whose streams are seeded by the
// state's reset count) stopped by SIGINT at a checkpoint and resumed ends with the files of the
// run never stopped (the resumed loop continues GridState::resets, learner/qlearning.h). Short
// episodes (learner.max_steps): noisy windows make many states, and every checkpoint writes them.
#include <signal.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli.h"
#include "support/spawn.h"

namespace fieldcov::env {
namespace {

using testing::Child;
using testing::kPaper;
using testing::TestDir;

TEST(GridNoiseResumeSlow, ANoisyGridRunResumesToTheSameFiles) {
  const TestDir dir;
  const std::vector<std::string> args = {"train",
                                         kPaper,
                                         "--episodes",
                                         "300",
                                         "--set",
                                         "learner.max_steps=300",
                                         "--set",
                                         "noise.actuation.slip=0.1",
                                         "--set",
                                         "noise.sensing.missed_obstacle=0.1",
                                         "--set",
                                         "noise.sensing.stale_coverage=0.1",
                                         "--quiet",
                                         "--no-figures",
                                         "--checkpoint-every",
                                         "10"};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> a = args;
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  {
    Child ref(dir, with({"--out", "ref"}));
    ASSERT_EQ(ref.wait(), 0) << ref.err();
  }
  {
    Child child(dir, with({"--out", "run"}));
    ASSERT_TRUE(testing::wait_for_file(child, dir / "run" / "checkpoint.bin", 60.0)) << child.err();
    child.signal(SIGINT);
    ASSERT_EQ(child.wait(), 130) << child.err();
  }
  {
    Child resumed(dir, with({"--resume", "run"}));
    ASSERT_EQ(resumed.wait(), 0) << resumed.err();
  }
  testing::expect_same_training(dir / "run", dir / "ref");
}

}  // namespace
}  // namespace fieldcov::env
