// `fieldcov sweep` through the built binary: the output folder, --jobs independence, resume, and
// one-line errors (the sweep engine itself is tested in tests/study/).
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

fs::path test_dir() { return testing::test_dir("fieldcov-sweep-cli"); }

TEST(SweepCli, WritesResultsIndependentOfJobsAndResumes) {
  const fs::path dir = test_dir();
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

TEST(SweepCli, BadInputExitsTwoWithOneLine) {
  const fs::path dir = test_dir();
  spit(dir / "s.toml",
       "scenario = \"" + kPaper + "\"\nseeds = 1\n[vary]\npolicy = [\"frontir\"]\n");
  expect_bad_input(run(dir, "sweep " + quote(dir / "s.toml")), {"s.toml:4", "policy", "frontir"});
  expect_bad_input(run(dir, "sweep " + quote(dir / "s.toml") + " --jobs 0"), {"jobs"});
  expect_bad_input(run(dir, "sweep " + quote(dir / "missing.toml")), {"missing.toml"});
}

}  // namespace
}  // namespace fieldcov::app
