// `fieldcov eval --out` interrupted through the built binary (app/resume.h, docs/cli.md): SIGINT
// stops it between episodes with exit 130, a checkpoint and an interrupted run.json; a resume
// with other flags, or with --video, is refused; `paper --resume` is not with `--out`. The
// kill-and-resume runs are in eval_resume_cli_slow_test.cpp and paper_resume_cli_slow_test.cpp.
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
using testing::joined;
using testing::kPaper;
using testing::read_json;
using testing::run;
using testing::slurp;
using testing::with;
using testing::TestDir;

// Random-policy episodes draw from the evaluation stream, so a resume that lost or repeated a
// draw would show in every later episode.
std::vector<std::string> eval_args(int episodes, int seed = 3) {
  return {"eval", kPaper, "--policy", "random", "--episodes", std::to_string(episodes),
          "--seed", std::to_string(seed), "--quiet"};
}

TEST(PaperResumeCli, ResumeWithOutIsAUsageError) {
  const TestDir dir;
  const testing::Result r = run(dir, "paper --resume a --out b");
  EXPECT_EQ(r.status, 2);
  EXPECT_HAS(r.err, "--resume");
}

TEST(EvalResumeCli, SigintStopsBetweenEpisodesWithACheckpointAndExit130) {
  const TestDir dir;
  Child child(dir, with(eval_args(10000000), {"--checkpoint-every", "1", "--out", "run"}));
  ASSERT_TRUE(testing::wait_for_file(child, dir / "run" / "checkpoint.bin", 10.0)) << child.err();
  child.signal(SIGINT);
  EXPECT_EQ(child.wait(), 130) << child.err();
  EXPECT_HAS(child.err(), "eval stopped by SIGINT");
  EXPECT_HAS(child.err(), "--resume run");
  const nlohmann::json m = read_json(dir / "run" / "run.json");
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_TRUE(m["files"].contains("checkpoint.bin")) << m.dump(2);
  EXPECT_FALSE(fs::exists(dir / "run" / "episodes.csv"));
  // Another seed is another evaluation: refused, naming the difference.
  expect_bad_input(run(dir, joined(eval_args(10000000, 4), {"--resume", "run"}), dir),
                   {"checkpoint.bin", "seed"});
  expect_bad_input(
      run(dir, joined(eval_args(10000000), {"--resume", "run", "--video", "v.mp4"}), dir),
      {"--resume", "--video"});
}

}  // namespace
}  // namespace fieldcov::app
