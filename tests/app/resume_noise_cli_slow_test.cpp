// A noisy physics-world training run (issue 15's [noise], whose streams are seeded by the
// world state's reset count) stopped by SIGINT at a checkpoint and resumed ends with the files
// of the run never stopped: the resumed loop continues the reset count (learner/qlearning.h).
#include <signal.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli.h"
#include "support/spawn.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::kPaper;
using testing::slurp;
using testing::TestDir;

TEST(ResumeNoiseCliSlow, ANoisyPhysicsRunResumesToTheSameFiles) {
  const TestDir dir;
  const std::vector<std::string> args = {
      "train", kPaper, "--world", "physics", "--episodes", "30", "--set",
      "noise.actuation.slip=0.05", "--set", "noise.sensing.missed_obstacle=0.1", "--quiet",
      "--no-figures", "--checkpoint-every", "5"};
  ASSERT_NO_FATAL_FAILURE(testing::stop_at_checkpoint_and_resume(dir, args));
  EXPECT_EQ(slurp(dir / "run" / "episodes.csv"), slurp(dir / "ref" / "episodes.csv"));
  EXPECT_TRUE(slurp(dir / "run" / "qtable.bin") == slurp(dir / "ref" / "qtable.bin"));
}

}  // namespace
}  // namespace fieldcov::app
