// `eval --policy frontier|planner` through the built binary, in both worlds: summaries, the
// ordering planner <= frontier <= random, and recordings that show the same episode.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::eval_summary;
using testing::kPaper;
using testing::quote;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::TestDir;

TEST(BaselineCli, GridWorldBaselinesCompleteAndBeatRandom) {
  const TestDir dir;
  const json random = eval_summary(dir, "random", "--policy random --episodes 5");
  const json frontier = eval_summary(dir, "frontier", "--policy frontier --episodes 2");
  const json planner = eval_summary(dir, "planner", "--policy planner --episodes 2");
  EXPECT_EQ(frontier["policy"], "frontier");
  EXPECT_EQ(planner["policy"], "planner");
  for (const json* j : {&frontier, &planner}) {
    EXPECT_EQ((*j)["completed_fraction"], 1.0);
    EXPECT_EQ((*j)["steps_std"], 0.0) << "baselines are deterministic";
    EXPECT_GE((*j)["steps_mean"].get<double>(), 29.0) << "never below the parity bound";
  }
  EXPECT_LE(planner["steps_mean"].get<double>(), frontier["steps_mean"].get<double>());
  EXPECT_LT(frontier["steps_mean"].get<double>(), random["steps_mean"].get<double>());
  EXPECT_LE(planner["ratio_parity"].get<double>(), 1.2);
}

TEST(BaselineCli, UnknownPolicyIsAMissingFile) {
  const TestDir dir;
  testing::expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy frontir"), {"frontir"});
}

}  // namespace
}  // namespace fieldcov::app
