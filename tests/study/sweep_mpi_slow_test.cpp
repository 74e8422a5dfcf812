// A sweep under `mpirun --oversubscribe -np 3` killed halfway (SIGKILL to every rank and mpirun,
// as when a node is lost or a wall-time limit ends the job) and rerun into the same folder under
// MPI finishes with the results.csv of `--jobs 1`, reusing the trials finished before the kill;
// the kept artifacts sent by the workers are a local sweep's; bad input is answered once.
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "mpi_support.h"
#include "study/sweep_engine.h"
#include "support/cli.h"

namespace fieldcov::study {
namespace {

namespace fs = std::filesystem;
using testing::lines;
using testing::quote;
using testing::spit;
using testing::slurp;
using testing::TestDir;

TEST(MpiSweepSlow, KilledHalfwayAndRerunFinishesIdentical) {
  FIELDCOV_SKIP_WITHOUT_MPI();
  const TestDir dir;
  const std::string file = testing::reduced_example(dir);
  // 1000 training episodes here (as the example): the 24 trials take several seconds, most of
  // them in the 6 configurations of Q-learning, so the kill below lands well before the end.
  {
    std::string text = slurp(file);
    text = std::regex_replace(text, std::regex("\"learner.episodes\" = 100 "),
                              "\"learner.episodes\" = 1000 ");
    EXPECT_NE(text.find("\"learner.episodes\" = 1000 "), std::string::npos);
    testing::spit(file, text);
  }
  const testing::Shell one = testing::shell(
      dir, quote(testing::kBinary) + " sweep " + quote(file) + " --jobs 1 --quiet --out one");
  ASSERT_EQ(one.status, 0) << one.err;

  // SIGKILL to mpirun's ranks (its children) and to mpirun once 4 trial files are there. The
  // command's status is the killed mpirun's (128 + 9).
  const std::string cut = quote(dir / "cut");
  const std::string cmd =
      "cd " + quote(dir.path()) + " && (" +
      testing::mpirun_command(3, "sweep " + quote(file) + " --quiet --out " + cut) +
      " >/dev/null 2>&1 & pid=$!; while kill -0 $pid 2>/dev/null; do n=$(ls " + cut +
      "/trials/*.json 2>/dev/null | wc -l); if [ \"$n\" -ge 4 ]; then pkill -9 -P $pid; "
      "kill -9 $pid; break; fi; sleep 0.02; done; wait $pid) 2>/dev/null";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw)) << raw;
  EXPECT_EQ(WEXITSTATUS(raw), 128 + SIGKILL) << "the sweep finished before the kill";
  std::size_t finished = 0;
  for (const auto& e : fs::directory_iterator(dir / "cut" / "trials")) {
    finished += e.path().extension() == ".json" ? 1 : 0;
  }
  EXPECT_GE(finished, 4u);
  EXPECT_LT(finished, 24u);
  EXPECT_FALSE(fs::exists(dir / "cut" / "results.csv"));

  const testing::Shell again = testing::mpirun(dir, 3, "sweep " + quote(file) + " --out cut");
  ASSERT_EQ(again.status, 0) << again.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(again.out, m,
                                std::regex("24 trials \\(([0-9]+) computed, ([0-9]+) reused\\)")))
      << again.out;
  EXPECT_EQ(std::stoul(m[2]), finished) << "every trial file of the killed run is reused";
  EXPECT_EQ(std::stoul(m[1]) + std::stoul(m[2]), 24u);
  EXPECT_EQ(slurp(dir / "cut" / "results.csv"), slurp(dir / "one" / "results.csv"));
}

TEST(MpiSweepSlow, KeptArtifactsFromTheWorkersAreTheLocalOnes) {
  FIELDCOV_SKIP_WITHOUT_MPI();
  const TestDir dir = testing::paper_test_dir();
  const std::string file = spit(dir / "k.toml",
                                "scenario = \"paper.toml\"\nseeds = 3\n[vary]\n"
                                "policy = [\"qlearning\", \"frontier\"]\n[set]\n"
                                "\"learner.episodes\" = 40\n[output]\n"
                                "keep = [\"qtable\", \"curves\"]\n");
  const testing::Shell local = testing::shell(
      dir, quote(testing::kBinary) + " sweep " + quote(file) + " --jobs 2 --quiet --out local");
  ASSERT_EQ(local.status, 0) << local.err;
  const testing::Shell mpi =
      testing::mpirun(dir, 3, "sweep " + quote(file) + " --jobs 2 --quiet --out mpi");
  ASSERT_EQ(mpi.status, 0) << mpi.err;
  EXPECT_EQ(slurp(dir / "mpi" / "results.csv"), slurp(dir / "local" / "results.csv"));
  const SweepPlan plan = plan_sweep(file);
  for (const TrialSpec& t : plan.trials) {
    const auto names =
        artifact_names(plan.keep, plan.configs[static_cast<std::size_t>(t.config)]);
    ASSERT_FALSE(names.empty());
    for (const std::string& name : names) {
      const fs::path a = fs::path(artifact_dir((dir / "mpi").string(), t)) / name;
      const fs::path b = fs::path(artifact_dir((dir / "local").string(), t)) / name;
      EXPECT_TRUE(slurp(a) == slurp(b)) << a << " differs from " << b;
    }
  }
}

TEST(MpiSweepSlow, BadInputIsAnsweredOnceByRankZero) {
  FIELDCOV_SKIP_WITHOUT_MPI();
  const TestDir dir = testing::paper_test_dir();
  const std::string file =
      spit(dir / "bad.toml", "scenario = \"paper.toml\"\n[vary]\n\"robots.cont\" = [1, 2]\n");
  const testing::Shell r = testing::mpirun(dir, 3, "sweep " + quote(file) + " --out out");
  EXPECT_EQ(r.status, 2) << r.err;
  std::size_t ours = 0;
  for (const std::string& l : lines(r.err)) ours += l.starts_with("fieldcov: ") ? 1 : 0;
  EXPECT_EQ(ours, 1u) << r.err;
  EXPECT_NE(r.err.find("robots.cont: unknown key; did you mean 'robots.count'?"),
            std::string::npos)
      << r.err;
  // --shard is a process of its own, not a rank.
  const std::string good = spit(dir / "good.toml", "scenario = \"paper.toml\"\n");
  const testing::Shell s =
      testing::mpirun(dir, 2, "sweep " + quote(good) + " --shard 1/2 --out out2");
  EXPECT_EQ(s.status, 2) << s.err;
  EXPECT_NE(s.err.find("--shard: shard: not under mpirun"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace fieldcov::study
