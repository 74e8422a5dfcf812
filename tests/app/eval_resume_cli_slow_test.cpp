// `fieldcov eval --out` killed (SIGKILL) at a few moments, each followed by `--resume`, ends
// with the episodes.csv and summary.json of the run never stopped (app/resume.h, docs/cli.md).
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
std::vector<std::string> eval_args(int episodes) {
  return {"eval", kPaper, "--policy", "random", "--episodes", std::to_string(episodes),
          "--seed", "3", "--quiet"};
}

TEST(EvalResumeCliSlow, KilledAndResumedEvaluationEndsWithTheSameFiles) {
  const TestDir dir;
  const std::vector<std::string> args = eval_args(4000);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(dir, joined(args, {"--out", "ref"}), dir).status, 0);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<std::string> resume = with(args, {"--checkpoint-every", "50", "--resume", "run"});
  int kills = 0;
  for (const double delay : {0.3 * t, 0.3 * t, 0.25 * t}) {
    if (testing::run_complete(dir / "run")) break;
    Child child(dir, resume);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    child.signal(SIGKILL);
    const int status = child.wait();
    EXPECT_TRUE(status == -SIGKILL || status == 0) << status << " " << child.err();
    kills += status == -SIGKILL;
  }
  if (!testing::run_complete(dir / "run")) {
    Child last(dir, resume);
    ASSERT_EQ(last.wait(), 0) << last.err();
  }
  EXPECT_GE(kills, 1);
  EXPECT_EQ(slurp(dir / "run" / "episodes.csv"), slurp(dir / "ref" / "episodes.csv"));
  EXPECT_EQ(read_json(dir / "run" / "summary.json"), read_json(dir / "ref" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoint.bin"));
  EXPECT_EQ(read_json(dir / "run" / "run.json")["status"], "complete");
}

}  // namespace
}  // namespace fieldcov::app
