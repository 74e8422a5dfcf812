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
  ASSERT_NO_FATAL_FAILURE(testing::stop_at_checkpoint_and_resume(dir, args));
  testing::expect_same_training(dir / "run", dir / "ref");
}

}  // namespace
}  // namespace fieldcov::env
