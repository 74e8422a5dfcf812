// `fieldcov sweep` through the built binary: the output folder, --jobs independence, resume, and
// one-line errors (the sweep engine itself is tested in tests/study/).
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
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

TEST(SweepCli, WritesResultsIndependentOfJobsAndResumes) {
  const TestDir dir;
  spit(dir / "s.toml", "scenario = " + std::string("\"") + kPaper +
                           "\"\nseeds = 2\n[vary]\n\"robots.count\" = [2, 3]\n"
                           "policy = [\"qlearning\", \"frontier\"]\n[set]\n"
                           "\"learner.episodes\" = 30\n");
  Result r = run(dir, "sweep " + quote(dir / "s.toml") + " --jobs 1 --out " + quote(dir / "a"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| frontier |"), std::string::npos) << r.out;
  r = run(dir, "sweep " + quote(dir / "s.toml") + " --jobs 2 --quiet --out " + quote(dir / "b"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "") << "--quiet";
  const std::string results = slurp(dir / "a/results.csv");
  EXPECT_EQ(lines(results).size(), 1u + 2u * 2u * 2u);
  EXPECT_EQ(results, slurp(dir / "b/results.csv"));
  EXPECT_TRUE(fs::exists(dir / "a/table.md"));
  // A rerun into the same folder reuses every trial.
  r = run(dir, "sweep " + quote(dir / "s.toml") + " --out " + quote(dir / "a"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("0 computed, 8 reused"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir / "a/results.csv"), results);
}

TEST(SweepCli, KilledHalfwayAndRerunGivesTheUninterruptedResults) {
  const TestDir dir;
  // With 1000 episodes the 18 trials take about 1.2 s of computing (with 300, 0.4 s), most of it
  // after the third trial file appears, so the watcher below always kills the sweep well before
  // its end, even on a loaded machine: the kill finds 4 to 6 trials done (with 300 episodes, up
  // to 12 of the 18, too close to the end).
  spit(dir / "s.toml", "scenario = \"" + kPaper +
                           "\"\nseeds = 3\n[vary]\n\"robots.count\" = [1, 2, 3]\n"
                           "\"sensing.radius\" = [1, 2]\n[set]\n\"learner.episodes\" = 1000\n");
  ASSERT_EQ(
      run(dir, "sweep " + quote(dir / "s.toml") + " --quiet --out " + quote(dir / "whole")).status,
      0);
  // SIGKILL once three trials are done: no chance to clean up, as when a machine goes down. The
  // command's exit status is that of `wait`, the killed sweep's (the shell's "Killed" note is
  // dropped).
  const std::string cut = quote(dir / "cut");
  const std::string cmd = "cd " + quote(dir.path()) + " && (" + quote(testing::kBinary) +
                          " sweep " + quote(dir / "s.toml") + " --quiet --out " + cut +
                          " >/dev/null 2>&1 & pid=$!; while kill -0 $pid 2>/dev/null; do "
                          "n=$(ls " +
                          cut +
                          "/trials/*.json 2>/dev/null | wc -l); "
                          "if [ \"$n\" -ge 3 ]; then kill -9 $pid; break; fi; sleep 0.02; done; "
                          "wait $pid) 2>/dev/null";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw)) << raw;
  // The shell reports a child killed by signal S as 128 + S: the sweep was killed, it did not
  // finish first.
  EXPECT_EQ(WEXITSTATUS(raw), 128 + SIGKILL);
  std::size_t finished = 0;
  for (const auto& e : fs::directory_iterator(dir / "cut/trials"))
    finished += e.path().extension() == ".json";
  EXPECT_GE(finished, 3u);
  EXPECT_LT(finished, 18u) << "killed before the end";
  EXPECT_FALSE(fs::exists(dir / "cut/results.csv"))
      << "results.csv is written after the last trial";
  const Result r = run(dir, "sweep " + quote(dir / "s.toml") + " --out " + quote(dir / "cut"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(std::to_string(18 - finished) + " computed, " + std::to_string(finished) +
                       " reused"),
            std::string::npos)
      << "finished trials are not computed again: " << r.out;
  EXPECT_EQ(slurp(dir / "cut/results.csv"), slurp(dir / "whole/results.csv"));
}

TEST(SweepCli, BadInputExitsTwoWithOneLine) {
  const TestDir dir;
  spit(dir / "s.toml",
       "scenario = \"" + kPaper + "\"\nseeds = 1\n[vary]\npolicy = [\"frontir\"]\n");
  expect_bad_input(run(dir, "sweep " + quote(dir / "s.toml")), {"s.toml:4", "policy", "frontir"});
  expect_bad_input(run(dir, "sweep " + quote(dir / "s.toml") + " --jobs 0"), {"jobs"});
  expect_bad_input(run(dir, "sweep " + quote(dir / "missing.toml")), {"missing.toml"});
}

}  // namespace
}  // namespace fieldcov::app
