// `fieldcov paper` through the built binary (label "slow": two whole runs): both tables beside the
// paper's numbers, the figures, and results that do not depend on --jobs.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::lines;
using testing::quote;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::TestDir;

const std::string kScenario = " --scenario " + quote(testing::kPaper);

TEST(PaperCli, TablesFiguresAndJobsIndependence) {
  const TestDir dir;
  Result r = run(dir, "paper --seeds 2 --jobs 2 --quiet --out " + quote(dir / "a") + kScenario);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(
      run(dir, "paper --seeds 2 --jobs 1 --quiet --out " + quote(dir / "b") + kScenario).status, 0);
  const std::string csv = slurp(dir / "a/runs.csv");
  EXPECT_EQ(csv, slurp(dir / "b/runs.csv"));
  EXPECT_EQ(slurp(dir / "a/tables.md"), slurp(dir / "b/tables.md"));
  EXPECT_EQ(lines(csv).size(), 1u + 7u * 2u) << "7 runs (Table I and II) x 2 seeds";
  const std::string md = slurp(dir / "a/tables.md");
  EXPECT_NE(md.find("## Table I"), std::string::npos);
  EXPECT_NE(md.find("## Table II"), std::string::npos);
  // The authors' numbers beside ours, and the bounds: N = 3, delta = 2 is 1172 / 37 / 46.2, 28, 29.
  EXPECT_NE(md.find("| 1172 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 46.2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 28 | 29 |"), std::string::npos) << md;
  EXPECT_EQ(r.out.rfind(md, 0), 0u) << "the tables are printed too";
  for (const char* f :
       {"fig3-robots.png", "fig3-robots.svg", "fig5-delta.png", "fig4-coverage-N1.png",
        "fig4-coverage-N5.png", "fig6-coverage-d1.png", "fig6-coverage-d3.png"}) {
    EXPECT_TRUE(fs::exists(dir / "a" / f)) << f;
  }
}

}  // namespace
}  // namespace fieldcov::app
