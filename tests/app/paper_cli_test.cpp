// `fieldcov paper` through the built binary: its bad input (the tables, figures and --jobs
// independence of a whole run: paper_cli_slow_test.cpp).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

using testing::expect_bad_input;
using testing::quote;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::TestDir;

const std::string kScenario = " --scenario " + quote(testing::kPaper);

TEST(PaperCli, BadInputExitsTwoWithOneLine) {
  const TestDir dir;
  expect_bad_input(run(dir, "paper --seeds 0" + kScenario), {"--seeds", "0"});
  expect_bad_input(run(dir, "paper --jobs 0" + kScenario), {"--jobs", "0"});
  expect_bad_input(run(dir, "paper --scenario " + quote(dir / "none.toml")), {"none.toml"});
}

}  // namespace
}  // namespace fieldcov::app
